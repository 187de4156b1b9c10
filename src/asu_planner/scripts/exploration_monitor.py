#!/usr/bin/python3
"""rosrun asu_planner exploration_monitor.py: watches an exploration run and ends it.

Prints a progress line every ~progress_period_s of sim time (planner state, remaining
information, NBVs, and the referee's score when asu_sim_referee runs), and exits when the planner
reports done or stuck, or when ~max_sim_time_s of sim time have passed since the first planner
status. Writes a JSON summary to ~summary_path (if set): the last planner status, the last
referee score, the sim time and why the run ended. Exit code 0 in every one of those cases; 2 when
no planner status arrived within ~startup_timeout_s of wall time.

Private parameters: ~max_sim_time_s (600), ~progress_period_s (10), ~summary_path (""),
~startup_timeout_s (120).
"""
import json
import os
import sys
import time

import rospy
from asu_msgs.msg import ExplorationScore, PlannerStatus

FINAL_STATES = ("done", "stuck")


def msg_to_dict(msg):
    if msg is None:
        return None
    out = {}
    for name in msg.__slots__:
        if name == "header":
            continue
        value = getattr(msg, name)
        out[name] = list(value) if isinstance(value, (list, tuple)) else value
    return out


class Monitor:
    def __init__(self):
        self.max_sim_time_s = float(rospy.get_param("~max_sim_time_s", 600.0))
        self.progress_period_s = float(rospy.get_param("~progress_period_s", 10.0))
        self.summary_path = rospy.get_param("~summary_path", "")
        self.startup_timeout_s = float(rospy.get_param("~startup_timeout_s", 120.0))
        if self.max_sim_time_s <= 0 or self.progress_period_s <= 0:
            rospy.logfatal("exploration_monitor: ~max_sim_time_s and ~progress_period_s must be > 0")
            sys.exit(1)
        self.status = None
        self.score = None
        self.start = None
        self.last_print = None
        rospy.Subscriber("planner/status", PlannerStatus, self.on_status, queue_size=20)
        rospy.Subscriber("referee/score", ExplorationScore, self.on_score, queue_size=5)

    def on_status(self, msg):
        self.status = msg

    def on_score(self, msg):
        self.score = msg

    def line(self, elapsed):
        s, r = self.status, self.score
        text = "t=%6.1f s  planner %-12s info %9.1f nats  nbv %d/%d" % (
            elapsed, s.state, s.total_entropy_nats, s.nbv_reached, s.nbv_targets)
        if r is not None:
            text += "  observed %5.1f%%  correct %5.1f%%  acc %5.1f%%  %.1f m  %d coll" % (
                100 * r.observed_fraction, 100 * r.correct_fraction, 100 * r.voxel_accuracy,
                r.distance_m, r.collisions)
        return text

    def write_summary(self, ended, elapsed):
        if not self.summary_path:
            return
        summary = {"ended": ended, "sim_time_s": elapsed,
                   "planner": msg_to_dict(self.status), "referee": msg_to_dict(self.score)}
        tmp = self.summary_path + ".tmp"
        with open(tmp, "w") as f:
            json.dump(summary, f, indent=2)
        os.replace(tmp, self.summary_path)

    def run(self):
        wall_start = time.time()
        rate = rospy.Rate(5)
        while not rospy.is_shutdown():
            if self.status is None:
                if time.time() - wall_start > self.startup_timeout_s:
                    rospy.logerr("exploration_monitor: no planner/status within %.0f s", self.startup_timeout_s)
                    return 2
                time.sleep(0.2)
                continue
            now = rospy.Time.now().to_sec()
            if self.start is None:
                self.start = now
                self.last_print = now - self.progress_period_s
            elapsed = now - self.start
            if now - self.last_print >= self.progress_period_s:
                print(self.line(elapsed), flush=True)
                self.last_print = now
                self.write_summary("running", elapsed)
            ended = None
            if self.status.state in FINAL_STATES:
                ended = "planner %s: %s" % (self.status.state, self.status.reason)
            elif elapsed >= self.max_sim_time_s:
                ended = "max_sim_time_s (%.0f s) reached, planner %s" % (self.max_sim_time_s, self.status.state)
            if ended:
                time.sleep(1.5)  # the referee's next score covers the end
                print(self.line(elapsed), flush=True)
                print("exploration ended: " + ended, flush=True)
                self.write_summary(ended, elapsed)
                return 0
            try:
                rate.sleep()
            except rospy.ROSTimeMovedBackwardsException:
                pass
        return 0


def main():
    rospy.init_node("exploration_monitor")
    sys.exit(Monitor().run())


if __name__ == "__main__":
    main()
