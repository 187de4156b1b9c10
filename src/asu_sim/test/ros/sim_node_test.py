#!/usr/bin/python3
"""rostest of asu_sim_node: every topic with the right encodings and frames, camera at 30 Hz in
sim time, a complete tf tree, cmd_vel and pan commands move the robot, bad commands do not
crash it."""
import math
import threading
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import Float64

IMAGE_TOPICS = {
    "camera/rgb/image_raw": ("rgb8", 3),
    "camera/depth/image_raw": ("32FC1", 4),
    "camera/semantic/image_raw": ("16UC1", 2),
    "camera/instance/image_raw": ("16UC1", 2),
}


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class SimNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("sim_node_test")
        cls.lock = threading.Lock()
        cls.images = {}
        cls.info_stamps = []
        cls.info = None
        cls.odom = None
        cls.gt = None
        cls.clock = None
        cls.subs = [rospy.Subscriber(t, Image, cls.on_image, callback_args=t, queue_size=1)
                    for t in IMAGE_TOPICS]
        cls.subs.append(rospy.Subscriber("camera/rgb/camera_info", CameraInfo, cls.on_info, queue_size=100))
        cls.subs.append(rospy.Subscriber("odom", Odometry, cls.on_odom, queue_size=10))
        cls.subs.append(rospy.Subscriber("ground_truth/odom", Odometry, cls.on_gt, queue_size=10))
        cls.subs.append(rospy.Subscriber("/clock", Clock, cls.on_clock, queue_size=10))
        cls.cmd_pub = rospy.Publisher("cmd_vel", Twist, queue_size=10)
        cls.pan_pub = rospy.Publisher("camera/pan_cmd", Float64, queue_size=10)
        cls.tf_buffer = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf_buffer)
        deadline = rospy.Time.now() + rospy.Duration(60.0)
        while not rospy.is_shutdown():
            with cls.lock:
                ready = len(cls.images) == len(IMAGE_TOPICS) and cls.gt is not None and cls.odom is not None
            if ready:
                break
            rospy.sleep(0.1)
            assert rospy.Time.now() < deadline, "no data from asu_sim_node"

    @classmethod
    def on_image(cls, msg, topic):
        with cls.lock:
            cls.images[topic] = msg

    @classmethod
    def on_info(cls, msg):
        with cls.lock:
            cls.info = msg
            cls.info_stamps.append(msg.header.stamp.to_sec())

    @classmethod
    def on_odom(cls, msg):
        with cls.lock:
            cls.odom = msg

    @classmethod
    def on_gt(cls, msg):
        with cls.lock:
            cls.gt = msg

    @classmethod
    def on_clock(cls, msg):
        with cls.lock:
            cls.clock = msg.clock.to_sec()

    def test_images_have_encodings_sizes_and_frame(self):
        with self.lock:
            images = dict(self.images)
        for topic, (encoding, bytes_per_pixel) in IMAGE_TOPICS.items():
            msg = images[topic]
            self.assertEqual(msg.encoding, encoding, topic)
            self.assertEqual((msg.width, msg.height), (640, 480), topic)
            self.assertEqual(msg.step, 640 * bytes_per_pixel, topic)
            self.assertEqual(len(msg.data), 640 * 480 * bytes_per_pixel, topic)
            self.assertEqual(msg.header.frame_id, "camera_optical_frame", topic)
        self.assertEqual(self.info.header.frame_id, "camera_optical_frame")
        self.assertAlmostEqual(self.info.K[0], 525.0)
        self.assertAlmostEqual(self.info.K[4], 525.0)
        # A house seen from inside: some pixels carry classes.
        semantic = images["camera/semantic/image_raw"].data
        self.assertTrue(any(semantic[i] != 0 for i in range(0, len(semantic), 2)))

    def test_camera_rate_is_30hz_in_sim_time(self):
        rospy.sleep(2.5)
        with self.lock:
            stamps = sorted(set(self.info_stamps))
        t_end = stamps[-1]
        window = [s for s in stamps if t_end - 2.0 < s <= t_end]
        rate_hz = (len(window) - 1) / (window[-1] - window[0])
        self.assertAlmostEqual(rate_hz, 30.0, delta=3.0)

    def test_odometry_frames(self):
        with self.lock:
            odom, gt = self.odom, self.gt
        self.assertEqual(odom.header.frame_id, "odom")
        self.assertEqual(odom.child_frame_id, "base_link")
        self.assertEqual(gt.header.frame_id, "map")
        self.assertEqual(gt.child_frame_id, "base_link")

    def test_tf_tree_is_complete(self):
        rospy.sleep(0.5)
        chain = [("map", "odom"), ("odom", "base_link"), ("base_link", "camera_pan_link"),
                 ("camera_pan_link", "camera_optical_frame")]
        for parent, child in chain:
            t = self.tf_buffer.lookup_transform(parent, child, rospy.Time(0), rospy.Duration(5.0))
            self.assertEqual(t.header.frame_id, parent)
        t = self.tf_buffer.lookup_transform("map", "camera_optical_frame", rospy.Time(0), rospy.Duration(5.0))
        self.assertAlmostEqual(t.transform.translation.z, 1.0, delta=0.05)

    def test_commands_move_the_robot_and_bad_ones_are_ignored(self):
        with self.lock:
            yaw0 = yaw_of(self.gt.pose.pose.orientation)
        # Bad commands first: the node must stay alive and keep publishing.
        bad = Twist()
        bad.linear.x = float("nan")
        bad.angular.z = float("inf")
        for _ in range(5):
            self.cmd_pub.publish(bad)
            self.pan_pub.publish(Float64(float("nan")))
            rospy.sleep(0.05)
        with self.lock:
            clock0 = self.clock
        rospy.sleep(0.5)
        with self.lock:
            self.assertGreater(self.clock, clock0)
        # Turn in place at 0.5 rad/s for 2 s: about 1 rad.
        turn = Twist()
        turn.angular.z = 0.5
        end = rospy.Time.now() + rospy.Duration(2.0)
        while rospy.Time.now() < end:
            self.cmd_pub.publish(turn)
            self.pan_pub.publish(Float64(1.0))
            rospy.sleep(0.05)
        self.cmd_pub.publish(Twist())
        rospy.sleep(0.5)
        with self.lock:
            yaw1 = yaw_of(self.gt.pose.pose.orientation)
        turned = math.atan2(math.sin(yaw1 - yaw0), math.cos(yaw1 - yaw0))
        self.assertAlmostEqual(turned, 1.0, delta=0.25)
        pan = self.tf_buffer.lookup_transform("base_link", "camera_pan_link", rospy.Time(0), rospy.Duration(2.0))
        self.assertAlmostEqual(yaw_of(pan.transform.rotation), 1.0, delta=0.05)


if __name__ == "__main__":
    rostest.rosrun("asu_sim", "sim_node_test", SimNodeTest)
