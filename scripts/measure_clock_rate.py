#!/usr/bin/python3
"""Prints simulated seconds per wall second of /clock over WALL_SECONDS (after a 2 s warm-up)."""
import sys
import time

import rospy
from rosgraph_msgs.msg import Clock

wall_s = float(sys.argv[1]) if len(sys.argv) > 1 else 10.0
latest = [None]
rospy.init_node("measure_clock_rate", anonymous=True, disable_signals=True)
rospy.Subscriber("/clock", Clock, lambda m: latest.__setitem__(0, m.clock.to_sec()), queue_size=1)
deadline = time.time() + 60.0
while latest[0] is None:
    if time.time() > deadline:
        sys.exit("no /clock within 60 s")
    time.sleep(0.05)
time.sleep(2.0)
t0_wall, t0_sim = time.time(), latest[0]
time.sleep(wall_s)
print("%.3f" % ((latest[0] - t0_sim) / (time.time() - t0_wall)))
