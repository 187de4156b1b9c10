#!/usr/bin/python3
"""rostest of asu_semantic_node fed by asu_sim_node (one_room.yaml) and asu_fusion_node:
semantic/blocks with consistent per-voxel arrays, a full map for a new subscriber,
semantic/status, semantic/cloud with class labels (floor voxels labelled floor), objects and
markers; bad TSDF input is rejected and counted and the node keeps working."""
import math
import os
import struct
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import rospy
import rostest
from asu_msgs.msg import SemanticBlocks, SemanticObjects, SemanticStatus, TsdfBlock, TsdfBlocks
from asu_msgs.srv import SaveGroundTruth
from sensor_msgs.msg import PointCloud2
from std_msgs.msg import Float64
from visualization_msgs.msg import Marker, MarkerArray

NUM_CLASSES = 17
FLOOR_ID = 2
# The voxel layer on the floor (centres at -0.025 and 0.025 m). The layer above it (centres at
# 0.075 m) holds no floor voxels, only wall and furniture bases: with 0.08 m even perfect labels
# would give a floor fraction of about 0.4 in one_room.yaml.
FLOOR_MAX_Z_M = 0.05
# The fraction of the cloud's points below FLOOR_MAX_Z_M that must be labelled floor: the one
# assertion that a bad model fails (a randomly initialised one scores 0.0). The shipped model
# scores 0.98 here; the simulator's ground-truth labels of the same points reach 0.85 to 0.98
# (wall and furniture bases make the rest; the test logs and checks this bound).
FLOOR_FRACTION_MIN = 0.8
GROUND_TRUTH_FLOOR_FRACTION_MIN = 0.7  # keeps the scene and FLOOR_MAX_Z_M meaningful
PAN_TARGET_RAD = 3.0  # camera/pan_cmd: look back
PAN_SETTLE_S = 6.0  # simulated seconds for the turn and its fusion
WAIT_S = 240.0  # wall-clock budget for the first results (the machines are shared and slow)

# Run in its own process: waits for the first full_map on semantic/blocks and prints the number
# of messages before it, its block count and the number of inconsistent blocks in it.
LATE_SUBSCRIBER = """
import threading, rospy
from asu_msgs.msg import SemanticBlocks
rospy.init_node("semantic_late_subscriber", anonymous=True)
seen, done = [], threading.Event()
def on_blocks(m):
    if done.is_set():
        return
    seen.append(m)
    if m.full_map:
        done.set()
sub = rospy.Subscriber("semantic/blocks", SemanticBlocks, on_blocks, queue_size=20)
if not done.wait(60.0):
    raise SystemExit("no full_map within 60 s (%d other messages)" % len(seen))
full = seen[-1]
k = full.num_classes
bad = sum(1 for b in full.blocks
          if not (len(b.voxels) > 0 and len(b.labels) == len(b.voxels) == len(b.confidence) == len(b.has_prev)
                  and len(b.prob) == len(b.prev_prob) == k * len(b.voxels)))
print(len(seen) - 1, len(full.blocks), bad)
"""


def ground_truth_classes(path):
    """{(x, y, z) voxel index: class id} from the simulator's ground-truth PLY (docs/formats.md)."""
    with open(path, "rb") as f:
        data = f.read()
    body = data[data.index(b"end_header\n") + len(b"end_header\n"):]
    classes = {}
    for x, y, z, class_id, _ in struct.iter_unpack("<iiiHH", body):
        classes[(x, y, z)] = class_id
    return classes


def cloud_points(cloud):
    """(x, y, z, label, confidence) of every point, read through the cloud's own field offsets."""
    offsets = {f.name: f.offset for f in cloud.fields}
    endian = ">" if cloud.is_bigendian else "<"
    data = bytes(cloud.data)
    points = []
    for i in range(cloud.width * cloud.height):
        base = i * cloud.point_step
        x, y, z = struct.unpack_from(endian + "fff", data, base + offsets["x"])
        (label,) = struct.unpack_from(endian + "I", data, base + offsets["label"])
        (confidence,) = struct.unpack_from(endian + "f", data, base + offsets["confidence"])
        points.append((x, y, z, label, confidence))
    return points


class SemanticPipelineTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("semantic_pipeline_test")
        cls.lock = threading.Lock()
        cls.blocks = []
        cls.status = None
        cls.cloud = None
        cls.objects = None
        cls.markers = None
        cls.tsdf = None
        cls.subs = [
            rospy.Subscriber("semantic/blocks", SemanticBlocks, cls.on_blocks, queue_size=20),
            rospy.Subscriber("semantic/status", SemanticStatus, cls.on_status, queue_size=10),
            rospy.Subscriber("semantic/cloud", PointCloud2, cls.on_cloud, queue_size=1),
            rospy.Subscriber("semantic/objects", SemanticObjects, cls.on_objects, queue_size=1),
            rospy.Subscriber("semantic/object_markers", MarkerArray, cls.on_markers, queue_size=1),
        ]
        cls.tsdf_pub = rospy.Publisher("tsdf_blocks", TsdfBlocks, queue_size=10)
        cls.pan_pub = rospy.Publisher("camera/pan_cmd", Float64, queue_size=1)

    @classmethod
    def on_blocks(cls, msg):
        with cls.lock:
            if len(cls.blocks) < 50:
                cls.blocks.append(msg)

    @classmethod
    def on_status(cls, msg):
        with cls.lock:
            cls.status = msg

    @classmethod
    def on_cloud(cls, msg):
        with cls.lock:
            cls.cloud = msg

    @classmethod
    def on_objects(cls, msg):
        with cls.lock:
            cls.objects = msg

    @classmethod
    def on_markers(cls, msg):
        with cls.lock:
            cls.markers = msg

    def wait_wall(self, predicate, timeout_s, what):
        # Wall time bounds the wait, also when the simulated clock stalls.
        start = time.time()
        while not rospy.is_shutdown():
            with self.lock:
                if predicate():
                    return
            self.assertLess(time.time() - start, timeout_s, "timed out waiting for " + what)
            time.sleep(0.05)

    def check_block(self, block, num_classes):
        n = len(block.voxels)
        self.assertGreater(n, 0)
        self.assertEqual(len(block.labels), n)
        self.assertEqual(len(block.confidence), n)
        self.assertEqual(len(block.has_prev), n)
        self.assertEqual(len(block.prob), n * num_classes)
        self.assertEqual(len(block.prev_prob), n * num_classes)
        self.assertEqual(list(block.voxels), sorted(set(block.voxels)))
        self.assertLess(max(block.voxels), 512)
        labels = bytearray(block.labels)
        for i in range(n):
            row = block.prob[i * num_classes:(i + 1) * num_classes]
            self.assertAlmostEqual(sum(row), 1.0, places=4)
            self.assertLess(labels[i], NUM_CLASSES)
            self.assertAlmostEqual(row[labels[i]], max(row), places=6)
            self.assertAlmostEqual(block.confidence[i], row[labels[i]], places=6)

    def test_pipeline(self):
        # 1. Blocks, status and cloud arrive and are consistent.
        self.wait_wall(lambda: any(len(m.blocks) > 0 for m in self.blocks), WAIT_S,
                       "semantic/blocks (if asu_semantic_node exited, see its output: the model file?)")
        self.wait_wall(lambda: self.status is not None and self.status.blocks_recomputed > 0
                       and self.status.surface_voxels > 0, 60.0, "semantic/status with labels")
        self.wait_wall(lambda: self.cloud is not None and self.cloud.width > 0, 60.0, "semantic/cloud")
        with self.lock:
            blocks, status, cloud = list(self.blocks), self.status, self.cloud
        for msg in blocks:
            self.assertEqual(msg.header.frame_id, "map")
            self.assertAlmostEqual(msg.voxel_size_m, 0.05)
            self.assertEqual(msg.block_size_voxels, 8)
            self.assertEqual(msg.num_classes, NUM_CLASSES)
            self.assertEqual(len(msg.removed_blocks) % 3, 0)
            for b in msg.blocks:
                self.check_block(b, msg.num_classes)
        self.assertEqual(status.header.frame_id, "map")
        self.assertGreater(status.update_count, 0)
        self.assertGreater(status.tsdf_messages, 0)
        self.assertGreater(status.blocks_total, 0)
        self.assertEqual(len(status.voxels_per_class), NUM_CLASSES)
        self.assertEqual(sum(status.voxels_per_class), status.surface_voxels)
        self.assertGreater(status.total_entropy_nats, 0.0)
        self.assertGreater(status.network_ms, 0.0)
        self.assertGreaterEqual(status.total_ms, status.network_ms)
        self.assertGreater(status.latency_ms, 0.0)
        self.assertTrue(status.model_path.endswith(".onnx"), status.model_path)
        self.assertEqual(cloud.header.frame_id, "map")
        self.assertEqual([f.name for f in cloud.fields], ["x", "y", "z", "rgb", "label", "confidence"])
        points = cloud_points(cloud)
        self.assertTrue(all(p[3] < NUM_CLASSES for p in points))
        self.assertTrue(all(0.0 <= p[4] <= 1.0 + 1e-6 for p in points))
        xs = [p[0] for p in points]
        self.assertGreater(max(xs) - min(xs), 1.0)  # the room seen from inside, not one spot

        # 2. A new subscriber gets the whole map once. A subscriber in another process (rospy
        # shares one connection among the subscribers of a process). An update published while
        # the connection is set up may reach it first, so the full map must come within the
        # first few messages.
        out = subprocess.run([sys.executable, "-c", LATE_SUBSCRIBER], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, timeout=120)
        self.assertEqual(out.returncode, 0, out.stderr.decode())
        before, blocks_in_full, bad = (int(v) for v in out.stdout.decode().split()[-3:])
        self.assertLessEqual(before, 2, "the full map came after %d other messages" % before)
        self.assertGreater(blocks_in_full, 0)
        self.assertEqual(bad, 0, "inconsistent blocks in the full map")

        # 3. Objects and markers (latched): consistent with each other.
        self.wait_wall(lambda: self.objects is not None and self.markers is not None, 60.0, "objects")
        with self.lock:
            objects, markers = self.objects, self.markers
        self.assertEqual(objects.header.frame_id, "map")
        ids = [o.id for o in objects.objects]
        self.assertEqual(ids, sorted(set(ids)))
        for o in objects.objects:
            self.assertGreaterEqual(o.num_voxels, 40)
            self.assertGreater(o.class_id, 3)  # door and furniture only
            self.assertLess(o.class_id, NUM_CLASSES)
            self.assertLessEqual(o.box_min_m.x, o.centroid_m.x)
            self.assertLessEqual(o.centroid_m.x, o.box_max_m.x)
        adds = [m for m in markers.markers if m.action == Marker.ADD]
        self.assertEqual(len(adds), 2 * len(objects.objects))
        self.assertEqual(sorted(m.id for m in adds if m.type == Marker.CUBE), ids)

        # 4. The floor (z < FLOOR_MAX_Z_M) is labelled floor. FLOOR_FRACTION_MIN: top of file.
        # The camera turns to look back first, so that the map holds two views of the room.
        pan_start = rospy.get_rostime()
        for _ in range(5):
            self.pan_pub.publish(Float64(PAN_TARGET_RAD))
            rospy.sleep(0.2)
        settled = pan_start + rospy.Duration(PAN_SETTLE_S)
        self.wait_wall(lambda: self.cloud is not None and self.cloud.header.stamp >= settled, WAIT_S,
                       "a cloud after the camera turned")
        with self.lock:
            cloud, status = self.cloud, self.status
        points = cloud_points(cloud)
        self.assertTrue(all(p[3] < NUM_CLASSES for p in points))
        low = [p for p in points if p[2] < FLOOR_MAX_Z_M]
        self.assertGreater(len(low), 200, "the cloud shows almost no floor")
        fraction = sum(1 for p in low if p[3] == FLOOR_ID) / float(len(low))
        # The same fraction for the simulator's ground truth: the best any model can do. Ground
        # truth holds no voxels below the floor top, so those points take the class above them.
        rospy.wait_for_service("save_ground_truth", timeout=30.0)
        gt_path = os.path.join(tempfile.mkdtemp(prefix="asu_semantic_rostest_"), "gt.ply")
        res = rospy.ServiceProxy("save_ground_truth", SaveGroundTruth)(path=gt_path, voxel_size_m=0.05)
        self.assertTrue(res.success, res.message)
        gt = ground_truth_classes(gt_path)
        gt_floor = 0
        for x, y, z, _, _ in low:
            v = (int(math.floor(x / 0.05)), int(math.floor(y / 0.05)), int(math.floor(z / 0.05)))
            c = gt.get(v, gt.get((v[0], v[1], v[2] + 1)))
            gt_floor += c == FLOOR_ID
        gt_fraction = gt_floor / float(len(low))
        summary = ("%d points, %d below %.2f m: %.3f of them labelled floor (ground truth: %.3f); %d "
                   "blocks, voxels per class %s; model %s"
                   % (len(points), len(low), FLOOR_MAX_Z_M, fraction, gt_fraction, status.blocks_total,
                      list(status.voxels_per_class), status.model_path))
        rospy.loginfo("semantic_pipeline_test: " + summary)
        sys.stderr.write("semantic_pipeline_test: " + summary + "\n")
        # The node runs with its default change gate (~relabel_min_input_change 0.1): once the
        # room is seen, most block changes are noise on voxels already observed, and the gate
        # keeps their labels (0 here would mean the gate is not applied).
        self.assertGreater(status.changes_gated_total, 0, "no block change was gated")
        self.assertLessEqual(status.changes_gated, status.changes_gated_total)
        self.assertGreaterEqual(gt_fraction, GROUND_TRUTH_FLOOR_FRACTION_MIN, summary)
        self.assertGreaterEqual(fraction, FLOOR_FRACTION_MIN,
                                "floor fraction below FLOOR_FRACTION_MIN %.2f: %s" % (FLOOR_FRACTION_MIN, summary))

    def test_bad_input_is_rejected_and_counted(self):
        # The geometry of the real stream, taken from one fusion message.
        geometry = []
        sub = rospy.Subscriber("tsdf_blocks", TsdfBlocks,
                               lambda m: geometry.append((m.voxel_size_m, m.block_size_voxels,
                                                          m.truncation_distance_m, m.integration_count))
                               if not geometry else None,
                               queue_size=1)
        self.wait_wall(lambda: len(geometry) > 0, WAIT_S, "a tsdf_blocks message")
        sub.unregister()
        self.wait_wall(lambda: self.status is not None and self.status.update_count > 0, WAIT_S,
                       "a first semantic update")
        self.wait_wall(lambda: self.tsdf_pub.get_num_connections() >= 1, 30.0, "the node to subscribe")
        with self.lock:
            before = self.status
        voxel, size, trunc, count = geometry[0]
        n = size ** 3
        # Another voxel size without full_volume: the whole message is refused.
        wrong = TsdfBlocks()
        wrong.header.frame_id = "map"
        wrong.voxel_size_m, wrong.block_size_voxels, wrong.truncation_distance_m = 2 * voxel, size, 2 * trunc
        wrong.blocks = [TsdfBlock(index=[500, 500, 500], tsdf_m=[0.0] * n, weight=[1.0] * n, rgb=[0] * (3 * n))]
        self.tsdf_pub.publish(wrong)
        self.wait_wall(lambda: self.status.rejected_messages > before.rejected_messages, 30.0,
                       "the wrong-geometry message to be counted")
        # The right geometry, but blocks with NaN values and wrong sizes: both refused.
        bad = TsdfBlocks()
        bad.header.frame_id = "map"
        bad.voxel_size_m, bad.block_size_voxels, bad.truncation_distance_m = voxel, size, trunc
        bad.integration_count = count
        bad.blocks = [
            TsdfBlock(index=[600, 600, 600], tsdf_m=[float("nan")] * n, weight=[1.0] * n, rgb=[0] * (3 * n)),
            TsdfBlock(index=[601, 600, 600], tsdf_m=[0.0] * (n - 1), weight=[1.0] * n, rgb=[0] * (3 * n)),
        ]
        self.tsdf_pub.publish(bad)
        self.wait_wall(lambda: self.status.rejected_blocks >= before.rejected_blocks + 2, 30.0,
                       "the bad blocks to be counted")
        with self.lock:
            after = self.status
        self.assertEqual(after.rejected_messages, before.rejected_messages + 1)
        self.assertGreater(after.blocks_total, 0)
        # Still working: more updates follow.
        self.wait_wall(lambda: self.status.update_count > after.update_count, 60.0, "more updates")


if __name__ == "__main__":
    rostest.rosrun("asu_semantic", "semantic_pipeline_test", SemanticPipelineTest)
