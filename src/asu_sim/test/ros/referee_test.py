#!/usr/bin/python3
"""rostest of asu_sim_referee: against the simulator's own ground truth (read here from the same
save_ground_truth service), hand-made semantic/blocks give exactly the counts the coverage rules
predict (computed here independently); malformed blocks and messages are rejected without killing
the node or touching what it has; removed_blocks and full_map update the map; distance and
collisions follow the robot; the JSON summary carries the message's fields and is there after the
node is shut down."""
import json
import math
import os
import re
import struct
import tempfile
import threading
import time
import unittest
import xmlrpc.client

import rosgraph
import rospy
import rostest
from asu_msgs.msg import CollisionEvent, ExplorationScore, SemanticBlock, SemanticBlocks
from asu_msgs.srv import SaveGroundTruth
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry

WALL, FLOOR, CEILING, DOOR = 1, 2, 3, 4  # asu_core class catalog ids
STRUCTURE = {WALL, FLOOR, CEILING, DOOR}
CHAIR_INSTANCE = 4  # test/scenes/corridor.yaml
MIN_OBJECT_VOXELS = 40


def load_ply(path):
    """{(x, y, z): (class_id, instance_id)} of the ground-truth PLY (docs/formats.md)."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    n = int(re.search(rb"element voxel (\d+)", data[:end]).group(1))
    gt = {}
    for i in range(n):
        x, y, z, c, inst = struct.unpack_from("<iiiHH", data, end + 16 * i)
        gt[(x, y, z)] = (c, inst)
    return gt


def ring_order():
    """The 26 neighbour offsets: faces, edges, corners, each in scan order dz, dy, dx."""
    offsets = [(dx, dy, dz) for dz in (-1, 0, 1) for dy in (-1, 0, 1) for dx in (-1, 0, 1)
               if (dx, dy, dz) != (0, 0, 0)]
    return sorted(offsets, key=lambda o: abs(o[0]) + abs(o[1]) + abs(o[2]))  # sorted() is stable


def objects_of(gt):
    """Instance ids that count as objects: >= 40 voxels, majority class not structure."""
    per_instance = {}
    for c, inst in gt.values():
        if c > 0 and inst > 0:
            per_instance.setdefault(inst, {}).setdefault(c, 0)
            per_instance[inst][c] += 1
    objects = {}
    for inst, hist in per_instance.items():
        total = sum(hist.values())
        majority = min(hist, key=lambda c: (-hist[c], c))
        if total >= MIN_OBJECT_VOXELS and majority not in STRUCTURE:
            objects[inst] = total
    return objects


def expected_score(gt, labels):
    order = ring_order()
    objects = objects_of(gt)
    observed = correct = 0
    object_correct = {inst: 0 for inst in objects}
    for (x, y, z), (c, inst) in gt.items():
        if c == 0:
            continue
        predicted = labels.get((x, y, z))
        for dx, dy, dz in order:
            if predicted is not None:
                break
            predicted = labels.get((x + dx, y + dy, z + dz))
        if predicted is None:
            continue
        observed += 1
        if predicted == c:
            correct += 1
            if inst in object_correct:
                object_correct[inst] += 1
    identified = sum(1 for inst, n in object_correct.items() if 2 * n >= objects[inst])
    return {"gt_voxels": sum(1 for c, _ in gt.values() if c > 0), "observed_voxels": observed,
            "correct_voxels": correct, "labelled_voxels": len(labels), "objects_total": len(objects),
            "objects_identified": identified}


def block_of(v):
    return (v[0] // 8, v[1] // 8, v[2] // 8)


def make_block(index, items):
    """items: [(linear index, label)]."""
    b = SemanticBlock()
    b.index = list(index)
    b.voxels = [lin for lin, _ in items]
    b.labels = bytes(label for _, label in items)
    b.confidence = [1.0] * len(items)
    return b


def blocks_msg(labels, full_map=False, removed=(), extra_blocks=(), voxel_size_m=0.05):
    by_block = {}
    for (x, y, z), c in labels.items():
        by_block.setdefault(block_of((x, y, z)), []).append((x % 8 + 8 * (y % 8 + 8 * (z % 8)), c))
    msg = SemanticBlocks()
    msg.header.frame_id = "map"
    msg.voxel_size_m = voxel_size_m
    msg.block_size_voxels = 8
    msg.num_classes = 17
    msg.full_map = full_map
    msg.removed_blocks = [i for b in removed for i in b]
    msg.blocks = [make_block(b, sorted(items)) for b, items in sorted(by_block.items())]
    msg.blocks.extend(extra_blocks)
    return msg


class RefereeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("referee_test")
        cls.lock = threading.Lock()
        cls.scores = []
        cls.collisions = 0
        cls.distance_m = 0.0
        cls.last_xy = None
        rospy.Subscriber("referee/score", ExplorationScore, cls.on_score, queue_size=100)
        rospy.Subscriber("collisions", CollisionEvent, cls.on_collision, queue_size=100)
        rospy.Subscriber("ground_truth/odom", Odometry, cls.on_odom, queue_size=100)
        cls.blocks_pub = rospy.Publisher("semantic/blocks", SemanticBlocks, queue_size=10)
        cls.cmd_pub = rospy.Publisher("cmd_vel", Twist, queue_size=10)
        rospy.wait_for_service("save_ground_truth", timeout=60.0)
        path = os.path.join(tempfile.mkdtemp(), "gt.ply")
        # The referee scores against the observable ground truth (its ~observable_only default).
        save = rospy.ServiceProxy("save_ground_truth", SaveGroundTruth)
        res = save(path=path, voxel_size_m=0.0, observable_only=False)
        assert res.success, res.message
        cls.all_gt = load_ply(path)
        res = save(path=path, voxel_size_m=0.0, observable_only=True)
        assert res.success, res.message
        cls.gt = load_ply(path)
        os.remove(path)
        assert 0 < len(cls.gt) < len(cls.all_gt), (len(cls.gt), len(cls.all_gt))
        # The referee subscribes once it has the ground truth, and scores from then on.
        deadline = time.time() + 60.0
        while not rospy.is_shutdown() and cls.blocks_pub.get_num_connections() == 0:
            assert time.time() < deadline, "asu_sim_referee never subscribed to semantic/blocks"
            time.sleep(0.1)

    @classmethod
    def on_score(cls, msg):
        with cls.lock:
            cls.scores.append(msg)

    @classmethod
    def on_collision(cls, msg):
        with cls.lock:
            cls.collisions += 1

    @classmethod
    def on_odom(cls, msg):
        p = msg.pose.pose.position
        with cls.lock:
            if cls.last_xy is not None:
                step = math.hypot(p.x - cls.last_xy[0], p.y - cls.last_xy[1])
                if step <= 1.0:
                    cls.distance_m += step
            cls.last_xy = (p.x, p.y)

    def wait_score(self, predicate, what, timeout_s=30.0):
        """The first score published from now on that satisfies predicate."""
        with self.lock:
            seen = len(self.scores)
        deadline = time.time() + timeout_s
        last = None
        while time.time() < deadline and not rospy.is_shutdown():
            with self.lock:
                new = self.scores[seen:]
                seen = len(self.scores)
            for msg in new:
                last = msg
                if predicate(msg):
                    return msg
            time.sleep(0.05)
        self.fail("no score with %s; last: %s" % (what, last))

    def assert_counts(self, msg, expected):
        for key, value in expected.items():
            self.assertEqual(getattr(msg, key), value, key)
        self.assertAlmostEqual(msg.observed_fraction, expected["observed_voxels"] / expected["gt_voxels"])
        self.assertAlmostEqual(msg.correct_fraction, expected["correct_voxels"] / expected["gt_voxels"])
        if expected["observed_voxels"] > 0:
            self.assertAlmostEqual(msg.voxel_accuracy, expected["correct_voxels"] / expected["observed_voxels"])

    def publish_and_wait(self, msg, labelled, what):
        self.blocks_pub.publish(msg)
        return self.wait_score(lambda m: m.labelled_voxels == labelled, what)

    def test_1_blocks_score_exactly_and_bad_ones_are_rejected(self):
        gt = self.gt
        nothing = expected_score(gt, {})
        self.assertEqual(nothing["objects_total"], 1)  # the chair; walls and floor are structure
        first = self.wait_score(lambda m: True, "any value")
        self.assert_counts(first, nothing)
        self.assertEqual(first.header.frame_id, "map")

        # The chair's blocks and those below them: chair voxels with their class, everything else
        # there (the floor) as wall.
        chair_blocks = {block_of(v) for v, (c, inst) in gt.items() if inst == CHAIR_INSTANCE}
        self.assertTrue(chair_blocks)
        chair_blocks |= {(x, y, z - 1) for x, y, z in chair_blocks}
        labels = {v: (c if inst == CHAIR_INSTANCE else WALL)
                  for v, (c, inst) in gt.items() if c > 0 and block_of(v) in chair_blocks}
        expected = expected_score(gt, labels)
        self.assertEqual(expected["objects_identified"], 1)
        self.assertLess(expected["correct_voxels"], expected["observed_voxels"])
        msg = self.publish_and_wait(blocks_msg(labels), len(labels), "the chair blocks")
        self.assert_counts(msg, expected)

        # A block of side wall (right labels) with, in the same message, two malformed blocks that
        # would label end-wall voxels: only the good one is taken.
        side = sorted(v for v, (c, inst) in gt.items() if inst == 3 and 0 <= v[0] < 8)
        side_block = block_of(side[0])
        side_labels = {v: c for v, (c, _) in gt.items() if c > 0 and block_of(v) == side_block}
        end_wall = sorted(v for v, (c, inst) in gt.items() if inst == 2)
        bad_block = block_of(end_wall[len(end_wall) // 2])
        bad_items = sorted((v[0] % 8 + 8 * (v[1] % 8 + 8 * (v[2] % 8)), WALL)
                           for v in end_wall if block_of(v) == bad_block)
        short = make_block(bad_block, bad_items)
        short.labels = short.labels[:-1]  # labels and voxels differ in size
        out_of_block = make_block(bad_block, bad_items + [(600, WALL)])
        both = dict(labels)
        both.update(side_labels)
        expected_both = expected_score(gt, both)
        self.assertGreater(expected_both["observed_voxels"], expected["observed_voxels"])
        msg = self.publish_and_wait(blocks_msg(side_labels, extra_blocks=[short, out_of_block]), len(both),
                                    "the side-wall block added")
        self.assert_counts(msg, expected_both)

        # A message on another grid is rejected whole; the next good one (removing the side-wall
        # block) is applied: the map is back to the chair blocks only.
        self.blocks_pub.publish(blocks_msg(side_labels, full_map=True, voxel_size_m=0.1))
        msg = self.publish_and_wait(blocks_msg({}, removed=[side_block]), len(labels), "the side block removed")
        self.assert_counts(msg, expected)

        # full_map replaces everything: only the side-wall block is left.
        msg = self.publish_and_wait(blocks_msg(side_labels, full_map=True), len(side_labels), "a full map")
        self.assert_counts(msg, expected_score(gt, side_labels))

    def test_2_distance_and_collisions_follow_the_robot(self):
        with self.lock:
            self.assertEqual(self.collisions, 0)
        # The end wall is 2 m ahead: 0.3 m/s for 9 s drives into it.
        t = Twist()
        t.linear.x = 0.3
        end = rospy.Time.now() + rospy.Duration(9.0)
        while rospy.Time.now() < end and not rospy.is_shutdown():
            self.cmd_pub.publish(t)
            rospy.sleep(0.05)
        self.cmd_pub.publish(Twist())
        rospy.sleep(1.0)
        stamp = rospy.Time.now()
        msg = self.wait_score(lambda m: m.header.stamp > stamp, "a stamp after the drive")
        with self.lock:
            distance_m, collisions = self.distance_m, self.collisions
        self.assertGreater(distance_m, 1.2)
        self.assertAlmostEqual(msg.distance_m, distance_m, delta=0.02)
        self.assertGreaterEqual(collisions, 1)
        self.assertEqual(msg.collisions, collisions)
        self.assertGreater(msg.time_s, 9.0)

    def test_3_summary_file_after_shutdown(self):
        path = rospy.get_param("/asu_sim_referee/summary_path")
        msg = self.wait_score(lambda m: True, "any value")
        with open(path) as f:
            summary = json.load(f)
        self.assertEqual(set(summary), set(ExplorationScore.__slots__))
        self.assertEqual(summary["gt_voxels"], msg.gt_voxels)
        # A last map change, then shut the node down: the file holds the final state.
        labels = {v: c for v, (c, _) in self.gt.items() if c > 0 and v[0] < 0 and v[2] == 0}
        self.blocks_pub.publish(blocks_msg(labels, full_map=True))
        rospy.sleep(0.2)
        shutdown_wall_s = time.time()
        uri = rosgraph.Master("/referee_test").lookupNode("/asu_sim_referee")
        xmlrpc.client.ServerProxy(uri).shutdown("/referee_test", "test done")
        deadline = time.time() + 20.0
        while time.time() < deadline:
            try:
                rosgraph.Master("/referee_test").lookupNode("/asu_sim_referee")
            except rosgraph.MasterError:
                break  # unregistered: the node has gone
            time.sleep(0.1)
        time.sleep(0.5)
        # Written on the way out (as well as at every publication).
        self.assertGreaterEqual(os.path.getmtime(path), shutdown_wall_s)
        with open(path) as f:
            summary = json.load(f)
        self.assertEqual(summary["labelled_voxels"], len(labels))
        self.assertEqual(summary["observed_voxels"], expected_score(self.gt, labels)["observed_voxels"])
        os.remove(path)


if __name__ == "__main__":
    rostest.rosrun("asu_sim", "referee_test", RefereeTest)
