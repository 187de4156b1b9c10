#!/usr/bin/python3
"""System test of asu_sim as a user drives it: load a scene file through the service, drive into
its end wall and see the collision event, save the ground truth, and survive a malformed scene."""
import os
import struct
import tempfile
import unittest

import rospy
import rostest
from asu_msgs.msg import CollisionEvent
from asu_msgs.srv import LoadScene, SaveGroundTruth
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from std_srvs.srv import Trigger

HERE = os.path.dirname(os.path.abspath(__file__))
CORRIDOR = os.path.join(HERE, "..", "scenes", "corridor.yaml")


class SimServicesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("sim_services_test")
        for name in ("load_scene", "save_ground_truth", "reset_sim"):
            rospy.wait_for_service(name, timeout=60.0)
        cls.load = rospy.ServiceProxy("load_scene", LoadScene)
        cls.save_gt = rospy.ServiceProxy("save_ground_truth", SaveGroundTruth)
        cls.reset = rospy.ServiceProxy("reset_sim", Trigger)
        cls.collisions = []
        cls.gt = None
        rospy.Subscriber("collisions", CollisionEvent, lambda m: cls.collisions.append(m))
        rospy.Subscriber("ground_truth/odom", Odometry, cls.on_gt)
        cls.cmd = rospy.Publisher("cmd_vel", Twist, queue_size=10)

    @classmethod
    def on_gt(cls, msg):
        cls.gt = msg

    def drive(self, v, seconds):
        t = Twist()
        t.linear.x = v
        end = rospy.Time.now() + rospy.Duration(seconds)
        while rospy.Time.now() < end and not rospy.is_shutdown():
            self.cmd.publish(t)
            rospy.sleep(0.05)
        self.cmd.publish(Twist())

    def test_1_bad_scene_keeps_current(self):
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            f.write("asu_scene_version: 1\nobjects: [{instance_id: 1, class: nope}]\n")
        res = self.load(path=f.name, seed=0, class_map_path="")
        self.assertFalse(res.success)
        self.assertIn(f.name, res.message)
        res = self.load(path="/nonexistent/scene.yaml", seed=0, class_map_path="")
        self.assertFalse(res.success)
        # The node is still serving and the previous scene (the generated house) is still there.
        self.assertTrue(self.reset().success)
        self.assertIn("house_5", self.reset().message)

    def test_2_corridor_wall_stops_robot_with_collision(self):
        res = self.load(path=CORRIDOR, seed=0, class_map_path="")
        self.assertTrue(res.success, res.message)
        rospy.sleep(0.5)
        self.collisions[:] = []
        self.drive(0.3, 9.0)  # 2.7 m requested; the wall face is 2 m ahead
        rospy.sleep(0.5)
        x = self.gt.pose.pose.position.x
        self.assertLess(x, 2.0 - 0.15)  # the chassis (radius 0.2 m) stops in front of the wall
        self.assertGreater(x, 1.2)
        self.assertGreaterEqual(len(self.collisions), 1)
        self.assertEqual(self.collisions[0].object_name, "end_wall")
        self.assertEqual(self.collisions[0].header.frame_id, "map")

    def test_3_ground_truth_file(self):
        path = os.path.join(tempfile.mkdtemp(), "gt.ply")
        res = self.save_gt(path=path, voxel_size_m=0.0)
        self.assertTrue(res.success, res.message)
        self.assertGreater(res.num_voxels, 1000)
        with open(path, "rb") as f:
            data = f.read()
        header_end = data.index(b"end_header\n") + len(b"end_header\n")
        self.assertIn(b"element voxel %d" % res.num_voxels, data[:header_end])
        self.assertEqual(len(data) - header_end, 16 * res.num_voxels)
        classes = {struct.unpack_from("<H", data, header_end + 16 * i + 12)[0] for i in range(res.num_voxels)}
        self.assertTrue({1, 2, 6} <= classes)  # wall, floor, chair of the corridor


if __name__ == "__main__":
    rostest.rosrun("asu_system_tests", "sim_services_test", SimServicesTest)
