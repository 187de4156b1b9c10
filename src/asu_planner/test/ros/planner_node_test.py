#!/usr/bin/python3
"""rostest of asu_planner_node on hand-made inputs: a 6 m x 6 m walled room as the obstacle map,
its floor as known occupancy cells (everything above unknown), static transforms."""
import math
import time
import unittest

import rospy
import rostest
import tf2_ros
from asu_msgs.msg import OccupancyInfo, PlannerStatus, SemanticBlock, SemanticBlocks, ViewScoringField
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped, TransformStamped, Twist
from nav_msgs.msg import OccupancyGrid, Path
from std_msgs.msg import Float64
from visualization_msgs.msg import MarkerArray

RES = 0.05
SIDE = 120  # cells: 6 m


def room_grid():
    g = OccupancyGrid()
    g.header.frame_id = "map"
    g.info.resolution = RES
    g.info.width = SIDE
    g.info.height = SIDE
    g.info.origin.orientation.w = 1.0
    data = []
    for iy in range(SIDE):
        for ix in range(SIDE):
            wall = ix < 2 or iy < 2 or ix >= SIDE - 2 or iy >= SIDE - 2
            data.append(100 if wall else 0)
    g.data = data
    return g


def floor_info():
    m = OccupancyInfo()
    m.header.frame_id = "map"
    m.voxel_size_m = RES
    m.cell_voxels = 4
    m.unknown_voxel_gain_nats = 0.0506
    for cy in range(30):
        for cx in range(30):
            m.cells += [cx, cy, 0]
            m.known.append(64)
            m.occupied.append(16)
            m.frontier.append(0)
            m.geometry_info_nats.append(2.0)  # 900 cells: 540 nats of beta * geometry, above stop_information
    return m


class PlannerNodeTest(unittest.TestCase):
    def setUp(self):
        self.got = {}
        self.cmds = []
        self.states = []
        self.diag = {}
        subs = [("planner/status", PlannerStatus), ("planner/path", Path), ("planner/nbv", PoseStamped),
                ("planner/vsf", ViewScoringField), ("planner/markers", MarkerArray),
                ("camera/pan_cmd", Float64), ("cmd_vel", Twist)]
        for topic, cls in subs:
            rospy.Subscriber(topic, cls, self.on_msg, callback_args=topic, queue_size=50)
        rospy.Subscriber("/diagnostics", DiagnosticArray, self.on_diag, queue_size=20)
        self.grid_pub = rospy.Publisher("obstacle_map", OccupancyGrid, queue_size=2, latch=True)
        self.info_pub = rospy.Publisher("occupancy_info", OccupancyInfo, queue_size=2, latch=True)
        self.sem_pub = rospy.Publisher("semantic/blocks", SemanticBlocks, queue_size=5)

    def on_msg(self, msg, topic):
        self.got[topic] = msg
        if topic == "cmd_vel":
            self.cmds.append(msg)
        if topic == "planner/status" and (not self.states or self.states[-1] != msg.state):
            self.states.append(msg.state)

    def on_diag(self, msg):
        for s in msg.status:
            if s.name.endswith("planning"):
                self.diag = {kv.key: kv.value for kv in s.values}

    def wait(self, cond, timeout, what):
        end = time.time() + timeout
        while time.time() < end and not rospy.is_shutdown():
            if cond():
                return
            time.sleep(0.05)
        self.fail("timed out waiting for " + what + "; states " + str(self.states))

    def publish_tf(self):
        self.tf = tf2_ros.StaticTransformBroadcaster()
        ts = []
        for parent, child, x, y, z in [("map", "base_link", 3.0, 3.0, 0.0),
                                       ("base_link", "camera_pan_link", 0.0, 0.0, 1.0)]:
            t = TransformStamped()
            t.header.frame_id = parent
            t.child_frame_id = child
            t.transform.translation.x = x
            t.transform.translation.y = y
            t.transform.translation.z = z
            t.transform.rotation.w = 1.0
            ts.append(t)
        self.tf.sendTransform(ts)

    def test_waits_plans_drives_and_survives_bad_input(self):
        self.wait(lambda: "planner/status" in self.got, 30.0, "a first status")
        self.assertEqual(self.got["planner/status"].state, "waiting")
        self.assertIn("transform", self.got["planner/status"].reason)
        self.publish_tf()
        self.wait(lambda: self.got["planner/status"].reason.startswith("no obstacle map"), 10.0,
                  "'no obstacle map yet'")
        self.grid = room_grid()

        def republish(_):  # the occupancy node publishes at 2 Hz: maps never go stale
            if self.grid is not None:
                self.grid.header.stamp = rospy.Time.now()
                self.grid_pub.publish(self.grid)
        self.timer = rospy.Timer(rospy.Duration(0.5), republish)
        self.info_pub.publish(floor_info())
        self.wait(lambda: "planner/path" in self.got, 40.0, "a plan")
        self.assertIn("initial_scan", self.states)
        path = self.got["planner/path"]
        self.assertGreaterEqual(len(path.poses), 2)
        self.assertEqual(path.header.frame_id, "map")
        nbv = self.got["planner/nbv"].pose.position
        self.assertTrue(0.35 <= nbv.x <= 5.65 and 0.35 <= nbv.y <= 5.65, str(nbv))
        self.wait(lambda: len(self.cmds) > 0, 10.0, "a velocity command")
        for c in self.cmds:
            self.assertLessEqual(abs(c.linear.x), 0.3 + 1e-9)
            self.assertLessEqual(abs(c.angular.z), math.radians(40) + 1e-6)
        self.assertTrue(math.isfinite(self.got["camera/pan_cmd"].data))
        # The robot never moves: the follower gets stuck and recovers.
        self.wait(lambda: "recovering" in self.states, 30.0, "stuck detection")

        # Malformed inputs: counted, the node keeps running.
        bad = room_grid()
        bad.data = bad.data[:10]
        self.grid = None
        time.sleep(0.6)
        self.grid_pub.publish(bad)
        info = floor_info()
        info.known = info.known[:5]
        self.info_pub.publish(info)
        blocks = SemanticBlocks()
        blocks.block_size_voxels = 8
        blocks.num_classes = 17
        b = SemanticBlock()
        b.index = [0, 0, 0]
        b.voxels = [3, 700]
        b.labels = [1, 1]
        b.prob = [0.5] * 34
        b.prev_prob = [0.0] * 34
        b.has_prev = [0, 0]
        blocks.blocks = [b]
        self.sem_pub.publish(blocks)
        self.wait(lambda: int(self.diag.get("rejected/obstacle_map", "0")) >= 1 and
                  int(self.diag.get("rejected/occupancy_info", "0")) >= 1 and
                  int(self.diag.get("rejected/semantic_blocks", "0")) >= 1, 15.0,
                  "the rejections in /diagnostics")
        stamp = self.got["planner/status"].header.stamp
        self.wait(lambda: self.got["planner/status"].header.stamp > stamp, 5.0, "status after bad input")


if __name__ == "__main__":
    rospy.init_node("planner_node_test")
    rostest.rosrun("asu_planner", "planner_node_test", PlannerNodeTest)
