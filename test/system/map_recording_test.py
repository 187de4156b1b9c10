#!/usr/bin/python3
"""System test of scripts/map_recording.sh: a 30-frame recording of a generated house written by
asu_sim_recording in each layout (TUM, Redwood, 7-Scenes; a recording world tilted against the
simulator's map), mapped by the player, fusion, occupancy and semantic nodes; every output file is
there and well-formed, the floor was found, and the labelled voxels lie on the simulator's
ground-truth surface (which checks poses, depth scale and floor fit together), and the report's
two figures without ground truth (the floor plane's share labelled floor, the bounding wall planes'
share labelled wall) are there as shares; their targets are not asserted here (the labelling is
the network's). Then the real TUM frame pair as a one-frame recording (skipped when ../shared is
absent)."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import rostest

HERE = os.path.dirname(os.path.realpath(__file__))
ROOT = os.path.realpath(os.path.join(HERE, "..", ".."))
SCRIPT = os.path.join(ROOT, "scripts", "map_recording.sh")
SAMPLES = os.path.realpath(os.path.join(ROOT, "..", "shared", "data", "rgbd_samples"))


def run(cmd, log):
    with open(log, "w") as f:
        return subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT, timeout=600).returncode


class MapRecordingTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="asu_map_recording_test_")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def check_outputs(self, out, log):
        for name in ("mesh.ply", "map.bt", "labelled_surface.ply", "class_shares.json",
                     "summary.json", "summary.md", "labelled_map.png", "player_info.json"):
            path = os.path.join(out, name)
            self.assertTrue(os.path.getsize(path) > 0 if os.path.exists(path) else False,
                            "%s missing or empty (log %s)" % (name, log))
        with open(os.path.join(out, "mesh.ply"), "rb") as f:
            self.assertEqual(f.read(4), b"ply\n")
        with open(os.path.join(out, "map.bt"), "rb") as f:
            self.assertTrue(f.read(28).startswith(b"# Octomap OcTree binary file"))
        with open(os.path.join(out, "labelled_surface.ply"), "rb") as f:
            self.assertIn(b"property ushort class", f.read(2000))
        with open(os.path.join(out, "labelled_map.png"), "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        self.assertTrue(os.path.exists(os.path.join(out, "report", "report.md")))
        with open(os.path.join(out, "summary.json")) as f:
            return json.load(f)

    def check_room_figures(self, s, walls_required):
        """Both figures are in summary.json as numbers in [0, 1] (the wall figure may be None
        when walls_required is false, and then no wall plane was found)."""
        for key in ("floor_plane_labelled_floor", "wall_planes_labelled_wall"):
            self.assertIn(key, s)
        room = s["room_planes"]
        floor = s["floor_plane_labelled_floor"]
        self.assertIsInstance(floor, float, room["floor_source"])
        self.assertTrue(0.0 <= floor <= 1.0, floor)
        self.assertGreater(room["floor_plane_voxels"], 0)
        wall = s["wall_planes_labelled_wall"]
        if wall is None and not walls_required:
            self.assertEqual(room["wall_planes"], [])
            return
        self.assertIsInstance(wall, float, room["vertical_planes_not_bounding"])
        self.assertTrue(0.0 <= wall <= 1.0, wall)
        self.assertGreater(room["wall_plane_voxels"], 0)
        self.assertGreater(len(room["wall_planes"]), 0)

    def map_sim_recording(self, layout, seed):
        seq = os.path.join(self.tmp, "seq_" + layout)
        out = os.path.join(self.tmp, "out_" + layout)
        log = os.path.join(self.tmp, layout + ".log")
        rc = run(["rosrun", "asu_recordings", "asu_sim_recording", "--out", seq, "--format", layout,
                  "--frames", "30", "--seed", str(seed)], log)
        self.assertEqual(rc, 0, "asu_sim_recording failed, see " + log)
        rc = run([SCRIPT, seq, "--format", layout, "--out", out, "--rate", "0.5"], log)
        self.assertEqual(rc, 0, "map_recording.sh failed, see " + log)
        s = self.check_outputs(out, log)
        self.assertTrue(s["player_info"]["floor_found"], s["player_info"]["floor_message"])
        self.assertEqual(s["player_info"]["format"], layout)
        self.assertTrue(s["player"]["status"].startswith("finished: 30 of 30 frames published"),
                        s["player"]["status"])
        self.assertGreaterEqual(s["fusion"]["frames_integrated"], 27)
        self.assertEqual(s["fusion"]["frames_dropped"], 0)
        self.assertGreaterEqual(s["occupancy"]["frames_inserted"], 20)
        self.assertGreater(s["labelled_voxels"], 2000)
        self.assertAlmostEqual(sum(s["class_shares"].values()), 1.0, places=3)
        self.assertGreater(s["class_shares"].get("floor", 0.0), 0.1)
        gt = s["ground_truth"]
        self.assertGreater(gt["on_surface_fraction"], 0.95, gt)
        self.assertGreater(gt["accuracy_by_true_class"].get("floor", 0.0), 0.8, gt)
        self.check_room_figures(s, walls_required=True)

    def test_tum(self):
        self.map_sim_recording("tum", 1)

    def test_redwood(self):
        self.map_sim_recording("redwood", 2)

    def test_7scenes(self):
        self.map_sim_recording("7scenes", 3)

    def test_real_tum_frame(self):
        if not os.path.exists(os.path.join(SAMPLES, "TUM_depth.png")):
            self.skipTest("no %s/TUM_depth.png" % SAMPLES)
        seq = os.path.join(self.tmp, "seq_real")
        for sub in ("rgb", "depth"):
            os.makedirs(os.path.join(seq, sub))
        shutil.copy(os.path.join(SAMPLES, "TUM_color.png"), os.path.join(seq, "rgb", "1.000000.png"))
        shutil.copy(os.path.join(SAMPLES, "TUM_depth.png"), os.path.join(seq, "depth", "1.000000.png"))
        for name, line in (("rgb.txt", "1.000000 rgb/1.000000.png"),
                           ("depth.txt", "1.000000 depth/1.000000.png"),
                           ("groundtruth.txt", "1.0 0 0 0 0 0 0 1")):
            with open(os.path.join(seq, name), "w") as f:
                f.write(line + "\n")
        out = os.path.join(self.tmp, "out_real")
        log = os.path.join(self.tmp, "real.log")
        self.assertEqual(run([SCRIPT, seq, "--out", out, "--rate", "0.5"], log), 0, "see " + log)
        s = self.check_outputs(out, log)
        self.assertTrue(s["player_info"]["floor_found"], s["player_info"]["floor_message"])
        self.assertEqual(s["fusion"]["frames_integrated"], 1)
        self.assertGreater(s["labelled_voxels"], 500)
        self.assertGreater(s["class_shares"].get("floor", 0.0), 0.05)
        # One frame of a desk: a floor, but no large wall plane need be in view.
        self.check_room_figures(s, walls_required=False)


if __name__ == "__main__":
    rostest.rosrun("asu_system_tests", "map_recording_test", MapRecordingTest)
