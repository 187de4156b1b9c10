#!/usr/bin/python3
"""Tests of scripts/bench_report.py (with its modules bench_runs.py, bench_plots.py) and
scripts/bench_snapshot.py on hand-made
run files (2 generated scenes, 1 file scene, all 6 methods, a few rows each) whose answers are
computed by hand below.

  python3 src/asu_bench/test/bench_report_test.py
"""
import contextlib
import filecmp
import importlib.util
import io
import json
import os
import shutil
import sys
import tempfile
import unittest

try:
    import matplotlib  # noqa: F401
    import numpy  # noqa: F401
except ImportError:  # a pyenv python first in PATH: Debian's python3 has numpy and matplotlib
    if os.path.exists("/usr/bin/python3") and \
            os.path.realpath(sys.executable) != os.path.realpath("/usr/bin/python3"):
        os.execv("/usr/bin/python3", ["/usr/bin/python3", os.path.abspath(__file__)] + sys.argv[1:])
    raise

SCRIPTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts")
spec = importlib.util.spec_from_file_location("bench_report",
                                              os.path.join(SCRIPTS, "bench_report.py"))
br = importlib.util.module_from_spec(spec)
spec.loader.exec_module(br)  # puts scripts/ first in sys.path: its modules bench_runs, bench_plots
import bench_plots  # noqa: E402
import bench_runs  # noqa: E402
import bench_snapshot  # noqa: E402

# As the runner writes them: no "scenes" or "methods" (they choose the runs, not how a run goes).
OPTIONS = {"seed": 1, "camera_rate_hz": 30.0, "semantic_period_s": 1.0,
           "max_sim_time_s": 900.0, "sample_period_s": 10.0, "start_clearance_m": 0.5,
           "model": "semnet_v1.onnx"}
# scene -> (kind, gt voxels, floor area m2, objects)
SCENES = {"house_s2": ("generated", 1000, 50.0, 10), "house_s10": ("generated", 2000, 80.0, 20),
          "bookstore": ("file", 500, 100.0, 5)}
Z = (0, 0, 0, 0, 0)
# Rows: (sim time s, distance m, observed voxels, correct voxels, objects identified).
ROWS = {
    "house_s2": {
        "ours": [Z, (10, 2, 400, 300, 3), (20, 6, 800, 700, 7), (30, 10, 1000, 900, 9)],
        "occupancy_only": [Z, (10, 3, 600, 400, 4), (20, 9, 1000, 800, 8)],
        "semantic_only": [Z, (10, 2, 300, 250, 2), (20, 5, 700, 600, 6)],
        "nearest_frontier": [Z, (10, 5, 500, 400, 4), (20, 10, 800, 600, 6), (30, 15, 900, 700, 7)],
        "dijkstra": [Z, (10, 4, 500, 400, 4), (20, 8, 800, 700, 7), (30, 12, 1000, 850, 9)],
        "fixed_forward": [Z, (10, 4, 300, 200, 2), (20, 8, 500, 400, 4)],
    },
    "house_s10": {
        "ours": [Z, (10, 4, 800, 600, 5), (20, 8, 1600, 1400, 12), (30, 12, 1900, 1700, 18)],
        "occupancy_only": [Z, (10, 4, 1000, 700, 6), (20, 8, 1800, 1500, 14)],
        "semantic_only": [Z, (10, 3, 700, 600, 5), (20, 6, 1200, 1100, 10)],
        "nearest_frontier": [Z, (10, 6, 1000, 800, 6), (20, 12, 1600, 1300, 12),
                             (30, 18, 1900, 1650, 17)],
        "dijkstra": [Z, (10, 5, 800, 600, 5), (20, 10, 1500, 1300, 11), (30, 15, 1800, 1620, 15),
                     (40, 20, 2000, 1800, 19)],
        "fixed_forward": [Z, (10, 4, 600, 400, 3), (20, 8, 1000, 800, 6)],
    },
    "bookstore": dict({m: [Z, (10, 5, 300, 200, 2)] for m in bench_runs.METHODS},
                      ours=[Z, (10, 50, 400, 40, 1)]),  # bad, but not part of the targets
}
REPLAN = {"house_s2": [10.0, 30.0, 20.0], "house_s10": [40.0, 50.0], "bookstore": [1000.0, 1000.0]}
EXPECTED = ["%s__%s" % (s, m) for s in SCENES for m in bench_runs.METHODS]


def write_run(runs_dir, scene, method, rows=None, wall=0.0, options=None, expected=None):
    """Writes <scene>__<method>.csv/.json; wall shifts every wall-clock value."""
    kind, gt, area, objects = SCENES[scene]
    rows = ROWS[scene][method] if rows is None else rows
    lines = [",".join(bench_runs.HEADER)]
    for i, (t, d, obs, corr, objs) in enumerate(rows):
        wait = 0.5 * i + wall
        ms = [str(float(k * 10 * i + wall)) for k in range(1, 6)] + [str(1000.0 * wait)]
        lines.append(",".join([scene, method, str(i), str(float(t)), str(t + wait), str(float(d)),
                               str(obs), str(corr), str(obs), str(gt),
                               str(corr / obs if obs else 0.0), str(objs), str(objects),
                               str(float(5000 - corr)), str(float(3000 - obs)), str(2000.0 - corr),
                               str(i), "0", "exploring" if i + 1 < len(rows) else "done"] + ms))
    run_id = "%s__%s" % (scene, method)
    meta = {"run_id": run_id, "scene": scene, "scene_kind": kind, "scene_name": scene + "_name",
            "scene_seed": 2, "floor_area_m2": area, "objects_total": objects, "gt_voxels": gt,
            "method": method, "objective": "combined", "path_mode": "field_guided",
            "camera_mode": "pan", "end": {"state": "done", "reason": "no NBV left",
                                          "sim_time_s": float(rows[-1][0])},
            "final": {"distance_m": float(rows[-1][1]), "time_s": rows[-1][0] + wall,
                      "correct_voxels": rows[-1][3]},
            "stage_ms": {"render": 100.0 + wall}, "errors": [], "scene_path": "",
            "replan_ms": [v + wall for v in REPLAN[scene]], "frames": 300 + int(wall),
            "wall_s": 20.0 + wall, "options": dict(OPTIONS, **(options or {})),
            "command": "asu_bench --scenes 2 --seed 1 --out shard%d" % int(wall),
            "expected_runs": EXPECTED if expected is None else expected}
    os.makedirs(runs_dir, exist_ok=True)
    with open(os.path.join(runs_dir, run_id + ".csv"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(runs_dir, run_id + ".json"), "w") as f:
        json.dump(meta, f)


def write_all(directory, skip=(), only_scenes=None, **kwargs):
    for scene in SCENES:
        if only_scenes is None or scene in only_scenes:
            for method in bench_runs.METHODS:
                if "%s__%s" % (scene, method) not in skip:
                    write_run(os.path.join(directory, "runs"), scene, method, **kwargs)


def run_report(out, *inputs):
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        rc = br.main(["--out", out] + list(inputs))
    return rc, err.getvalue()


def load_summary(directory):
    with open(os.path.join(directory, "summary.json")) as f:
        return json.load(f)


class BenchReportTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="bench_report_test_")
        cls.all_dir = os.path.join(cls.tmp, "all")
        write_all(cls.all_dir)
        rc, err = run_report(cls.all_dir, cls.all_dir)
        assert rc == 0, err
        cls.summary = load_summary(cls.all_dir)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def dir(self, name):
        return os.path.join(self.tmp, name)

    def test_targets_by_hand(self):
        s, t = self.summary, self.summary["targets"]
        # house_s2: C* = 900 (ours), level 810. ours: 700 at 6 m, 900 at 10 m -> 6 + 110/200*4
        # = 8.2 m. dijkstra: 700 at 8 m, 850 at 12 m -> 8 + 110/150*4 = 164/15 m. nearest_frontier
        # tops at 700: not reached, counts its final 15 m.
        # house_s10: C* = 1800 (dijkstra), level 1620. ours: 1400 at 8 m, 1700 at 12 m
        # -> 8 + 220/300*4 = 164/15 m. dijkstra reaches 1620 exactly at its row at 15 m.
        # nearest_frontier: 1300 at 12 m, 1650 at 18 m -> 12 + 320/350*6 = 612/35 m.
        d2 = s["per_scene"]["house_s2"]["methods"]
        d10 = s["per_scene"]["house_s10"]["methods"]
        self.assertAlmostEqual(d2["ours"]["distance_to_90_m"], 8.2)
        self.assertAlmostEqual(d2["dijkstra"]["distance_to_90_m"], 164 / 15)
        self.assertFalse(d2["nearest_frontier"]["reached"])
        self.assertAlmostEqual(d2["nearest_frontier"]["distance_to_90_m"], 15.0)
        self.assertAlmostEqual(d10["ours"]["distance_to_90_m"], 164 / 15)
        self.assertAlmostEqual(d10["dijkstra"]["distance_to_90_m"], 15.0)
        self.assertAlmostEqual(d10["nearest_frontier"]["distance_to_90_m"], 612 / 35)
        self.assertAlmostEqual(s["per_scene"]["house_s10"]["c_star_correct_voxels"], 1800)
        # time_s = sim time + 0.5 s per sample: ours house_s2 at 20.5+... -> 21 + 0.55*10.5
        self.assertAlmostEqual(d2["ours"]["time_to_90_s"], 21.0 + 0.55 * 10.5)
        # Ratios of means over the scenes both reached: (8.2 + 164/15) / (164/15 + 15) = 287/389;
        # vs NF only house_s10 (NF never reached house_s2's level): (164/15) / (612/35).
        self.assertAlmostEqual(s["distance_ratio_vs_dijkstra"], 287 / 389)
        self.assertAlmostEqual(s["distance_ratio_vs_nearest_frontier"], (164 / 15) / (612 / 35))
        self.assertEqual(s["baseline_not_reached_scenes"],
                         {"dijkstra": [], "nearest_frontier": ["house_s2"]})
        self.assertEqual(t["distance_ratio_vs_dijkstra"],
                         {"value": 287 / 389, "limit": 0.85, "op": "<=", "pass": True,
                          "scenes": 2})
        self.assertTrue(t["distance_ratio_vs_nearest_frontier"]["pass"])
        self.assertEqual(t["distance_ratio_vs_nearest_frontier"]["scenes"], 1)
        # Accuracy: (900/1000 + 1700/1900) / 2; the bookstore's 0.1 is not part of it.
        self.assertAlmostEqual(s["final_voxel_accuracy"], (0.9 + 1700 / 1900) / 2)
        self.assertTrue(t["final_voxel_accuracy"]["pass"])
        self.assertAlmostEqual(s["meters_per_m2"], (10 / 50 + 12 / 80) / 2)
        # Combined vs best single: (900/800 + 1700/1500) / 2.
        self.assertAlmostEqual(s["combined_vs_best_single"], (900 / 800 + 1700 / 1500) / 2)
        # NBV median of ours over the generated scenes: [10, 30, 20, 40, 50] (bookstore excluded).
        self.assertEqual(s["nbv_ms_median"], 30.0)
        self.assertEqual(t["nbv_ms_median"]["pass"], None)
        self.assertEqual(s["ours_not_reached_scenes"], [])
        self.assertEqual(s["missing_runs"], [])
        self.assertEqual(s["scenes"], {"generated": 2, "file": 1})
        self.assertEqual(s["options"], OPTIONS)
        pm = s["per_method"]
        self.assertEqual(list(pm), sorted(bench_runs.METHODS))  # sorted keys in the file
        self.assertEqual(pm["nearest_frontier"]["reached"], 1)
        self.assertAlmostEqual(pm["ours"]["distance_m"], 11.0)
        self.assertAlmostEqual(pm["ours"]["objects_identified_fraction"], (9 / 10 + 18 / 20) / 2)
        self.assertAlmostEqual(pm["ours"]["observed_fraction"], (1.0 + 1900 / 2000) / 2)

    def test_metrics_sorted_and_verbatim(self):
        with open(os.path.join(self.all_dir, "metrics.csv")) as f:
            lines = f.read().splitlines()
        self.assertEqual(lines[0], ",".join(bench_runs.HEADER))
        expected = []
        for scene in ("house_s2", "house_s10", "bookstore"):  # generated first, natural order
            for method in bench_runs.METHODS:
                with open(os.path.join(self.all_dir, "runs", "%s__%s.csv" % (scene, method))) as f:
                    expected += f.read().splitlines()[1:]
        self.assertEqual(lines[1:], expected)

    def test_report_and_plots(self):
        with open(os.path.join(self.all_dir, "report.md")) as f:
            report = f.read()
        for text in ("| distance_ratio_vs_dijkstra | 0.738 | <= 0.85 | PASS | 2 |",
                     "### bookstore", "not part of the targets", "Missing runs (0).",
                     "asu_bench --scenes 2 --seed 1 --out shard0",
                     "(plots/fig7_field_vs_dijkstra.png)"):
            self.assertIn(text, report)
        for name, *_ in bench_plots.FIGURES:
            with open(os.path.join(self.all_dir, "plots", name), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")

    def test_target_value_shows_the_digits_that_decide(self):
        text = br.target_value_text
        self.assertEqual(text(0.999664611536698, 1.0), "0.9997")  # not "1.000" beside FAIL
        self.assertEqual(text(0.85004, 0.85), "0.85004")
        self.assertEqual(text(0.8144336, 0.85), "0.814")
        self.assertEqual(text(1.0, 1.0), "1.000")
        self.assertEqual(text(18.6302, None), "18.630")
        self.assertEqual(text(None, 0.85), "n/a")
        self.assertEqual(text(0.9999999999, 1.0), "1.000000")  # at most 6 decimals

    def test_merge_is_identical_to_one_dir(self):
        a, b, merged = self.dir("shard_a"), self.dir("shard_b"), self.dir("merged")
        write_all(a, only_scenes=("house_s2", "bookstore"))
        write_all(b, only_scenes=("house_s10",), wall=1.0)
        # The same run in both shards, other wall-clock values: fine, shard A's copy is kept.
        write_run(os.path.join(b, "runs"), "house_s2", "ours", wall=1.0)
        self.assertEqual(run_report(merged, a, b), (0, ""))
        one = self.dir("one")
        write_all(one, only_scenes=("house_s2", "bookstore"))
        write_all(one, only_scenes=("house_s10",), wall=1.0)
        self.assertEqual(run_report(one, one), (0, ""))
        self.assertEqual(run_report(a, a, b), (0, ""))  # OUT_DIR = an input
        names = ["metrics.csv", "summary.json", "report.md"] + \
            [os.path.join("plots", n) for n, *_ in bench_plots.FIGURES] + \
            [os.path.join("runs", n) for n in sorted(os.listdir(os.path.join(one, "runs")))]
        for other in (merged, a):
            match, mismatch, errors = filecmp.cmpfiles(one, other, names, shallow=False)
            self.assertEqual((mismatch, errors), ([], []), other)
        self.assertEqual(load_summary(one)["command"],
                         ["asu_bench --scenes 2 --seed 1 --out shard0",
                          "asu_bench --scenes 2 --seed 1 --out shard1"])

    def test_methods_and_scenes_missing(self):
        d = self.dir("few")
        write_run(os.path.join(d, "runs"), "house_s2", "ours")
        write_run(os.path.join(d, "runs"), "bookstore", "dijkstra")
        self.assertEqual(run_report(d, d), (0, ""))
        s = load_summary(d)
        self.assertEqual(len(s["missing_runs"]), 16)
        self.assertEqual(list(s["per_method"]), ["ours"])
        for key in ("distance_ratio_vs_dijkstra", "combined_vs_best_single"):
            self.assertEqual((s[key], s["targets"][key]["pass"]), (None, False))
        self.assertAlmostEqual(s["meters_per_m2"], 0.2)
        for name, *_ in bench_plots.FIGURES:
            self.assertTrue(os.path.isfile(os.path.join(d, "plots", name)))

    def test_conflicting_duplicate(self):
        a, b = self.dir("conflict_a"), self.dir("conflict_b")
        write_all(a)
        rows = list(ROWS["house_s2"]["ours"])
        rows[2] = (20, 6.5, 800, 700, 7)  # 6 m in shard A
        write_run(os.path.join(b, "runs"), "house_s2", "ours", rows=rows)
        rc, err = run_report(self.dir("conflict_out"), a, b)
        self.assertEqual(rc, 1)
        self.assertIn(os.path.join(a, "runs", "house_s2__ours.csv"), err)
        self.assertIn(os.path.join(b, "runs", "house_s2__ours.csv"), err)
        self.assertIn("distance_m", err)

    def test_option_mismatch(self):
        a, b = self.dir("options_a"), self.dir("options_b")
        write_all(a, only_scenes=("house_s2",))
        write_all(b, only_scenes=("house_s10",), options={"seed": 2})
        rc, err = run_report(self.dir("options_out"), a, b)
        self.assertEqual(rc, 1)
        self.assertIn("option 'seed' differs", err)

    def test_missing_runs_and_ours_not_reached(self):
        d = self.dir("partial")
        write_all(d, skip=("house_s10__dijkstra", "house_s2__ours"))
        write_run(os.path.join(d, "runs"), "house_s2", "ours", rows=ROWS["house_s2"]["ours"][:3])
        with open(os.path.join(d, "runs", "house_s10__dijkstra.csv"), "w") as f:
            f.write("unfinished run: the runner writes the .json last\n")
        rc, err = run_report(d, d)
        self.assertEqual(rc, 0)
        self.assertIn("house_s10__dijkstra.csv has no .json: an unfinished run, skipped", err)
        s = load_summary(d)
        self.assertEqual(s["missing_runs"], ["house_s10__dijkstra"])
        # house_s2: ours tops at 700 < 0.9 * 800 (occupancy_only): not reached, out of the ratios.
        self.assertEqual(s["ours_not_reached_scenes"], ["house_s2"])
        self.assertFalse(s["per_scene"]["house_s2"]["methods"]["ours"]["reached"])
        # vs dijkstra: house_s2 excluded (ours not reached), house_s10 missing: cannot compute.
        self.assertEqual(s["targets"]["distance_ratio_vs_dijkstra"],
                         {"value": None, "limit": 0.85, "op": "<=", "pass": False, "scenes": 0})
        # house_s10 without dijkstra: C* = 1700 (ours), level 1530: ours 8 + 130/300*4 = 146/15,
        # nearest_frontier 12 + 230/350*6 = 558/35.
        self.assertAlmostEqual(s["distance_ratio_vs_nearest_frontier"], (146 / 15) / (558 / 35))
        self.assertAlmostEqual(s["combined_vs_best_single"], (700 / 800 + 1700 / 1500) / 2)
        with open(os.path.join(d, "report.md")) as f:
            report = f.read()
        self.assertIn("Missing runs (1): house_s10__dijkstra", report)
        self.assertIn("Ours did not reach the 90% level in: house_s2.", report)

    def test_malformed_files(self):
        d = self.dir("malformed")
        write_all(d, only_scenes=("house_s2",))
        path = os.path.join(d, "runs", "house_s2__dijkstra.csv")
        with open(path) as f:
            lines = f.read().splitlines()
        fields = lines[2].split(",")
        fields[bench_runs.HEADER.index("distance_m")] = "abc"
        lines[2] = ",".join(fields)
        with open(path, "w") as f:
            f.write("\n".join(lines) + "\n")
        rc, err = run_report(d, d)
        self.assertEqual(rc, 1)
        self.assertIn(path + ": line 3: column 'distance_m': not a number: 'abc'", err)
        with open(path, "w") as f:
            f.write("\n".join(lines[:2] + [lines[3] + ",1"]) + "\n")
        self.assertIn(path + ": line 3: 26 fields, expected 25", run_report(d, d)[1])
        os.remove(path)
        self.assertIn("house_s2__dijkstra.csv: missing", run_report(d, d)[1])
        write_run(os.path.join(d, "runs"), "house_s2", "dijkstra")
        path = os.path.join(d, "runs", "house_s2__ours.json")
        with open(path) as f:
            meta = json.load(f)
        del meta["end"]["state"]
        with open(path, "w") as f:
            json.dump(meta, f)
        rc, err = run_report(d, d)
        self.assertEqual(rc, 1)
        self.assertIn(path + ": field 'end.state' is missing", err)
        with open(path, "w") as f:
            f.write('{"run_id": "house_s2__ours",\n "scene": }\n')
        self.assertIn(path + ": line 2 column", run_report(d, d)[1])


def snapshot(sweep, results):
    with contextlib.redirect_stderr(io.StringIO()), contextlib.redirect_stdout(io.StringIO()):
        return bench_snapshot.snapshot(sweep, results)


def listing(directory):
    return sorted(os.listdir(directory)) if os.path.isdir(directory) else []


class BenchSnapshotTest(unittest.TestCase):
    """A sweep checkpointed while it runs, continued from the results folder, then complete."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="bench_snapshot_test_")
        self.sweep = os.path.join(self.tmp, "sweep")
        self.results = os.path.join(self.tmp, "results")
        os.makedirs(self.results)
        with open(os.path.join(self.results, "README.md"), "w") as f:
            f.write("kept\n")

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def runs(self, directory):
        return os.path.join(directory, "runs")

    def test_only_complete_scenes_reach_the_report(self):
        write_run(self.runs(self.sweep), "house_s10", "ours")
        with open(os.path.join(self.sweep, "provenance.txt"), "w") as f:
            f.write("2026-12-20T15:00:02Z commit abc args: --jobs 2\n")
        self.assertEqual(snapshot(self.sweep, self.results), [])
        self.assertEqual(listing(self.results), ["README.md", "in_progress", "provenance.txt"])
        self.assertEqual(listing(os.path.join(self.results, "in_progress")),
                         ["house_s10__ours.csv", "house_s10__ours.json"])

        write_all(self.sweep, only_scenes=("house_s2",))
        with open(os.path.join(self.runs(self.sweep), "house_s10__dijkstra.csv"), "w") as f:
            f.write("a run still going: no .json yet\n")
        self.assertEqual(snapshot(self.sweep, self.results), ["house_s2"])
        self.assertEqual(listing(os.path.join(self.results, "in_progress")),
                         ["house_s10__ours.csv", "house_s10__ours.json"])
        self.assertEqual(listing(self.runs(self.results)),
                         sorted("house_s2__%s.%s" % (m, e) for m in bench_runs.METHODS
                                for e in ("csv", "json")))
        # The report is the merge of the complete scene's runs alone.
        alone = os.path.join(self.tmp, "alone")
        write_all(alone, only_scenes=("house_s2",))
        self.assertEqual(run_report(alone, alone), (0, ""))
        names = ["report.md", "summary.json", "metrics.csv"] + \
            [os.path.join("plots", n) for n, *_ in bench_plots.FIGURES]
        self.assertEqual(filecmp.cmpfiles(alone, self.results, names, shallow=False)[1:], ([], []))
        with open(os.path.join(self.results, "README.md")) as f:
            self.assertEqual(f.read(), "kept\n")

    def test_continued_from_the_results_folder_gives_the_full_report(self):
        write_all(self.sweep, only_scenes=("house_s2", "house_s10"), skip=("house_s10__dijkstra",))
        snapshot(self.sweep, self.results)
        # A new machine: the sweep's folder is gone, the results folder is all there is.
        resumed = os.path.join(self.tmp, "resumed")
        os.makedirs(self.runs(resumed))
        for sub in ("runs", "in_progress"):
            for name in listing(os.path.join(self.results, sub)):
                shutil.copyfile(os.path.join(self.results, sub, name),
                                os.path.join(self.runs(resumed), name))
        self.assertEqual(len(listing(self.runs(resumed))), 2 * 11)
        write_run(self.runs(resumed), "house_s10", "dijkstra")
        write_all(resumed, only_scenes=("bookstore",))
        self.assertEqual(snapshot(resumed, self.results), ["house_s2", "house_s10", "bookstore"])
        self.assertNotIn("in_progress", listing(self.results))
        full = os.path.join(self.tmp, "full")
        write_all(full)
        self.assertEqual(run_report(full, full), (0, ""))
        names = ["report.md", "summary.json", "metrics.csv"] + \
            [os.path.join("runs", n) for n in listing(self.runs(full))]
        self.assertEqual(filecmp.cmpfiles(full, self.results, names, shallow=False)[1:], ([], []))

    def test_two_sweeps_in_one_folder_are_refused(self):
        write_run(self.runs(self.sweep), "house_s2", "ours")
        write_run(self.runs(self.sweep), "house_s10", "ours", expected=EXPECTED[:6])
        with self.assertRaises(br.ReportError):
            snapshot(self.sweep, self.results)
        self.assertEqual(listing(self.results), ["README.md"])
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            rc = bench_snapshot.main([os.path.join(self.tmp, "nowhere"), self.results])
        self.assertEqual(rc, 1)
        self.assertIn("bench_snapshot: error: no %s" % os.path.join(self.tmp, "nowhere", "runs"),
                      err.getvalue())


if __name__ == "__main__":
    unittest.main()
