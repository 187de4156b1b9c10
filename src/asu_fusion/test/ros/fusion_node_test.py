#!/usr/bin/python3
"""rostest of asu_fusion_node: fed by asu_sim_node it publishes the mesh, surface points,
tsdf_blocks and fusion_status in frame map and serves save_mesh / save_volume / load_volume;
a second instance fed with bad frames drops and counts them and keeps working."""
import array
import os
import tempfile
import threading
import unittest

import rospy
import rostest
from asu_msgs.msg import FusionStatus, TsdfBlocks
from asu_msgs.srv import FilePath
from sensor_msgs.msg import CameraInfo, Image, PointCloud2
from visualization_msgs.msg import Marker

W, H = 640, 480


def camera_info(stamp, frame_id, width=W, height=H):
    info = CameraInfo()
    info.header.stamp = stamp
    info.header.frame_id = frame_id
    info.width, info.height = width, height
    info.K = [525.0, 0.0, (width - 1) / 2.0, 0.0, 525.0, (height - 1) / 2.0, 0.0, 0.0, 1.0]
    info.P = [525.0, 0.0, (width - 1) / 2.0, 0.0, 0.0, 525.0, (height - 1) / 2.0, 0.0, 0.0, 0.0, 1.0, 0.0]
    return info


def image(stamp, frame_id, encoding, width, height, bytes_per_pixel, data):
    msg = Image()
    msg.header.stamp = stamp
    msg.header.frame_id = frame_id
    msg.encoding = encoding
    msg.width, msg.height = width, height
    msg.step = width * bytes_per_pixel
    msg.data = data
    return msg


def depth_image(stamp, frame_id, value_m, width=W, height=H):
    return image(stamp, frame_id, "32FC1", width, height, 4, array.array("f", [value_m] * (width * height)).tobytes())


def rgb_image(stamp, frame_id, width=W, height=H):
    return image(stamp, frame_id, "rgb8", width, height, 3, bytes([90, 120, 150]) * (width * height))


class FusionNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("fusion_node_test")
        cls.lock = threading.Lock()
        cls.status = {}
        cls.mesh = None
        cls.points = None
        cls.blocks = []
        cls.subs = [
            rospy.Subscriber("fusion_status", FusionStatus, cls.on_status, callback_args="good", queue_size=10),
            rospy.Subscriber("bad/fusion_status", FusionStatus, cls.on_status, callback_args="bad", queue_size=10),
            rospy.Subscriber("mesh", Marker, cls.on_mesh, queue_size=1),
            rospy.Subscriber("surface_points", PointCloud2, cls.on_points, queue_size=1),
            rospy.Subscriber("tsdf_blocks", TsdfBlocks, cls.on_blocks, queue_size=5),
        ]
        cls.bad_depth = rospy.Publisher("bad/camera/depth/image_raw", Image, queue_size=10)
        cls.bad_rgb = rospy.Publisher("bad/camera/rgb/image_raw", Image, queue_size=10)
        cls.bad_info = rospy.Publisher("bad/camera/rgb/camera_info", CameraInfo, queue_size=10)

    @classmethod
    def on_status(cls, msg, which):
        with cls.lock:
            cls.status[which] = msg

    @classmethod
    def on_mesh(cls, msg):
        with cls.lock:
            cls.mesh = msg

    @classmethod
    def on_points(cls, msg):
        with cls.lock:
            cls.points = msg

    @classmethod
    def on_blocks(cls, msg):
        with cls.lock:
            if len(cls.blocks) < 20:
                cls.blocks.append(msg)

    def wait_for(self, predicate, timeout_s, what):
        deadline = rospy.Time.now() + rospy.Duration(timeout_s)
        while not rospy.is_shutdown():
            with self.lock:
                if predicate():
                    return
            self.assertLess(rospy.Time.now(), deadline, "timed out waiting for " + what)
            rospy.sleep(0.05)

    def test_fed_by_the_simulator_it_publishes_in_map(self):
        self.wait_for(lambda: "good" in self.status and self.status["good"].frames_integrated >= 10, 60.0,
                      "10 integrated frames")
        self.wait_for(lambda: self.mesh is not None and self.points is not None, 30.0, "mesh and points")
        self.wait_for(lambda: any(not b.full_volume for b in self.blocks), 30.0, "changed tsdf blocks")
        with self.lock:
            status, mesh, points, blocks = self.status["good"], self.mesh, self.points, list(self.blocks)
        self.assertEqual(status.header.frame_id, "map")
        self.assertGreater(status.num_blocks, 10)
        self.assertGreater(status.changed_blocks_last, 0)
        self.assertEqual(status.max_blocks, 100000)
        self.assertEqual(mesh.header.frame_id, "map")
        self.assertEqual(mesh.type, Marker.TRIANGLE_LIST)
        self.assertGreater(len(mesh.points), 300)
        self.assertEqual(len(mesh.points) % 3, 0)
        self.assertEqual(len(mesh.colors), len(mesh.points))
        # The house of seed 3 seen from inside: the mesh spans metres, not a single spot.
        xs = [p.x for p in mesh.points]
        self.assertGreater(max(xs) - min(xs), 1.0)
        self.assertEqual(points.header.frame_id, "map")
        self.assertEqual([f.name for f in points.fields][:3], ["x", "y", "z"])
        self.assertIn("rgb", [f.name for f in points.fields])
        self.assertGreater(points.width * points.height, 100)
        changed = [b for b in blocks if not b.full_volume][0]
        self.assertEqual(changed.header.frame_id, "map")
        self.assertAlmostEqual(changed.voxel_size_m, 0.05)
        self.assertEqual(changed.block_size_voxels, 8)
        self.assertGreater(len(changed.blocks), 0)
        for b in changed.blocks:
            self.assertEqual(len(b.tsdf_m), 512)
            self.assertEqual(len(b.weight), 512)
            self.assertEqual(len(b.rgb), 3 * 512)
            self.assertTrue(any(w > 0 for w in b.weight))

    def test_services_save_and_load(self):
        self.wait_for(lambda: "good" in self.status and self.status["good"].frames_integrated >= 5, 60.0,
                      "5 integrated frames")
        for name in ("save_mesh", "save_volume", "load_volume"):
            rospy.wait_for_service(name, timeout=10.0)
        save_mesh = rospy.ServiceProxy("save_mesh", FilePath)
        save_volume = rospy.ServiceProxy("save_volume", FilePath)
        load_volume = rospy.ServiceProxy("load_volume", FilePath)
        folder = tempfile.mkdtemp(prefix="asu_fusion_rostest_")
        ply = os.path.join(folder, "mesh.ply")
        res = save_mesh(ply)
        self.assertTrue(res.success, res.message)
        with open(ply, "rb") as f:
            head = f.read(200)
        self.assertTrue(head.startswith(b"ply\nformat binary_little_endian 1.0\n"))
        self.assertIn(b"property uchar red", head)
        volume = os.path.join(folder, "volume.tsdf")
        res = save_volume(volume)
        self.assertTrue(res.success, res.message)
        self.assertGreater(os.path.getsize(volume), 1000)
        res = load_volume(volume)
        self.assertTrue(res.success, res.message)
        # A damaged file is refused with its name, and the node keeps its volume and keeps going.
        broken = os.path.join(folder, "broken.tsdf")
        with open(volume, "rb") as f:
            data = f.read()
        with open(broken, "wb") as f:
            f.write(data[: len(data) // 2])
        with self.lock:
            blocks_before = self.status["good"].num_blocks
        res = load_volume(broken)
        self.assertFalse(res.success)
        self.assertIn(broken, res.message)
        self.assertIn("truncated", res.message)
        with self.lock:
            integrated = self.status["good"].frames_integrated
        self.wait_for(lambda: self.status["good"].frames_integrated > integrated + 3, 30.0, "more frames")
        with self.lock:
            self.assertGreaterEqual(self.status["good"].num_blocks, blocks_before)

    def send(self, depth, rgb, info):
        self.bad_info.publish(info)
        self.bad_rgb.publish(rgb)
        self.bad_depth.publish(depth)

    def test_bad_frames_are_dropped_and_counted(self):
        for pub in (self.bad_depth, self.bad_rgb, self.bad_info):
            self.wait_for(lambda: pub.get_num_connections() > 0, 30.0, "the bad-input node to subscribe")
        self.wait_for(lambda: "bad" in self.status, 30.0, "status of the bad-input node")
        rospy.sleep(1.0)  # let the simulator's tf fill the buffer

        def dropped():
            with self.lock:
                return self.status["bad"].frames_dropped

        def frame_stamp():
            # Slightly in the past, so the transform at the stamp exists.
            return rospy.Time.now() - rospy.Duration(0.2)

        frame = "camera_optical_frame"
        cases = []
        t = frame_stamp()
        cases.append(("NaN depth", depth_image(t, frame, float("nan")), rgb_image(t, frame), camera_info(t, frame)))
        t = frame_stamp() + rospy.Duration(0.001)
        wrong = image(t, frame, "8UC1", W, H, 1, bytes(W * H))
        cases.append(("wrong encoding", wrong, rgb_image(t, frame), camera_info(t, frame)))
        t = frame_stamp() + rospy.Duration(0.002)
        cases.append(("size mismatch", depth_image(t, frame, 2.0, 320, 240), rgb_image(t, frame, 320, 240),
                      camera_info(t, frame)))
        t = frame_stamp() + rospy.Duration(0.003)
        cases.append(("unknown frame", depth_image(t, "nowhere", 2.0), rgb_image(t, "nowhere"),
                      camera_info(t, "nowhere")))
        for name, depth, rgb, info in cases:
            before = dropped()
            self.send(depth, rgb, info)
            self.wait_for(lambda: self.status["bad"].frames_dropped > before, 10.0, name + " to be dropped")
            with self.lock:
                status = self.status["bad"]
            self.assertEqual(status.frames_integrated, 0, name)
            self.assertEqual(status.num_blocks, 0, name)
            self.assertNotEqual(status.last_error, "", name)
            rospy.sleep(0.2)
        with self.lock:
            self.assertEqual(self.status["bad"].frames_dropped, len(cases))
            self.assertIn("nowhere", self.status["bad"].last_error)
        # Still alive and working: a good frame (a wall 2 m ahead) is integrated.
        t = frame_stamp()
        self.send(depth_image(t, frame, 2.0), rgb_image(t, frame), camera_info(t, frame))
        self.wait_for(lambda: self.status["bad"].frames_integrated == 1, 10.0, "the good frame")
        with self.lock:
            self.assertGreater(self.status["bad"].num_blocks, 0)
            self.assertEqual(self.status["bad"].frames_dropped, len(cases))


if __name__ == "__main__":
    rostest.rosrun("asu_fusion", "fusion_node_test", FusionNodeTest)
