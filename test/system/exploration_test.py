#!/usr/bin/python3
"""System test of the whole exploration loop (exploration.test): waits until the planner is done
or stuck, or the sim-time limit passes, then checks the referee's score against the ground truth,
collisions, the planner's progress and that every node's topics are alive."""
import sys
import time
import unittest

import rospy
import rostest
from asu_msgs.msg import ExplorationScore, FusionStatus, OccupancyStatus, PlannerStatus, SemanticStatus
from geometry_msgs.msg import Twist

ALIVE_WITHIN_S = 10.0  # wall seconds: a topic older than this at the end is dead


class ExplorationTest(unittest.TestCase):
    def setUp(self):
        self.last = {}
        self.msgs = {}
        self.progress = []  # (sim time, nbv_reached)
        for topic, cls in [("fusion_status", FusionStatus), ("occupancy_status", OccupancyStatus),
                           ("semantic/status", SemanticStatus), ("planner/status", PlannerStatus),
                           ("referee/score", ExplorationScore), ("cmd_vel", Twist)]:
            rospy.Subscriber(topic, cls, self.on_msg, callback_args=topic, queue_size=20)

    def on_msg(self, msg, topic):
        self.last[topic] = time.time()
        self.msgs[topic] = msg
        if topic == "planner/status":
            self.progress.append((rospy.Time.now().to_sec(), msg.nbv_reached))

    def test_explores_and_understands_the_scene(self):
        max_sim_time_s = rospy.get_param("~max_sim_time_s", 300.0)
        wall_start = time.time()
        while "planner/status" not in self.msgs:
            self.assertLess(time.time() - wall_start, 120.0, "no planner/status within 120 s")
            time.sleep(0.5)
        start = rospy.Time.now().to_sec()
        last_print = start
        while not rospy.is_shutdown():
            now = rospy.Time.now().to_sec()
            status = self.msgs["planner/status"]
            if now - last_print >= 20.0:
                score = self.msgs.get("referee/score")
                rospy.loginfo("t=%.0f s: planner %s, nbv %d/%d%s", now - start, status.state,
                              status.nbv_reached, status.nbv_targets,
                              "" if score is None else ", observed %.2f, correct %.2f" %
                              (score.observed_fraction, score.correct_fraction))
                last_print = now
            if status.state in ("done", "stuck") or now - start >= max_sim_time_s:
                break
            time.sleep(0.5)
        time.sleep(2.5)  # the referee's next score covers the end
        status = self.msgs["planner/status"]
        score = self.msgs.get("referee/score")
        end = rospy.Time.now().to_sec()
        self.assertIsNotNone(score, "no referee/score")
        report = ("planner %s (%s), nbv %d/%d; observed %.3f, correct %.3f, accuracy %.3f, "
                  "%.1f m, %d collisions, %.0f s" % (
                      status.state, status.reason, status.nbv_reached, status.nbv_targets,
                      score.observed_fraction, score.correct_fraction, score.voxel_accuracy,
                      score.distance_m, score.collisions, end - start))
        print(report)
        self.assertNotEqual(status.state, "stuck", report)
        if status.state != "done":
            recent = [n for (t, n) in self.progress if t >= end - 90.0]
            older = [n for (t, n) in self.progress if t < end - 90.0]
            self.assertTrue(recent and older and max(recent) > max(older),
                            "neither done nor making progress (no NBV reached in 90 s): " + report)
        self.assertGreaterEqual(score.observed_fraction, 0.80, report)
        self.assertGreaterEqual(score.correct_fraction, 0.70, report)
        self.assertEqual(score.collisions, 0, report)
        self.assertGreater(score.distance_m, 0.5, report)
        now = time.time()
        for topic in ("fusion_status", "occupancy_status", "semantic/status", "planner/status",
                      "referee/score"):
            self.assertIn(topic, self.last, topic + " never published")
            self.assertLess(now - self.last[topic], ALIVE_WITHIN_S, topic + " went silent")


if __name__ == "__main__":
    rospy.init_node("exploration_test")
    rostest.rosrun("asu_system_tests", "exploration_test", ExplorationTest, sys.argv)
