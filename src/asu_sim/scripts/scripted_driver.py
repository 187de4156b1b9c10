#!/usr/bin/python3
"""rosrun asu_sim scripted_driver.py: drives the simulated robot with a scripted, reactive motion
(forward, turning away when the depth image shows an obstacle closer than ~0.9 m) while sweeping
the camera pan, for ~duration sim seconds; then writes one RGB, depth and label PNG, prints the
topic rates measured in sim time, and exits.

Private parameters: ~duration_s (30), ~snapshot_dir ("" = no PNGs), ~pan_amplitude_rad (1.2).
"""
import math
import os
import struct
import sys
import zlib

import rospy
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import Float64
from asu_msgs.msg import CollisionEvent

RATE_TOPICS = [
    ("camera/rgb/image_raw", Image), ("camera/depth/image_raw", Image),
    ("camera/semantic/image_raw", Image), ("camera/instance/image_raw", Image),
    ("camera/rgb/camera_info", CameraInfo), ("odom", Odometry), ("ground_truth/odom", Odometry),
]


def write_png(path, width, height, rows, bit_depth, color_type):
    """Minimal PNG writer (8-bit RGB or 16-bit grey): rows are bytes objects, big-endian samples."""
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
    raw = b"".join(b"\x00" + r for r in rows)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth, color_type, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 6)))
        f.write(chunk(b"IEND", b""))


def save_snapshot(directory, rgb, depth, label):
    os.makedirs(directory, exist_ok=True)
    w, h = rgb.width, rgb.height
    write_png(os.path.join(directory, "rgb.png"), w, h,
              [bytes(rgb.data[r * rgb.step:(r + 1) * rgb.step]) for r in range(h)], 8, 2)
    depth_rows = []
    for r in range(h):
        vals = struct.unpack_from("<%df" % w, depth.data, r * depth.step)
        depth_rows.append(struct.pack(">%dH" % w, *[
            min(65535, int(round(v * 1000.0))) if v == v and v > 0 else 0 for v in vals]))
    write_png(os.path.join(directory, "depth.png"), w, h, depth_rows, 16, 0)
    label_rows = []
    for r in range(h):
        vals = struct.unpack_from("<%dH" % w, label.data, r * label.step)
        label_rows.append(struct.pack(">%dH" % w, *vals))
    write_png(os.path.join(directory, "label.png"), w, h, label_rows, 16, 0)


class Driver:
    def __init__(self):
        self.duration_s = float(rospy.get_param("~duration_s", 30.0))
        self.snapshot_dir = rospy.get_param("~snapshot_dir", "")
        self.pan_amplitude = float(rospy.get_param("~pan_amplitude_rad", 1.2))
        if not self.duration_s > 0 or not math.isfinite(self.pan_amplitude):
            rospy.logfatal("parameters ~duration_s must be > 0 and ~pan_amplitude_rad finite")
            sys.exit(1)
        self.stamps = {t: [] for t, _ in RATE_TOPICS}
        self.latest = {}
        self.collisions = 0
        self.front_m = float("inf")
        self.subs = [rospy.Subscriber(t, c, self.on_msg, callback_args=t, queue_size=5) for t, c in RATE_TOPICS]
        self.subs.append(rospy.Subscriber("collisions", CollisionEvent, self.on_collision))
        self.cmd = rospy.Publisher("cmd_vel", Twist, queue_size=1)
        self.pan = rospy.Publisher("camera/pan_cmd", Float64, queue_size=1)

    def on_msg(self, msg, topic):
        self.stamps[topic].append(msg.header.stamp.to_sec())
        if isinstance(msg, Image):
            self.latest[topic] = msg
            if topic == "camera/depth/image_raw":
                self.front_m = self.front_distance(msg)

    def on_collision(self, msg):
        self.collisions += 1

    @staticmethod
    def front_distance(depth):
        """Smallest valid depth in a band around the image centre (robot height band)."""
        best = float("inf")
        w = depth.width
        for r in range(depth.height // 3, depth.height, 24):
            vals = struct.unpack_from("<%df" % w, depth.data, r * depth.step)
            for v in vals[w // 4: 3 * w // 4: 8]:
                if v == v and v < best:
                    best = v
        return best

    def run(self):
        rospy.loginfo("scripted driver: %.0f sim seconds", self.duration_s)
        while rospy.Time.now().to_sec() == 0.0 and not rospy.is_shutdown():
            rospy.sleep(0.05)
        start = rospy.Time.now().to_sec()
        turn_until = 0.0
        rate = rospy.Rate(20)
        while not rospy.is_shutdown():
            now = rospy.Time.now().to_sec()
            t = now - start
            if t > self.duration_s:
                break
            twist = Twist()
            # The camera sweeps, so only trust the depth when it looks roughly forward.
            pan = self.pan_amplitude * math.sin(0.4 * t)
            if now < turn_until:
                twist.angular.z = 0.6
            elif abs(pan) < 0.35 and self.front_m < 0.9:
                turn_until = now + 1.5
                twist.angular.z = 0.6
            else:
                twist.linear.x = 0.25
                twist.angular.z = 0.15 * math.sin(0.2 * t)
            self.cmd.publish(twist)
            self.pan.publish(Float64(pan))
            rate.sleep()
        self.cmd.publish(Twist())
        self.report(rospy.Time.now().to_sec() - start)

    def report(self, elapsed_s):
        print("topic rates over %.1f sim seconds:" % elapsed_s)
        for topic, _ in RATE_TOPICS:
            s = sorted(set(self.stamps[topic]))
            hz = (len(s) - 1) / (s[-1] - s[0]) if len(s) > 1 and s[-1] > s[0] else 0.0
            print("  %-28s %6.1f Hz  (%d messages)" % (topic, hz, len(s)))
        print("collisions: %d" % self.collisions)
        if self.snapshot_dir:
            needed = ["camera/rgb/image_raw", "camera/depth/image_raw", "camera/semantic/image_raw"]
            if all(n in self.latest for n in needed):
                save_snapshot(self.snapshot_dir, *[self.latest[n] for n in needed])
                print("wrote %s/{rgb,depth,label}.png" % self.snapshot_dir)
            else:
                print("no images received: no PNGs written", file=sys.stderr)


if __name__ == "__main__":
    rospy.init_node("scripted_driver")
    Driver().run()
