"""What a ROS 1 RGB-D driver and a localisation stack publish, for the camera driver system tests.

A synthetic scene (the floor z = 0 and a wall x = WALL_X_M in `map`) is rendered per pixel into
depth images for a robot that drives while its localisation drifts. The messages follow the
drivers (topics, encodings, frame names, stamps):

- openni2_launch / freenect_launch with depth_registration:=true: `depth_registered/image_raw`
  16UC1 millimetres (0 = no return) with `depth_registered/camera_info` (the colour camera's
  intrinsics, the depth image's stamp and frame), colour on `rgb/image_rect_color` (rgb8 from
  openni2, bgr8 from freenect's debayering) with `rgb/camera_info`, stamped by the colour
  stream, about 12 ms away from the depth stamp; frame `camera_rgb_optical_frame` under
  camera_link -> camera_rgb_frame.
- realsense2_camera with align_depth:=true: `aligned_depth_to_color/image_raw` 16UC1 and its
  camera_info, `color/image_raw` rgb8 and `color/camera_info`, all with the frameset's stamp;
  frame `camera_color_optical_frame` under camera_link -> camera_color_frame.

tf: `map -> odom` (localisation, drifting slowly), `odom -> base_link` (odometry, moving; also
between camera frames), and `base_link -> camera_link -> <camera>_frame -> optical frame` once on
/tf_static, as robot_state_publisher and the drivers' launch files do. Time is this module's
/clock (the nodes run with /use_sim_time, as when a bag of the driver is played), so the frames
and the transforms at their stamps are the same from run to run.
"""
import math
import threading
import time

import numpy as np
import rospy
from geometry_msgs.msg import TransformStamped
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image
from tf2_msgs.msg import TFMessage

WALL_X_M = 3.0  # the wall plane x = WALL_X_M in map; the floor is z = 0
WALL_RGB = (200, 40, 40)
FLOOR_RGB = (40, 160, 40)
MAX_RANGE_M = 4.5  # beyond it the drivers give 0 (no return)
FRAME_PERIOD_NS = 200 * 1000 * 1000  # camera frames at 5 Hz
ODOM_STEPS_PER_FRAME = 4  # odometry at 20 Hz

# (translation, quaternion x y z w); REP-103 optical rotation: z forward, x right, y down.
OPTICAL_Q = (-0.5, 0.5, -0.5, 0.5)

DRIVERS = {
    "openni2": {
        "depth": "/camera/depth_registered/image_raw",
        "depth_info": "/camera/depth_registered/camera_info",
        "rgb": "/camera/rgb/image_rect_color",
        "rgb_info": "/camera/rgb/camera_info",
        "rgb_encoding": "rgb8",
        "frame": "camera_rgb_optical_frame",
        "chain": [("camera_link", "camera_rgb_frame", (0.0, -0.045, 0.0), (0.0, 0.0, 0.0, 1.0)),
                  ("camera_rgb_frame", "camera_rgb_optical_frame", (0.0, 0.0, 0.0), OPTICAL_Q)],
        "K": (525.0, 525.0, 319.5, 239.5),
        "color_offset_ns": 12 * 1000 * 1000,
    },
    "realsense": {
        "depth": "/camera/aligned_depth_to_color/image_raw",
        "depth_info": "/camera/aligned_depth_to_color/camera_info",
        "rgb": "/camera/color/image_raw",
        "rgb_info": "/camera/color/camera_info",
        "rgb_encoding": "rgb8",
        "frame": "camera_color_optical_frame",
        "chain": [("camera_link", "camera_color_frame", (0.0, 0.015, 0.0), (0.0, 0.0, 0.0, 1.0)),
                  ("camera_color_frame", "camera_color_optical_frame", (0.0, 0.0, 0.0), OPTICAL_Q)],
        "K": (615.0, 615.0, 320.5, 240.2),
        "color_offset_ns": 0,
    },
}
DRIVERS["freenect"] = dict(DRIVERS["openni2"], rgb_encoding="bgr8")

W, H = 640, 480


def quat_from_rpy(roll, pitch, yaw):
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy)


def matrix(translation, q):
    x, y, z, w = q
    T = np.eye(4)
    T[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                 [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                 [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    T[:3, 3] = translation
    return T


def map_odom(k):
    """The localisation's correction at camera frame k: about 0.3 m and 6 degrees, drifting."""
    return (0.30 + 0.002 * k, -0.20 + 0.001 * k, 0.0), quat_from_rpy(0.0, 0.0, 0.10 + 0.001 * k)


def odom_base(s):
    """Odometry at s camera frames (s may be fractional): driving forward while turning."""
    return (0.04 * s, 0.02 * s, 0.0), quat_from_rpy(0.0, 0.0, 0.03 * s)


BASE_CAMERA = ((0.10, 0.0, 0.90), quat_from_rpy(0.0, 0.10, 0.0))  # 0.1 rad nose down


def transform(parent, child, stamp, translation, q):
    t = TransformStamped()
    t.header.stamp = stamp
    t.header.frame_id = parent
    t.child_frame_id = child
    t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = translation
    (t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z,
     t.transform.rotation.w) = q
    return t


def to_time(ns):
    return rospy.Time(ns // 1000000000, ns % 1000000000)


class FakeDriver:
    """Publishes the frames of one driver convention, the localisation and the robot's tf."""

    def __init__(self, driver, extra_depth_topics=None):
        """extra_depth_topics: {topic: encoding}, the depth image published there too."""
        self.d = DRIVERS[driver]
        self.name = driver
        self.now_ns = 1000 * 1000000000  # the clock starts at 1000 s
        self.localisation_on = True
        self.lock = threading.Lock()
        latched = dict(queue_size=10, latch=True)
        self.clock_pub = rospy.Publisher("/clock", Clock, queue_size=10)
        self.tf_pub = rospy.Publisher("/tf", TFMessage, queue_size=100)
        self.tf_static_pub = rospy.Publisher("/tf_static", TFMessage, **latched)
        self.depth_pub = rospy.Publisher(self.d["depth"], Image, queue_size=10)
        self.depth_info_pub = rospy.Publisher(self.d["depth_info"], CameraInfo, queue_size=10)
        self.rgb_pub = rospy.Publisher(self.d["rgb"], Image, queue_size=10)
        self.rgb_info_pub = rospy.Publisher(self.d["rgb_info"], CameraInfo, queue_size=10)
        self.extra_depth = [(rospy.Publisher(topic, Image, queue_size=10), encoding)
                            for topic, encoding in (extra_depth_topics or {}).items()]
        statics = [transform("base_link", "camera_link", rospy.Time(0), *BASE_CAMERA)]
        statics += [transform(p, c, rospy.Time(0), t, q) for p, c, t, q in self.d["chain"]]
        self.tf_static_pub.publish(TFMessage(statics))
        self.T_base_optical = matrix(*BASE_CAMERA)
        for _, _, t, q in self.d["chain"]:
            self.T_base_optical = self.T_base_optical @ matrix(t, q)
        fx, fy, cx, cy = self.d["K"]
        u, v = np.meshgrid(np.arange(W, dtype=np.float64), np.arange(H, dtype=np.float64))
        self.rays = np.stack([(u - cx) / fx, (v - cy) / fy, np.ones_like(u)], axis=-1)

    def all_publishers(self):
        return [self.depth_pub, self.depth_info_pub, self.rgb_pub, self.rgb_info_pub,
                self.tf_pub] + [p for p, _ in self.extra_depth]

    # --- time --------------------------------------------------------------------------------
    def set_clock(self, ns):
        self.now_ns = ns
        self.clock_pub.publish(Clock(clock=to_time(ns)))

    def run_clock(self, duration_s, step_ns=10 * 1000000, on_step=None):
        """Advance the clock in real time (10 ms steps), calling on_step(ns) at every step."""
        end = self.now_ns + int(duration_s * 1e9)
        while self.now_ns < end and not rospy.is_shutdown():
            self.set_clock(self.now_ns + step_ns)
            if on_step:
                on_step(self.now_ns)
            time.sleep(step_ns * 1e-9)

    # --- scene -------------------------------------------------------------------------------
    def T_map_optical(self, k):
        T_map_base = matrix(*map_odom(k)) @ matrix(*odom_base(k))
        return T_map_base @ self.T_base_optical

    def render(self, k):
        """Depth (metres along the optical axis, 0 = no return) and RGB of frame k."""
        T = self.T_map_optical(k)
        r = self.rays @ T[:3, :3].T  # ray directions in map for optical z = 1
        o = T[:3, 3]
        with np.errstate(divide="ignore", invalid="ignore"):
            t_floor = np.where(r[..., 2] < 0, -o[2] / r[..., 2], np.inf)
            t_wall = np.where(r[..., 0] > 0, (WALL_X_M - o[0]) / r[..., 0], np.inf)
        depth = np.minimum(t_floor, t_wall)
        depth[~(depth <= MAX_RANGE_M)] = 0.0
        rgb = np.empty((H, W, 3), np.uint8)
        rgb[:] = FLOOR_RGB
        rgb[t_wall < t_floor] = WALL_RGB
        return depth, rgb

    # --- messages ----------------------------------------------------------------------------
    def camera_info(self, stamp):
        fx, fy, cx, cy = self.d["K"]
        info = CameraInfo()
        info.header.stamp = stamp
        info.header.frame_id = self.d["frame"]
        info.width, info.height = W, H
        info.distortion_model = "plumb_bob"
        info.D = [0.0] * 5
        info.K = [fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0]
        info.R = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
        info.P = [fx, 0.0, cx, 0.0, 0.0, fy, cy, 0.0, 0.0, 0.0, 1.0, 0.0]
        return info

    def image(self, stamp, encoding, array):
        msg = Image()
        msg.header.stamp = stamp
        msg.header.frame_id = self.d["frame"]
        msg.height, msg.width = array.shape[:2]
        msg.encoding = encoding
        msg.is_bigendian = 0
        msg.step = array.strides[0]
        msg.data = array.tobytes()
        return msg

    def depth_msg(self, stamp, depth_m, encoding):
        if encoding == "32FC1":
            data = np.where(depth_m > 0, depth_m, np.nan).astype(np.float32)
        else:  # 16UC1 / mono16: millimetres, 0 = no return
            data = np.round(depth_m * 1000.0).astype("<u2")
        return self.image(stamp, encoding, np.ascontiguousarray(data))

    def rgb_msg(self, stamp, rgb, size=None):
        if size is not None:  # a colour stream of another resolution (nearest pixel)
            rows = np.arange(size[1]) * H // size[1]
            cols = np.arange(size[0]) * W // size[0]
            rgb = rgb[rows][:, cols]
        if self.d["rgb_encoding"] == "bgr8":
            rgb = rgb[..., ::-1]
        return self.image(stamp, self.d["rgb_encoding"], np.ascontiguousarray(rgb))

    # --- publishing --------------------------------------------------------------------------
    def publish_tf(self, stamp_ns, k_float, localisation_k=None):
        transforms = [transform("odom", "base_link", to_time(stamp_ns), *odom_base(k_float))]
        if localisation_k is not None and self.localisation_on:
            transforms.append(transform("map", "odom", to_time(stamp_ns), *map_odom(localisation_k)))
        self.tf_pub.publish(TFMessage(transforms))

    def publish_frame(self, k, stamp_ns, depth_encoding="16UC1", rgb_size=None):
        """tf at the frame's stamp (odometry, and the localisation when on), then the images.

        The pose of frame k depends on k only, so a replay at other stamps gives the same poses."""
        self.set_clock(stamp_ns)
        self.publish_tf(stamp_ns, float(k), localisation_k=k)
        depth_m, rgb = self.render(k)
        depth_stamp = to_time(stamp_ns)
        color_stamp = to_time(stamp_ns + self.d["color_offset_ns"])
        self.depth_info_pub.publish(self.camera_info(depth_stamp))
        self.depth_pub.publish(self.depth_msg(depth_stamp, depth_m, depth_encoding))
        for pub, encoding in self.extra_depth:
            pub.publish(self.depth_msg(depth_stamp, depth_m, encoding))
        self.rgb_info_pub.publish(self.camera_info(color_stamp))
        self.rgb_pub.publish(self.rgb_msg(color_stamp, rgb, rgb_size))

    def publish_odometry_between(self, k, stamp_ns):
        """Odometry samples between frame k and k + 1 (after the nodes used frame k)."""
        for j in range(1, ODOM_STEPS_PER_FRAME):
            ns = stamp_ns + j * FRAME_PERIOD_NS // ODOM_STEPS_PER_FRAME
            self.publish_tf(ns, k + j / ODOM_STEPS_PER_FRAME)
