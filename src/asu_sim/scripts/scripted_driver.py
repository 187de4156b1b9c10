#!/usr/bin/python3
"""rosrun asu_sim scripted_driver.py: drives the simulated robot with a scripted, reactive motion
(forward with the camera ahead, turning away when the depth image shows an obstacle closer than
~0.9 m, backing up after a collision, stopping every few metres to sweep the camera pan) for
~duration sim seconds; then writes the RGB, depth and label PNGs of the view that showed the most
classes, prints the topic rates measured in sim time, and exits.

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
    """States: forward (camera ahead, watching the depth), turn, back up after a collision, and
    every few metres a stop to sweep the camera from -amplitude to +amplitude and back."""

    def __init__(self):
        self.duration_s = float(rospy.get_param("~duration_s", 30.0))
        self.snapshot_dir = rospy.get_param("~snapshot_dir", "")
        self.pan_amplitude = float(rospy.get_param("~pan_amplitude_rad", 1.2))
        if not self.duration_s > 0 or not math.isfinite(self.pan_amplitude):
            rospy.logfatal("parameters ~duration_s must be > 0 and ~pan_amplitude_rad finite")
            sys.exit(1)
        self.stamps = {t: [] for t, _ in RATE_TOPICS}
        self.latest = {}
        self.best = None          # (distinct classes, images) of the richest view so far
        self.next_sample_s = 0.0
        self.collisions = 0
        self.blocked = False
        self.subs = [rospy.Subscriber(t, c, self.on_msg, callback_args=t, queue_size=5) for t, c in RATE_TOPICS]
        self.subs.append(rospy.Subscriber("collisions", CollisionEvent, self.on_collision))
        self.cmd = rospy.Publisher("cmd_vel", Twist, queue_size=1)
        self.pan = rospy.Publisher("camera/pan_cmd", Float64, queue_size=1)

    def on_msg(self, msg, topic):
        stamp = msg.header.stamp.to_sec()
        self.stamps[topic].append(stamp)
        if not isinstance(msg, Image):
            return
        self.latest[topic] = msg
        if topic == "camera/depth/image_raw":
            self.blocked = self.is_blocked(msg)
        if topic == "camera/semantic/image_raw" and stamp >= self.next_sample_s:
            self.next_sample_s = stamp + 0.5
            needed = ["camera/rgb/image_raw", "camera/depth/image_raw"]
            if all(n in self.latest and self.latest[n].header.stamp == msg.header.stamp for n in needed):
                label = struct.unpack_from("<%dH" % (msg.width * msg.height), msg.data)
                distinct = len(set(label[::97]))
                if self.best is None or distinct > self.best[0]:
                    self.best = (distinct, [self.latest[needed[0]], self.latest[needed[1]], msg])

    def on_collision(self, msg):
        self.collisions += 1
        self.bumped = True

    @staticmethod
    def is_blocked(depth):
        """True when the band ahead at robot height is closer than 0.9 m or mostly invalid
        (closer than the sensor's 0.5 m minimum)."""
        w, near, invalid, total = depth.width, 0, 0, 0
        for r in range(depth.height // 3, depth.height, 24):
            vals = struct.unpack_from("<%df" % w, depth.data, r * depth.step)
            for v in vals[w // 4: 3 * w // 4: 8]:
                total += 1
                if v != v:
                    invalid += 1
                elif v < 0.9:
                    near += 1
        return near > 0.05 * total or invalid > 0.6 * total

    def run(self):
        rospy.loginfo("scripted driver: %.0f sim seconds", self.duration_s)
        while rospy.Time.now().to_sec() == 0.0 and not rospy.is_shutdown():
            rospy.sleep(0.05)
        start = rospy.Time.now().to_sec()
        self.bumped = False
        state, state_end, turns, forward_time = "scan", start + 7.0, 0, 0.0
        rate = rospy.Rate(20)
        while not rospy.is_shutdown():
            now = rospy.Time.now().to_sec()
            if now - start > self.duration_s:
                break
            twist, pan = Twist(), 0.0
            if self.bumped:
                self.bumped = False
                state, state_end = "back", now + 1.0
            if state == "back":
                twist.linear.x = -0.15
                if now > state_end:
                    turns += 1
                    state, state_end = "turn", now + 1.0 + 0.5 * (turns % 4)
            elif state == "turn":
                twist.angular.z = 0.6 if turns % 3 else -0.6
                if now > state_end:
                    state = "forward"
            elif state == "scan":
                # One slow sweep out to each side and back to the front.
                phase = 1.0 - (state_end - now) / 7.0
                pan = self.pan_amplitude * math.sin(2.0 * math.pi * phase)
                if now > state_end:
                    state, forward_time = "forward", 0.0
            else:  # forward, camera ahead
                if self.blocked:
                    turns += 1
                    state, state_end = "turn", now + 1.0 + 0.5 * (turns % 4)
                else:
                    twist.linear.x = 0.25
                    twist.angular.z = 0.1 * math.sin(0.3 * (now - start))
                    forward_time += 0.05
                    if forward_time > 6.0:
                        state, state_end = "scan", now + 7.0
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
            if self.best is not None:
                save_snapshot(self.snapshot_dir, *self.best[1])
                print("wrote %s/{rgb,depth,label}.png (the view with the most classes, t = %.1f s)"
                      % (self.snapshot_dir, self.best[1][0].header.stamp.to_sec()))
            else:
                print("no images received: no PNGs written", file=sys.stderr)


if __name__ == "__main__":
    rospy.init_node("scripted_driver")
    Driver().run()
