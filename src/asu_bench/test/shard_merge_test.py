#!/usr/bin/python3
"""asu_bench end to end on the hand-made tiny room: one sweep with --jobs 2, the same sweep as two
shards merged by `asu_bench merge`: the same metrics and the same summary, but for the wall-clock
values. Also: a sweep resumed in its own folder runs nothing again.

usage: shard_merge_test.py ASU_BENCH_BINARY TINY_SCENE_YAML
"""
import csv
import json
import os
import subprocess
import sys
import tempfile
import unittest

BINARY, SCENE = sys.argv[1], sys.argv[2]
SWEEP = ["--scenes", "0", "--scene", SCENE, "--no-default-world", "--methods", "ours,dijkstra",
         "--max-sim-time", "15"]
# Columns and summary keys measured by the wall clock (they differ between executions).
WALL_COLUMNS = {"time_s", "render_ms", "fusion_ms", "occupancy_ms", "semantic_ms", "planner_ms",
                "planning_wait_ms"}
WALL_KEYS = {"time_s", "time_to_90_s", "ms_per_sim_s", "nbv_ms_median", "wall_s", "command"}


def run(*args):
    p = subprocess.run([BINARY] + list(args), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, timeout=600)
    if p.returncode != 0:
        raise AssertionError("asu_bench %s failed:\n%s" % (" ".join(args), p.stdout))
    return p.stdout


def deterministic_rows(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [{k: v for k, v in r.items() if k not in WALL_COLUMNS} for r in rows]


def scrub(x):
    if isinstance(x, dict):
        return {k: scrub(v) for k, v in x.items() if k not in WALL_KEYS}
    if isinstance(x, list):
        return [scrub(v) for v in x]
    return x


class ShardMerge(unittest.TestCase):
    def test_shards_merge_to_the_one_sweep(self):
        with tempfile.TemporaryDirectory() as tmp:
            one, s1, s2, merged = (os.path.join(tmp, d) for d in ("one", "s1", "s2", "merged"))
            run(*(SWEEP + ["--out", one, "--jobs", "2"]))
            run(*(SWEEP + ["--out", s1, "--shard", "1/2"]))
            run(*(SWEEP + ["--out", s2, "--shard", "2/2"]))
            self.assertEqual(sorted(os.listdir(os.path.join(s1, "runs"))),
                             ["tiny_room__ours.csv", "tiny_room__ours.json"])
            run("merge", "--out", merged, s1, s2)
            for d in (one, merged):
                for f in ("metrics.csv", "summary.json", "report.md"):
                    self.assertTrue(os.path.isfile(os.path.join(d, f)), f)
                self.assertEqual(len(os.listdir(os.path.join(d, "plots"))), 6)
            a = deterministic_rows(os.path.join(one, "metrics.csv"))
            b = deterministic_rows(os.path.join(merged, "metrics.csv"))
            self.assertEqual(len(a), 2 * 4)  # two runs, samples at 0, 5, 10, 15 s
            self.assertEqual(a, b)
            with open(os.path.join(one, "summary.json")) as f:
                sa = json.load(f)
            with open(os.path.join(merged, "summary.json")) as f:
                sb = json.load(f)
            self.assertEqual(scrub(sa), scrub(sb))
            self.assertEqual(sa["missing_runs"], [])
            # A shard alone reports the other shard's run as missing.
            with open(os.path.join(s1, "summary.json")) as f:
                self.assertEqual(json.load(f)["missing_runs"], ["tiny_room__dijkstra"])
            # Resuming: every run is complete, nothing runs again.
            out = run(*(SWEEP + ["--out", one, "--no-report"]))
            self.assertIn("2 already complete", out)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]])
