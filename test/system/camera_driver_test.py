#!/usr/bin/python3
"""System test of the README's camera driver remaps ("Your own robot or recording"): fusion,
occupancy and semantic nodes started with a driver's remap line exactly as the README gives it,
fed by camera_driver_sim.FakeDriver (that driver's topics, encodings, frames and stamps; tf map ->
odom -> base_link -> camera_link -> optical frame from a drifting localisation, moving odometry
and /tf_static). The scene is a floor (z = 0) and a wall (x = 3 m) in map. Checked:

1. every frame is integrated and inserted; the fused surface and the occupied 2-D cells lie on the
   wall and the floor in map (a link of the tf chain left out puts them 0.3 m and 6 degrees off),
   in the colours given (rgb8 / bgr8); the semantic node labels the blocks fusion sends;
2. a colour image of another size than the depth is refused by fusion with a message naming both
   sizes, counted, and the good frames after it are integrated (occupancy reads no colour);
3. with the localisation's map -> odom missing for 2.4 s the frames are dropped and counted, the
   error is logged throttled (at most one line per 2 s per node), and mapping resumes with it;
4. with ~second_depth_encoding (openni2: mono16): a second fusion node in namespace `second`
   gets every depth image in that encoding too (on /second<depth topic>, colour and camera_info
   shared); at the end its TSDF volume is byte-identical to the first one's.

Fusion's approximate synchroniser passes a frame on at once when depth, colour and camera_info
have one stamp (realsense), but only when the next frame arrives when the colour is stamped apart
(openni2, freenect): the test waits for that and counts with it (`lag`).
"""
import os
import shutil
import struct
import tempfile
import threading
import time
import unittest

import rospy
import rostest
from asu_msgs.msg import FusionStatus, OccupancyStatus, SemanticStatus
from asu_msgs.srv import FilePath
from nav_msgs.msg import OccupancyGrid
from rosgraph_msgs.msg import Log
from sensor_msgs import point_cloud2
from sensor_msgs.msg import PointCloud2

import camera_driver_sim as sim

HERE = os.path.dirname(os.path.realpath(__file__))
README = os.path.realpath(os.path.join(HERE, "..", "..", "README.md"))
FRAMES = 10  # frames of phase 1


class CameraDriverTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("camera_driver_test")
        cls.driver_name = rospy.get_param("~driver")
        cls.remaps = rospy.get_param("~remaps")
        cls.encoding = rospy.get_param("~depth_encoding", "16UC1")
        cls.second_encoding = rospy.get_param("~second_depth_encoding", "")
        cls.tmp = tempfile.mkdtemp(prefix="asu_camera_driver_test_")
        cls.lock = threading.Lock()
        cls.fusion = cls.second = cls.occupancy = cls.semantic = cls.points = cls.grid = None
        cls.errors = []  # (node, message) of ERROR lines on /rosout
        cls.subs = [
            rospy.Subscriber("/fusion_status", FusionStatus, cls.keep, "fusion", queue_size=50),
            rospy.Subscriber("/second/fusion_status", FusionStatus, cls.keep, "second",
                             queue_size=50),
            rospy.Subscriber("/occupancy_status", OccupancyStatus, cls.keep, "occupancy",
                             queue_size=50),
            rospy.Subscriber("/semantic/status", SemanticStatus, cls.keep, "semantic", queue_size=5),
            rospy.Subscriber("/surface_points", PointCloud2, cls.keep, "points", queue_size=1),
            rospy.Subscriber("/obstacle_map", OccupancyGrid, cls.keep, "grid", queue_size=1),
            rospy.Subscriber("/rosout", Log, cls.on_log, queue_size=100),
        ]
        extra = {}
        if cls.second_encoding:
            extra["/second" + sim.DRIVERS[cls.driver_name]["depth"]] = cls.second_encoding
        cls.cam = sim.FakeDriver(cls.driver_name, extra)
        cls.next_stamp_ns = cls.cam.now_ns
        cls.lag = 1 if cls.cam.d["color_offset_ns"] else 0  # frames fusion holds back
        cls.k = 0  # frame index (pose) of the next frame
        cls.published = 0  # frames published

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    @classmethod
    def keep(cls, msg, which):
        with cls.lock:
            setattr(cls, which, msg)

    @classmethod
    def on_log(cls, msg):
        if msg.level >= Log.ERROR and msg.name in ("/asu_fusion", "/asu_occupancy"):
            with cls.lock:
                cls.errors.append((msg.name, msg.msg))

    # --- helpers ---------------------------------------------------------------------------------
    def wait_for(self, predicate, timeout_s, what, nudge_clock_until_ns=None):
        """Wait (wall time) until predicate() holds (called with the lock held). With
        nudge_clock_until_ns the clock creeps forward (1 ms per 10 ms) up to that time, so that
        the nodes' waits for a transform can run out."""
        deadline = time.time() + timeout_s
        while time.time() < deadline and not rospy.is_shutdown():
            with self.lock:
                if predicate():
                    return
            if nudge_clock_until_ns is not None and self.cam.now_ns < nudge_clock_until_ns:
                self.cam.set_clock(self.cam.now_ns + 1000000)
            time.sleep(0.01)
        with self.lock:
            self.fail("timed out after %.0f s waiting for %s (fusion %s, occupancy %s)" % (
                timeout_s, what, self.brief(self.fusion), self.brief(self.occupancy)))

    @staticmethod
    def brief(s):
        if s is None:
            return "no status"
        done = s.frames_integrated if hasattr(s, "frames_integrated") else s.frames_inserted
        return "%d done, %d dropped, last_error '%s'" % (done, s.frames_dropped, s.last_error)

    def counts(self, locked=False):
        """fusion integrated, dropped, occupancy inserted, dropped (0 before a status)."""
        if not locked:
            with self.lock:
                return self.counts(locked=True)
        f, o = self.fusion, self.occupancy
        return (f.frames_integrated if f else 0, f.frames_dropped if f else 0,
                o.frames_inserted if o else 0, o.frames_dropped if o else 0)

    def all_taken(self):
        """Occupancy took every frame published, fusion (both) all but `lag` (lock held)."""
        c = self.counts(locked=True)
        fusions = [self.fusion] + ([self.second] if self.second_encoding else [])
        return (c[2] + c[3] == self.published and
                all(f is not None and
                    f.frames_integrated + f.frames_dropped == self.published - self.lag
                    for f in fusions))

    def publish(self, rgb_size=None, localisation=True):
        self.cam.localisation_on = localisation
        stamp = self.next_stamp_ns
        self.cam.publish_frame(self.k, stamp, self.encoding, rgb_size)
        self.__class__.published += 1
        self.__class__.k += 1
        self.__class__.next_stamp_ns = stamp + sim.FRAME_PERIOD_NS
        return stamp

    def frame(self, rgb_size=None):
        """One frame; waits until the nodes have taken it (fusion: up to its lag)."""
        stamp = self.publish(rgb_size)
        self.wait_for(self.all_taken, 30.0, "frame %d to be taken" % (self.k - 1),
                      nudge_clock_until_ns=stamp + sim.FRAME_PERIOD_NS // 2)
        self.cam.publish_odometry_between(self.k - 1, stamp)

    def odometry_only(self, ns, k, t0):
        """Odometry between frame k (at t0) and the next one, no localisation."""
        if (ns - t0) % (sim.FRAME_PERIOD_NS // sim.ODOM_STEPS_PER_FRAME) == 0:
            self.cam.publish_tf(ns, k + (ns - t0) / sim.FRAME_PERIOD_NS)

    def advance(self, duration_s):
        """Runs the clock (real time) with odometry and localisation, no camera frames."""
        def step(ns):  # the robot stands at the pose of the next frame
            if ns % (sim.FRAME_PERIOD_NS // sim.ODOM_STEPS_PER_FRAME) == 0:
                self.cam.publish_tf(ns, float(self.k), localisation_k=self.k)
        # after the odometry samples between the last frame and the next one
        self.cam.set_clock(self.next_stamp_ns)
        self.cam.run_clock(duration_s, on_step=step)
        self.__class__.next_stamp_ns = self.cam.now_ns + sim.FRAME_PERIOD_NS

    def call(self, service, path):
        rospy.wait_for_service(service, timeout=20.0)
        res = rospy.ServiceProxy(service, FilePath)(path)
        self.assertTrue(res.success, res.message)
        return res

    # --- the test, in phases -----------------------------------------------------------------------
    def test_driver(self):
        self.assertIn('R="%s"' % self.remaps, open(README).read(),
                      "the remaps of this test are not the README's line for " + self.driver_name)
        # Every node connected to the topics of the remap line before the first frame.
        remapped = dict(r.split(":=") for r in self.remaps.split())
        second = 1 if self.second_encoding else 0
        subscribers = {remapped["camera/depth/image_raw"]: 2, remapped["camera/rgb/image_raw"]: 1 + second,
                       remapped["camera/rgb/camera_info"]: 2 + second, "/tf": 2 + second}
        if second:
            subscribers["/second" + self.cam.d["depth"]] = 1
        for pub in self.cam.all_publishers():
            n = subscribers.get(pub.resolved_name, 0)
            self.wait_for(lambda: pub.get_num_connections() >= n, 30.0,
                          "%d subscribers on %s" % (n, pub.resolved_name))
        self.cam.run_clock(0.5)
        # (occupancy publishes its status with every frame only)
        self.wait_for(lambda: self.fusion is not None, 30.0, "the status of fusion",
                      nudge_clock_until_ns=1 << 62)
        self.sequence_is_mapped_in_map()
        self.colour_of_another_size_is_refused()
        self.lost_localisation_drops_frames_and_recovers()
        if self.second_encoding:
            self.second_encoding_gives_the_same_volume()

    def sequence_is_mapped_in_map(self):
        for _ in range(FRAMES):
            self.frame()
        last_stamp = sim.to_time(self.next_stamp_ns - (1 + self.lag) * sim.FRAME_PERIOD_NS)
        self.advance(1.5)  # mesh timer (1 s), semantic update (0.5 s), map publication
        self.wait_for(lambda: (self.points is not None and self.points.header.stamp == last_stamp
                               and self.grid is not None),
                      20.0, "surface_points of the last frame and obstacle_map",
                      nudge_clock_until_ns=1 << 62)
        self.wait_for(lambda: self.semantic is not None and self.semantic.blocks_total > 0, 30.0,
                      "semantic labels", nudge_clock_until_ns=1 << 62)
        self.assertEqual(self.counts(), (FRAMES - self.lag, 0, FRAMES, 0), self.fusion.last_error)
        with self.lock:
            points, grid, semantic = self.points, self.grid, self.semantic
        self.assertEqual(points.header.frame_id, "map")
        wall, floor = [], []
        for x, y, z, rgb in point_cloud2.read_points(points, ("x", "y", "z", "rgb")):
            colour = struct.unpack("<I", struct.pack("<f", rgb))[0]
            rgb = ((colour >> 16) & 255, (colour >> 8) & 255, colour & 255)
            (wall if z > 0.3 else floor if x < sim.WALL_X_M - 0.3 else []).append((x, y, z, rgb))
        self.assertGreater(len(wall), 200, "surface points on the wall")
        self.assertGreater(len(floor), 200, "surface points on the floor")
        off_wall = [p for p in wall if abs(p[0] - sim.WALL_X_M) > 0.05]
        off_floor = [p for p in floor if abs(p[2]) > 0.05]
        self.assertLess(len(off_wall), 0.02 * len(wall), "wall points off x = 3 m: %s" % off_wall[:5])
        self.assertLess(len(off_floor), 0.02 * len(floor), "floor points off z = 0: %s" % off_floor[:5])
        self.assertGreater(max(p[1] for p in wall) - min(p[1] for p in wall), 2.0, "wall width")
        for points_of, colour in ((wall, sim.WALL_RGB), (floor, sim.FLOOR_RGB)):
            mean = [sum(p[3][c] for p in points_of) / len(points_of) for c in range(3)]
            for c in range(3):
                self.assertAlmostEqual(mean[c], colour[c], delta=15.0, msg="colour %s" % mean)
        # The 2-D obstacle map: occupied cells are the wall's (the floor is below the band).
        self.assertEqual(grid.header.frame_id, "map")
        res, ox, oy = grid.info.resolution, grid.info.origin.position.x, grid.info.origin.position.y
        occupied = [(ox + (i % grid.info.width + 0.5) * res, oy + (i // grid.info.width + 0.5) * res)
                    for i, v in enumerate(grid.data) if v == 100]
        self.assertGreater(len(occupied), 30, "occupied cells")
        off = [c for c in occupied if abs(c[0] - sim.WALL_X_M) >= 0.1]
        self.assertFalse(off, "occupied cells off the wall")
        self.assertGreater(semantic.tsdf_messages, 0)
        self.assertEqual(semantic.rejected_messages, 0)
        self.assertGreater(semantic.surface_voxels, 100)

    def colour_of_another_size_is_refused(self):
        integrated, dropped, inserted, occupancy_dropped = self.counts()
        self.frame(rgb_size=(320, 240))
        self.frame(rgb_size=(320, 240))
        self.frame()
        with self.lock:
            status = self.fusion
        self.assertEqual(status.frames_dropped, dropped + 2, status.last_error)
        self.assertEqual(status.frames_integrated, integrated + 1)  # the good one (before: lag)
        self.assertIn("colour image is 320x240 but camera_info says 640x480", status.last_error)
        for _ in range(2):
            self.frame()
        self.assertEqual(self.counts(), (integrated + 3, dropped + 2, inserted + 5, occupancy_dropped))

    def lost_localisation_drops_frames_and_recovers(self):
        integrated, dropped, inserted, occupancy_dropped = self.counts()
        with self.lock:
            del self.errors[:]
        gap = 12  # frames, 2.4 s without map -> odom
        for _ in range(gap):
            stamp = self.publish(localisation=False)
            self.cam.run_clock(sim.FRAME_PERIOD_NS * 1e-9 - 0.01, on_step=lambda ns, k=self.k - 1,
                               t0=stamp: self.odometry_only(ns, k, t0))
        self.wait_for(self.all_taken, 20.0, "the frames without map -> odom to be taken",
                      nudge_clock_until_ns=self.next_stamp_ns)
        # Fusion (lag 1): the frame before the gap integrated, the gap's last one still waits.
        self.assertEqual(self.counts(), (integrated + self.lag, dropped + gap - self.lag, inserted,
                                         occupancy_dropped + gap))
        frame = self.cam.d["frame"]
        with self.lock:
            fusion_error, occupancy_error = self.fusion.last_error, self.occupancy.last_error
        self.assertIn("no transform map <- '%s'" % frame, fusion_error)
        self.assertIn("no transform map <- %s" % frame, occupancy_error)
        time.sleep(0.5)  # /rosout
        with self.lock:
            errors = list(self.errors)
        for node in ("/asu_fusion", "/asu_occupancy"):
            lines = [m for n, m in errors if n == node and "no transform" in m]
            self.assertGreaterEqual(len(lines), 1, "%s logged no error: %s" % (node, errors))
            self.assertLessEqual(len(lines), 2, "%s: not throttled: %s" % (node, lines))
        for _ in range(5):
            self.frame()
        # (lag 1: the gap's last frame is integrated too, map -> odom interpolated across the gap)
        self.assertEqual(self.counts(), (integrated + 5 + self.lag, dropped + gap - self.lag,
                                         inserted + 5,
                                         occupancy_dropped + gap))

    def second_encoding_gives_the_same_volume(self):
        with self.lock:
            first, second = self.fusion, self.second
        self.assertEqual((second.frames_integrated, second.frames_dropped),
                         (first.frames_integrated, first.frames_dropped), second.last_error)
        paths = [os.path.join(self.tmp, name) for name in ("first.tsdf", "second.tsdf")]
        self.call("/save_volume", paths[0])
        self.call("/second/save_volume", paths[1])
        with open(paths[0], "rb") as a, open(paths[1], "rb") as b:
            self.assertTrue(a.read() == b.read(), "the %s and %s volumes differ" % (
                self.encoding, self.second_encoding))


if __name__ == "__main__":
    rostest.rosrun("asu_system_tests", "camera_driver_test", CameraDriverTest)
