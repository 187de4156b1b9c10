#!/usr/bin/python3
"""rostest of asu_occupancy_node fed by asu_sim_node: obstacle_map, obstacle_distance, frontiers,
occupancy_info, octomap_binary and occupancy_status come out in the map frame with sensible
contents; a NaN depth
frame, a wrong encoding and a size mismatch sent to the node's inputs are dropped and counted,
and the node goes on inserting the simulator's frames; save_octomap writes a .bt file."""
import math
import os
import struct
import threading
import unittest

import rospy
import rostest
from asu_msgs.msg import OccupancyInfo, OccupancyStatus, Octomap
from asu_msgs.srv import FilePath
from nav_msgs.msg import OccupancyGrid
from sensor_msgs.msg import CameraInfo, Image, PointCloud2

WIDTH, HEIGHT = 640, 480


class OccupancyNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("occupancy_node_test")
        cls.lock = threading.Lock()
        cls.last = {}
        cls.statuses = []
        cls.subs = [
            rospy.Subscriber("obstacle_map", OccupancyGrid, cls.keep, callback_args="grid"),
            rospy.Subscriber("obstacle_distance", Image, cls.keep, callback_args="distance"),
            rospy.Subscriber("frontiers", PointCloud2, cls.keep, callback_args="frontiers"),
            rospy.Subscriber("octomap_binary", Octomap, cls.keep, callback_args="octomap"),
            rospy.Subscriber("occupancy_info", OccupancyInfo, cls.keep, callback_args="info"),
            rospy.Subscriber("occupancy_status", OccupancyStatus, cls.on_status, queue_size=100),
        ]
        cls.depth_pub = rospy.Publisher("camera/depth/image_raw", Image, queue_size=5)
        cls.info_pub = rospy.Publisher("camera/rgb/camera_info", CameraInfo, queue_size=5)
        cls.wait_for(lambda: len(cls.last) == 5 and cls.statuses, 90.0, "no output from the node")

    @classmethod
    def keep(cls, msg, name):
        with cls.lock:
            cls.last[name] = msg

    @classmethod
    def on_status(cls, msg):
        with cls.lock:
            cls.statuses.append(msg)

    @classmethod
    def wait_for(cls, condition, timeout_s, what):
        deadline = rospy.get_time() + timeout_s
        while not rospy.is_shutdown():
            with cls.lock:
                if condition():
                    return
            assert rospy.get_time() < deadline, what
            rospy.sleep(0.05)

    def latest_status(self):
        with self.lock:
            return self.statuses[-1]

    def test_outputs_are_in_the_map_frame(self):
        with self.lock:
            msgs = dict(self.last)
        for name, msg in msgs.items():
            self.assertEqual(msg.header.frame_id, "map", name)
        self.assertEqual(self.latest_status().header.frame_id, "map")

    def test_obstacle_map_and_distance_share_the_grid(self):
        # Wait for a map with both obstacles and free space seen by the robot.
        self.wait_for(lambda: 100 in self.last["grid"].data and 0 in self.last["grid"].data,
                      30.0, "obstacle_map without obstacles or free cells")
        with self.lock:
            grid, distance = self.last["grid"], self.last["distance"]
        self.assertAlmostEqual(grid.info.resolution, 0.05, places=6)
        self.assertEqual(len(grid.data), grid.info.width * grid.info.height)
        self.assertTrue(set(grid.data) <= {-1, 0, 100})
        self.assertEqual(distance.encoding, "32FC1")
        # The distance image published with a map has that map's size (pair them by stamp).
        if distance.header.stamp == grid.header.stamp:
            self.assertEqual((distance.width, distance.height), (grid.info.width, grid.info.height))
            values = struct.unpack("<%df" % (distance.width * distance.height), bytes(distance.data))
            for i, cell in enumerate(grid.data):
                if cell == 100:
                    self.assertEqual(values[i], 0.0)
                elif cell == 0:
                    self.assertGreater(values[i], 0.0)

    def test_octomap_and_status_have_content(self):
        with self.lock:
            octomap = self.last["octomap"]
            frontiers = self.last["frontiers"]
        self.assertTrue(octomap.binary)
        self.assertEqual(octomap.id, "OcTree")
        self.assertAlmostEqual(octomap.resolution, 0.05)
        self.assertGreater(len(octomap.data), 100)
        self.assertEqual([f.name for f in frontiers.fields][:3], ["x", "y", "z"])
        self.wait_for(lambda: self.statuses[-1].frames_inserted >= 5, 30.0, "frames not inserted")
        status = self.latest_status()
        self.assertGreater(status.num_free, 1000)
        self.assertGreater(status.num_occupied, 100)
        self.assertGreater(status.total_entropy_nats, 0.0)
        self.assertTrue(0.0 < status.mean_entropy_nats < math.log(2.0))

    def test_occupancy_info_has_cells(self):
        self.wait_for(lambda: sum(self.last["info"].known) > 1000, 30.0, "occupancy_info empty")
        with self.lock:
            info = self.last["info"]
        self.assertEqual(info.cell_voxels, 4)
        self.assertAlmostEqual(info.voxel_size_m, 0.05)
        self.assertAlmostEqual(info.unknown_voxel_gain_nats, 0.0512092, places=6)
        n = len(info.known)
        self.assertEqual(len(info.cells), 3 * n)
        for name in ("occupied", "frontier", "geometry_info_nats"):
            self.assertEqual(len(getattr(info, name)), n, name)
        cells = [tuple(info.cells[3 * i:3 * i + 3]) for i in range(n)]
        self.assertEqual(cells, sorted(set(cells)))  # sorted by (x, y, z), unique
        for i in range(n):
            self.assertTrue(0 < info.known[i] <= 64)
            self.assertLessEqual(info.occupied[i] + info.frontier[i], info.known[i])
            self.assertTrue(0.0 <= info.geometry_info_nats[i] <= info.known[i] * math.log(2.0))
        self.assertGreater(sum(info.occupied), 100)
        self.assertGreater(sum(info.frontier), 0)
        self.assertGreater(sum(info.geometry_info_nats), 0.0)

    def publish_pair(self, image, width, height):
        stamp = rospy.Time.now() - rospy.Duration(0.0123)  # never one of the simulator's stamps
        image.header.stamp = stamp
        image.header.frame_id = "camera_optical_frame"
        info = CameraInfo()
        info.header = image.header
        info.width, info.height = width, height
        info.K = [525.0, 0.0, 319.5, 0.0, 525.0, 239.5, 0.0, 0.0, 1.0]
        self.depth_pub.publish(image)
        self.info_pub.publish(info)

    def send_and_expect_drop(self, image, width=WIDTH, height=HEIGHT, reason=""):
        before = self.latest_status().frames_dropped
        # Publish until the node counts a drop (the first message may go out before connecting).
        for _ in range(40):
            self.publish_pair(image, width, height)
            try:
                self.wait_for(lambda: self.statuses[-1].frames_dropped > before, 0.5, "")
                break
            except AssertionError:
                continue
        status = self.latest_status()
        self.assertGreater(status.frames_dropped, before, "frame not dropped: " + reason)
        return status

    def test_bad_frames_are_dropped_and_the_node_lives_on(self):
        nan_depth = Image(height=HEIGHT, width=WIDTH, encoding="32FC1", step=WIDTH * 4)
        nan_depth.data = struct.pack("<f", float("nan")) * (WIDTH * HEIGHT)
        self.send_and_expect_drop(nan_depth, reason="NaN depth")
        rgb = Image(height=HEIGHT, width=WIDTH, encoding="rgb8", step=WIDTH * 3)
        rgb.data = bytes(WIDTH * HEIGHT * 3)
        status = self.send_and_expect_drop(rgb, reason="wrong encoding")
        small = Image(height=240, width=320, encoding="32FC1", step=320 * 4)
        small.data = struct.pack("<f", 1.0) * (320 * 240)
        self.send_and_expect_drop(small, WIDTH, HEIGHT, reason="size mismatch")
        # Alive: the simulator's frames keep being inserted.
        inserted = self.latest_status().frames_inserted
        self.wait_for(lambda: self.statuses[-1].frames_inserted > inserted + 3, 30.0,
                      "node stopped inserting frames after bad input")
        self.assertIn("encoding", status.last_error)

    def test_save_octomap_writes_a_bt_file(self):
        rospy.wait_for_service("save_octomap", 10.0)
        save = rospy.ServiceProxy("save_octomap", FilePath)
        path = "/tmp/asu_occupancy_rostest_%d.bt" % os.getpid()
        res = save(path)
        self.assertTrue(res.success, res.message)
        with open(path, "rb") as f:
            self.assertTrue(f.read(64).startswith(b"# Octomap OcTree binary file"))
        os.remove(path)
        self.assertFalse(save("/tmp/not_a_bt_file.txt").success)


if __name__ == "__main__":
    rostest.rosrun("asu_occupancy", "occupancy_node_test", OccupancyNodeTest)
