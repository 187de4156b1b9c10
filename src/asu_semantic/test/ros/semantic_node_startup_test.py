#!/usr/bin/python3
"""rostest of asu_semantic_node's start-up checks: a missing or corrupt model file and bad
parameters stop the node with a non-zero exit status and a message naming the path or the
parameter."""
import os
import subprocess
import tempfile
import unittest

import rostest


def run_node(name, *args):
    """Runs the node with private parameters given as _name:=value; returns (status, stderr)."""
    cmd = ["rosrun", "asu_semantic", "asu_semantic_node", "__name:=" + name] + list(args)
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=60)
    return proc.returncode, proc.stderr.decode("utf-8", "replace")


class SemanticNodeStartupTest(unittest.TestCase):
    def test_missing_model_names_the_path(self):
        path = "/nonexistent/asu_semantic_test/semnet_missing.onnx"
        status, err = run_node("semantic_missing_model", "_model_path:=" + path)
        self.assertNotEqual(status, 0, err)
        self.assertIn(path, err)
        self.assertIn("cannot open", err)

    def test_corrupt_model_names_the_path(self):
        folder = tempfile.mkdtemp(prefix="asu_semantic_rostest_")
        path = os.path.join(folder, "corrupt.onnx")
        with open(path, "wb") as f:
            f.write(b"this is not an ONNX network\n" * 40)
        status, err = run_node("semantic_corrupt_model", "_model_path:=" + path)
        self.assertNotEqual(status, 0, err)
        self.assertIn(path, err)

    def test_bad_parameters_are_named(self):
        cases = [
            ("_update_period_s:=-1.0", "~update_period_s"),
            ("_cloud_period_s:=0.0", "~cloud_period_s"),
            ("_max_batch_blocks:=0", "~max_batch_blocks"),
            ("_max_batch_blocks:=many", "~max_batch_blocks"),
            ("_max_blocks_per_update:=-3", "~max_blocks_per_update"),
            ("_relabel_min_input_change:=1.5", "~relabel_min_input_change"),
            ("_object_min_voxels:=0", "~object_min_voxels"),
            ("_frame_id:=", "~frame_id"),
        ]
        for i, (arg, name) in enumerate(cases):
            status, err = run_node("semantic_bad_param_%d" % i, arg)
            self.assertNotEqual(status, 0, arg + ": " + err)
            self.assertIn(name, err, arg)


if __name__ == "__main__":
    rostest.rosrun("asu_semantic", "semantic_node_startup_test", SemanticNodeStartupTest)
