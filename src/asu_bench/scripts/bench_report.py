#!/usr/bin/python3
"""Report of an asu_bench exploration sweep (the experiments of the paper's Section 4).

  bench_report.py --out OUT_DIR IN_DIR [IN_DIR ...]

Every IN_DIR (a shard) holds runs/<scene>__<method>.csv and .json, written by the runner. The run
files of all inputs are checked (header, fields, numbers; the same options everywhere; a run id
found twice must have the same deterministic content), copied into OUT_DIR/runs/ (runs already
there are inputs too) and reported into OUT_DIR: metrics.csv (every row, verbatim, sorted),
summary.json (the targets, averages per method over the generated scenes, finals per scene),
report.md and plots/*.png. Exit 0 (missing runs are reported, not fatal), 1 on bad input.
Headless: matplotlib's Agg backend; outputs are byte-for-byte deterministic for the same runs.
"""
import argparse
import csv
import json
import math
import os
import re
import shutil
import statistics
import sys

try:
    os.environ.setdefault("MPLBACKEND", "Agg")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError:  # e.g. a pyenv python first in PATH: Debian's python3 has python3-matplotlib.
    if os.path.exists("/usr/bin/python3") and os.path.realpath(sys.executable) != \
            os.path.realpath("/usr/bin/python3") and __name__ == "__main__":
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    raise

METHODS = ("ours", "occupancy_only", "semantic_only", "nearest_frontier", "dijkstra",
           "fixed_forward")
COLOURS = {"ours": "#d62728", "occupancy_only": "#2ca02c", "semantic_only": "#9467bd",
           "nearest_frontier": "#e377c2", "dijkstra": "#1f77b4", "fixed_forward": "#ff7f0e"}
EXTRA_COLOURS = ("#8c564b", "#7f7f7f", "#bcbd22", "#17becf")
HEADER = ("scene,method,sample,sim_time_s,time_s,distance_m,observed_voxels,correct_voxels,"
          "labelled_voxels,gt_voxels,voxel_accuracy,objects_identified,objects_total,entropy_nats,"
          "geometric_entropy_nats,semantic_entropy_nats,nbv_reached,collisions,planner_state,"
          "render_ms,fusion_ms,occupancy_ms,semantic_ms,planner_ms,planning_wait_ms").split(",")
STRING_COLUMNS = {"scene", "method", "planner_state"}
STAGES = ("render", "fusion", "occupancy", "semantic", "planner", "planning_wait")
WALL_COLUMNS = {"time_s"} | {s + "_ms" for s in STAGES}  # differ between executions
# JSON fields that differ between executions (command: per shard; final.time_s, stage_ms: wall).
WALL_JSON_FIELDS = ("replan_ms", "frames", "wall_s", "command", "stage_ms") + \
    tuple("final." + c for c in sorted(WALL_COLUMNS))
PER_SHARD_OPTIONS = frozenset()  # options keys allowed to differ between shards (none for now)
SCENE_KINDS = ("generated", "file")
THRESHOLD = 0.9
DPI = 120
NUM = "number"
META_FIELDS = (("run_id", str), ("scene", str), ("scene_kind", str), ("scene_name", str),
               ("floor_area_m2", NUM), ("objects_total", NUM), ("gt_voxels", NUM),
               ("method", str), ("end", dict), ("end.state", str), ("end.sim_time_s", NUM),
               ("replan_ms", list), ("frames", NUM), ("wall_s", NUM), ("options", dict),
               ("command", str), ("expected_runs", list))
SCENE_FIELDS = ("scene_kind", "scene_name", "floor_area_m2", "objects_total", "gt_voxels")


class ReportError(Exception):
    pass


def natural_key(text):
    return [(0, int(t), "") if t.isdigit() else (1, 0, t) for t in re.split(r"(\d+)", text) if t]


def method_key(method):
    return (METHODS.index(method), "") if method in METHODS else (len(METHODS), method)


def is_num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def median(values):
    return statistics.median(values) if values else None


def mean(values):
    values = [v for v in values if v is not None]
    return math.fsum(values) / len(values) if values else None


class Run:
    """One run: its two files, the JSON, the raw CSV rows and the CSV columns as float arrays."""

    def __init__(self, csv_path, json_path):
        self.csv_path, self.json_path = csv_path, json_path
        self.meta = self._load_json()
        self.run_id, self.scene, self.method = (self.meta[k] for k in ("run_id", "scene", "method"))
        self.kind = self.meta["scene_kind"]
        self.lines, self.fields = self._load_csv()
        self.col = {name: np.array([float(f[i]) for f in self.fields])
                    for i, name in enumerate(HEADER) if name not in STRING_COLUMNS}
        self.final = {name: float(values[-1]) for name, values in self.col.items()}

    def _load_json(self):
        path = self.json_path
        try:
            with open(path, encoding="utf-8") as f:
                meta = json.load(f)
        except json.JSONDecodeError as e:
            raise ReportError("%s: line %d column %d: invalid JSON: %s" % (path, e.lineno, e.colno,
                                                                           e.msg))
        except (OSError, UnicodeDecodeError) as e:
            raise ReportError("%s: cannot read: %s" % (path, e))
        if not isinstance(meta, dict):
            raise ReportError("%s: not a JSON object" % path)
        for key, kind in META_FIELDS:
            value, ok = meta, True
            for part in key.split("."):
                ok = isinstance(value, dict) and part in value
                if not ok:
                    raise ReportError("%s: field '%s' is missing" % (path, key))
                value = value[part]
            ok = is_num(value) if kind is NUM else isinstance(value, kind)
            if not ok:
                raise ReportError("%s: field '%s' must be a %s, not %s" % (
                    path, key, kind if kind is NUM else kind.__name__, json.dumps(value)[:60]))
        for key, test, what in (("replan_ms", is_num, "numbers"),
                                ("expected_runs", lambda v: isinstance(v, str), "strings")):
            if not all(test(v) for v in meta[key]):
                raise ReportError("%s: field '%s' must be a list of %s" % (path, key, what))
        if meta["scene_kind"] not in SCENE_KINDS:
            raise ReportError("%s: field 'scene_kind' must be one of %s, not '%s'" % (
                path, "/".join(SCENE_KINDS), meta["scene_kind"]))
        stem = os.path.basename(path)[:-len(".json")]
        if meta["run_id"] != stem or stem != "%s__%s" % (meta["scene"], meta["method"]):
            raise ReportError("%s: field 'run_id' is '%s': expected '%s' = '<scene>__<method>'" % (
                path, meta["run_id"], stem))
        return meta

    def _load_csv(self):
        path = self.csv_path
        try:
            with open(path, encoding="utf-8", newline="") as f:
                text = f.read()
        except (OSError, UnicodeDecodeError) as e:
            raise ReportError("%s: cannot read: %s" % (path, e))
        raw = [line[:-1] if line.endswith("\r") else line for line in text.split("\n")]
        if not raw or raw[0] != ",".join(HEADER):
            raise ReportError("%s: line 1: header differs from the expected header:\n  %s" % (
                path, ",".join(HEADER)))
        lines, fields, last_sample = [], [], None
        for number, line in enumerate(raw[1:], start=2):
            if not line.strip():
                continue
            row = next(csv.reader([line]))
            if len(row) != len(HEADER):
                raise ReportError("%s: line %d: %d fields, expected %d" % (path, number, len(row),
                                                                          len(HEADER)))
            for name, value in zip(HEADER, row):
                if name in STRING_COLUMNS:
                    continue
                try:
                    float(value)
                except ValueError:
                    raise ReportError("%s: line %d: column '%s': not a number: '%s'" % (
                        path, number, name, value))
            for name in ("scene", "method"):
                if row[HEADER.index(name)] != self.meta[name]:
                    raise ReportError("%s: line %d: column '%s' is '%s', the JSON says '%s'" % (
                        path, number, name, row[HEADER.index(name)], self.meta[name]))
            sample = float(row[HEADER.index("sample")])
            if last_sample is not None and sample <= last_sample:
                raise ReportError("%s: line %d: column 'sample' does not increase" % (path, number))
            last_sample = sample
            lines.append(line)
            fields.append(row)
        if not lines:
            raise ReportError("%s: no data rows" % path)
        return lines, fields

    def deterministic(self):
        keep = [i for i, name in enumerate(HEADER) if name not in WALL_COLUMNS]
        rows = [[f[i] for i in keep] for f in self.fields]
        meta = json.loads(json.dumps(self.meta))
        for field in WALL_JSON_FIELDS:
            *parents, leaf = field.split(".")
            node = meta
            for part in parents:
                node = node.get(part) if isinstance(node, dict) else None
            if isinstance(node, dict):
                node.pop(leaf, None)
        return rows, meta

    def conflict(self, other):
        """Where the deterministic content of two runs differs, or None."""
        (rows_a, meta_a), (rows_b, meta_b) = self.deterministic(), other.deterministic()
        names = [n for n in HEADER if n not in WALL_COLUMNS]
        for i, (a, b) in enumerate(zip(rows_a, rows_b)):
            if a != b:
                column = next(n for n, x, y in zip(names, a, b) if x != y)
                return "row %d (line %d), column '%s'" % (i + 1, i + 2, column)
        if len(rows_a) != len(rows_b):
            return "%d against %d rows" % (len(rows_a), len(rows_b))
        if meta_a != meta_b:
            key = sorted(k for k in set(meta_a) | set(meta_b) if meta_a.get(k) != meta_b.get(k))[0]
            return "JSON field '%s'" % key
        return None


def load_runs(in_dirs, out_dir):
    """Every run of the inputs (OUT_DIR/runs first); a run id seen twice is kept once."""
    dirs, seen = [], set()
    for d in ([out_dir] if os.path.isdir(os.path.join(out_dir, "runs")) else []) + in_dirs:
        if not os.path.isdir(os.path.join(d, "runs")):
            raise ReportError("%s: no runs/ directory" % d)
        if os.path.realpath(d) not in seen:
            seen.add(os.path.realpath(d))
            dirs.append(d)
    runs = {}
    for d in dirs:
        runs_dir = os.path.join(d, "runs")
        names = sorted(os.listdir(runs_dir))
        stems = sorted({n[:-4] for n in names if n.endswith(".csv")} |
                       {n[:-5] for n in names if n.endswith(".json")})
        for stem in stems:
            csv_path, json_path = (os.path.join(runs_dir, stem + e) for e in (".csv", ".json"))
            if not os.path.isfile(json_path):  # the runner writes the JSON last: interrupted
                print("bench_report: warning: %s has no .json: an unfinished run, skipped" %
                      csv_path, file=sys.stderr)
                continue
            if not os.path.isfile(csv_path):
                raise ReportError("%s: missing (its pair %s exists)" % (csv_path, json_path))
            run = Run(csv_path, json_path)
            first = runs.get(run.run_id)
            if first is None:
                runs[run.run_id] = run
                continue
            where = first.conflict(run)
            if where:
                raise ReportError("run %s differs between %s and %s (%s)" % (
                    run.run_id, first.csv_path, run.csv_path, where))
    if not runs:
        raise ReportError("no run files in %s" % ", ".join(os.path.join(d, "runs") for d in dirs))
    ordered = sorted(runs.values(), key=lambda r: (r.run_id,))
    reference = ordered[0]
    for run in ordered[1:]:
        a, b = reference.meta["options"], run.meta["options"]
        for key in sorted((set(a) | set(b)) - PER_SHARD_OPTIONS):
            if a.get(key, "<missing>") != b.get(key, "<missing>"):
                raise ReportError("option '%s' differs: %s in %s, %s in %s" % (
                    key, json.dumps(a.get(key, "<missing>")), reference.json_path,
                    json.dumps(b.get(key, "<missing>")), run.json_path))
    by_scene = {}
    for run in ordered:
        other = by_scene.setdefault(run.scene, run)
        for key in SCENE_FIELDS:
            if other.meta[key] != run.meta[key]:
                raise ReportError("scene %s: field '%s' differs between %s and %s" % (
                    run.scene, key, other.json_path, run.json_path))
    return sorted(ordered, key=lambda r: (SCENE_KINDS.index(r.kind), natural_key(r.scene),
                                          method_key(r.method)))


def copy_runs(runs, out_dir):
    runs_dir = os.path.join(out_dir, "runs")
    os.makedirs(runs_dir, exist_ok=True)
    for run in runs:
        for path in (run.csv_path, run.json_path):
            target = os.path.join(runs_dir, os.path.basename(path))
            if not (os.path.exists(target) and os.path.samefile(path, target)):
                shutil.copyfile(path, target)


def first_reach(x, y, level):
    """x where y first reaches level, linear between the previous row and the reaching row."""
    hits = np.nonzero(y >= level)[0]
    if hits.size == 0:
        return None
    i = int(hits[0])
    if i == 0:
        return float(x[0])
    return float(x[i - 1] + (level - y[i - 1]) / (y[i] - y[i - 1]) * (x[i] - x[i - 1]))


def run_stats(run, threshold):
    c, f = run.col, run.final
    gt = f["gt_voxels"] if f["gt_voxels"] > 0 else 1.0
    d90 = first_reach(c["distance_m"], c["correct_voxels"], threshold)
    t90 = first_reach(c["time_s"], c["correct_voxels"], threshold)
    sim = f["sim_time_s"]
    return {
        "distance_m": f["distance_m"], "time_s": f["time_s"], "sim_time_s": sim,
        "observed_fraction": f["observed_voxels"] / gt,
        "correct_fraction": f["correct_voxels"] / gt,
        "correct_voxels": f["correct_voxels"], "voxel_accuracy": f["voxel_accuracy"],
        "objects_identified": f["objects_identified"], "objects_total": f["objects_total"],
        "objects_identified_fraction": f["objects_identified"] / f["objects_total"]
        if f["objects_total"] > 0 else 0.0,
        "collisions": f["collisions"], "nbv_reached": f["nbv_reached"],
        "reached": d90 is not None,
        "distance_to_90_m": d90 if d90 is not None else f["distance_m"],
        "time_to_90_s": t90 if t90 is not None else f["time_s"],
        "nbv_ms_median": median(run.meta["replan_ms"]),
        "end_state": run.meta["end"]["state"], "frames": run.meta["frames"],
        "wall_s": run.meta["wall_s"],
        "ms_per_sim_s": {s: f[s + "_ms"] / sim if sim > 0 else None for s in STAGES},
    }


AVERAGED = ("distance_m", "time_s", "sim_time_s", "observed_fraction", "correct_fraction",
            "voxel_accuracy", "objects_identified", "objects_total", "objects_identified_fraction",
            "collisions", "distance_to_90_m", "time_to_90_s", "frames", "wall_s")


def analyse(runs):
    scenes = {}  # scene -> {method: run}, in report order
    for run in runs:
        scenes.setdefault(run.scene, {})[run.method] = run
    stats, per_scene = {}, {}
    for scene, by_method in scenes.items():
        c_star = max(r.final["correct_voxels"] for r in by_method.values())
        meta = next(iter(by_method.values())).meta
        per_scene[scene] = {"kind": meta["scene_kind"], "scene_name": meta["scene_name"],
                            "floor_area_m2": meta["floor_area_m2"], "gt_voxels": meta["gt_voxels"],
                            "objects_total": meta["objects_total"], "c_star_correct_voxels": c_star,
                            "threshold_correct_voxels": THRESHOLD * c_star, "methods": {}}
        for method, run in by_method.items():
            stats[run.run_id] = run_stats(run, THRESHOLD * c_star)
            per_scene[scene]["methods"][method] = stats[run.run_id]
    generated = [s for s, v in per_scene.items() if v["kind"] == "generated"]
    methods = sorted({r.method for r in runs}, key=method_key)

    def gen_runs(method):
        return [scenes[s][method] for s in generated if method in scenes[s]]

    per_method = {}
    for method in methods:
        chosen = [stats[r.run_id] for r in gen_runs(method)]
        if not chosen:
            continue
        entry = {k: mean([st[k] for st in chosen]) for k in AVERAGED}
        replans = [v for r in gen_runs(method) for v in r.meta["replan_ms"]]
        entry.update({"runs": len(chosen), "reached": sum(st["reached"] for st in chosen),
                      "nbv_ms_median": median(replans),
                      "end_states": {e: sum(st["end_state"] == e for st in chosen)
                                     for e in sorted({st["end_state"] for st in chosen})},
                      "ms_per_sim_s": {s: mean([st["ms_per_sim_s"][s] for st in chosen])
                                       for s in STAGES}})
        per_method[method] = entry

    def ours_and(*others):
        return [(stats[scenes[s]["ours"].run_id], [stats[scenes[s][o].run_id] for o in others], s)
                for s in generated if all(m in scenes[s] for m in ("ours",) + others)]

    def ratio_vs(base):
        pairs = [(o["distance_to_90_m"], b[0]["distance_to_90_m"])
                 for o, b, _ in ours_and(base) if o["reached"]]
        den = math.fsum(b for _, b in pairs)
        return (math.fsum(a for a, _ in pairs) / den if pairs and den > 0 else None), len(pairs)

    ours = ours_and()
    acc = [o["voxel_accuracy"] for o, _, _ in ours]
    mpm = [o["distance_m"] / per_scene[s]["floor_area_m2"] for o, _, s in ours
           if per_scene[s]["floor_area_m2"] > 0]
    cvb = [o["correct_voxels"] / max(b[0]["correct_voxels"], b[1]["correct_voxels"])
           for o, b, _ in ours_and("occupancy_only", "semantic_only")
           if max(b[0]["correct_voxels"], b[1]["correct_voxels"]) > 0]
    ours_replans = [v for r in gen_runs("ours") for v in r.meta["replan_ms"]]
    values = {"distance_ratio_vs_dijkstra": ratio_vs("dijkstra") + (0.85, "<="),
              "distance_ratio_vs_nearest_frontier": ratio_vs("nearest_frontier") + (0.75, "<="),
              "final_voxel_accuracy": (mean(acc), len(acc), 0.85, ">="),
              "meters_per_m2": (mean(mpm), len(mpm), 1.0, "<="),
              "combined_vs_best_single": (mean(cvb), len(cvb), 1.0, ">="),
              "nbv_ms_median": (median(ours_replans), len(gen_runs("ours")), None, None)}
    targets = {}
    for key, (value, n, limit, op) in values.items():
        passed = None if limit is None else (
            value is not None and (value <= limit if op == "<=" else value >= limit))
        targets[key] = {"value": value, "limit": limit, "op": op, "pass": passed, "scenes": n}
    expected = sorted({e for r in runs for e in r.meta["expected_runs"]})
    present = {r.run_id for r in runs}
    options = {k: v for k, v in runs[0].meta["options"].items() if k not in PER_SHARD_OPTIONS}
    summary = {key: t["value"] for key, t in targets.items()}
    summary.update({
        "targets": targets, "per_method": per_method, "per_scene": per_scene,
        "ours_not_reached_scenes": [s for o, _, s in ours if not o["reached"]],
        "scenes": {k: sum(v["kind"] == k for v in per_scene.values()) for k in SCENE_KINDS},
        "missing_runs": sorted((e for e in expected if e not in present), key=run_id_key),
        "command": sorted({r.meta["command"] for r in runs}), "options": options})
    if PER_SHARD_OPTIONS:  # their distinct values (JSON text), as the other options can't hold them
        summary["per_shard_options"] = {k: sorted({json.dumps(r.meta["options"].get(k))
                                                   for r in runs}) for k in PER_SHARD_OPTIONS}
    return summary


def run_id_key(run_id):
    scene, _, method = run_id.partition("__")
    return natural_key(scene), method_key(method)


def clean(value):
    """JSON-safe: non-finite floats become null, numpy scalars plain numbers."""
    if isinstance(value, dict):
        return {k: clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [clean(v) for v in value]
    if isinstance(value, (float, np.floating)):
        return float(value) if math.isfinite(value) else None
    if isinstance(value, np.integer):
        return int(value)
    return value


def write_metrics(runs, path):
    """Every row of every run, verbatim; runs are in report order, rows in sample order."""
    with open(path, "w", encoding="utf-8", newline="") as f:
        f.write(",".join(HEADER) + "\n")
        for run in runs:
            f.write("".join(line + "\n" for line in run.lines))


def fmt(value, digits=1, scale=1.0):
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "n/a"
    return "%.*f" % (digits, value * scale)


def table(rows_of_stats, averaged):
    """A table of paper Table 2's form: one row per (method, stats)."""
    head = ["Method", "Distance to 90% [m]", "Time to 90% [s]", "90% reached",
            "Final distance [m]", "Final time [s]", "Observed %", "Correctly labelled %",
            "Accuracy %", "Objects identified (n/total)", "NBV ms median"]
    if not averaged:
        head.insert(-1, "End")
    out = ["| " + " | ".join(head) + " |", "|---" * len(head) + "|"]
    for method, st in rows_of_stats:
        bound = "" if averaged or st["reached"] else "≥"
        digits = 1 if averaged else 0
        cells = [method, bound + fmt(st["distance_to_90_m"]), bound + fmt(st["time_to_90_s"]),
                 "%d/%d" % (st["reached"], st["runs"]) if averaged else
                 ("yes" if st["reached"] else "no"),
                 fmt(st["distance_m"]), fmt(st["time_s"]), fmt(st["observed_fraction"], 1, 100),
                 fmt(st["correct_fraction"], 1, 100), fmt(st["voxel_accuracy"], 1, 100),
                 fmt(st["objects_identified"], digits) + "/" + fmt(st["objects_total"], digits),
                 fmt(st["nbv_ms_median"])]
        if not averaged:
            cells.insert(-1, st["end_state"])
        out.append("| " + " | ".join(cells) + " |")
    return out


def write_report(summary, plots, path):
    out = ["# asu_bench report: active scene understanding sweep", ""]
    out += ["Command%s:" % ("s" if len(summary["command"]) > 1 else ""), ""]
    out += ["    " + c for c in summary["command"]] + [""]
    out += ["Options (the same in every run):", "", "| Option | Value |", "|---|---|"]
    out += ["| %s | `%s` |" % (k, json.dumps(v, sort_keys=True)) for k, v in
            sorted(summary["options"].items())]
    n_gen, n_file = summary["scenes"]["generated"], summary["scenes"]["file"]
    out += ["", "## Targets", "", "Over the %d generated scenes; file scenes (here %d, such as the "
            "bookstore) are not part of the targets or of the averages." % (n_gen, n_file), "",
            "| Target | Value | Limit | Pass | Scenes |", "|---|---|---|---|---|"]
    for key, t in summary["targets"].items():
        out.append("| %s | %s | %s | %s | %d |" % (
            key, fmt(t["value"], 3), "%s %s" % (t["op"], t["limit"]) if t["limit"] is not None
            else "(reported)", {True: "PASS", False: "FAIL", None: "-"}[t["pass"]], t["scenes"]))
    out += ["", "The 90% level of a scene is 0.9 x the most correctly labelled voxels any method "
            "reached there; a run that never reaches it counts its final distance and time "
            "(lower bounds, marked ≥). The distance ratios are ratios of means over the scenes "
            "where ours reached the level and both runs exist. NBV ms: wall-clock time of one "
            "replanning (field update + NBV + A*).", ""]
    out.append("Ours did not reach the 90%% level in: %s." % (
        ", ".join(summary["ours_not_reached_scenes"]) or "none"))
    missing = summary["missing_runs"]
    out += ["", "Missing runs (%d)%s" % (len(missing),
                                         ": " + ", ".join(missing) if missing else ".")]
    out += ["", "## Averages over the %d generated scenes (paper Table 2, Figures 4, 5, 7)" % n_gen,
            ""] + table(summary["per_method"].items(), True)
    for kind, title in (("generated", "Generated scenes"),
                        ("file", "File scenes (not part of the targets or the averages)")):
        scenes = [(s, v) for s, v in summary["per_scene"].items() if v["kind"] == kind]
        if scenes:
            out += ["", "## %s" % title]
        for scene, v in scenes:
            out += ["", "### %s (%s, %.1f m², %d objects; 90%% level %.0f voxels)" % (
                scene, v["scene_name"], v["floor_area_m2"], v["objects_total"],
                v["threshold_correct_voxels"]), ""] + table(v["methods"].items(), False)
    out += ["", "## Compute (generated scenes; mean wall-clock ms per simulated second)", "",
            "| Method | Render | Fusion | Occupancy | Semantic | Planner | Planning wait "
            "| Frames | Wall [s] |", "|---" * 9 + "|"]
    for method, st in summary["per_method"].items():
        cells = [fmt(st["ms_per_sim_s"][s]) for s in STAGES] + [fmt(st["frames"], 0),
                                                                fmt(st["wall_s"])]
        out.append("| %s | %s |" % (method, " | ".join(cells)))
    out += ["", "## Plots (means over the generated scenes)", ""]
    out += ["- [%s](plots/%s)" % (p, p) for p in plots] + [""]
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(out))


# ---- plots (averaged over the generated scenes) ----

def colour(method):
    if method in COLOURS:
        return COLOURS[method]
    return EXTRA_COLOURS[sum(map(ord, method)) % len(EXTRA_COLOURS)]


def series(run, name):
    c = run.col
    gt = np.where(c["gt_voxels"] > 0, c["gt_voxels"], 1.0)
    if name == "correct":
        return c["correct_voxels"] / gt
    if name == "observed":
        return c["observed_voxels"] / gt
    if name == "objects":
        return c["objects_identified"] / np.where(c["objects_total"] > 0, c["objects_total"], 1.0)
    return c[name]


def mean_curve(group, xname, yname, points=200):
    """Mean over runs of y on a common x grid; a finished run holds its last value."""
    xmax = max(float(r.col[xname][-1]) for r in group)
    grid = np.linspace(0.0, xmax, points)
    ys = []
    for run in group:
        x, y = np.maximum.accumulate(run.col[xname]), series(run, yname)
        last = np.append(x[1:] != x[:-1], True)  # of equal x, the last row
        ys.append(np.interp(grid, x[last], np.nan_to_num(y[last])))
    return grid, np.mean(ys, axis=0)


def reach_curve(group, xname, levels=np.linspace(0.0, 1.0, 101)):
    """Mean over runs of the first x at each correct fraction level every run reaches."""
    top = min(float(series(r, "correct").max()) for r in group)
    levels = levels[levels <= top]
    xs = [[first_reach(r.col[xname], series(r, "correct"), f) for r in group] for f in levels]
    return levels, np.array([math.fsum(v) / len(v) for v in xs])


LABELS = {"distance_m": "distance travelled [m]", "time_s": "time [s]",
          "correct": "correctly labelled voxels (fraction of ground truth)",
          "observed": "observed voxels (fraction of ground truth)", "voxel_accuracy": "accuracy",
          "objects": "objects identified (fraction)", "entropy_nats": "total entropy [nats]"}


def panel(ax, groups, xname, yname, swapped=False):
    drawn = False
    for method, group in groups.items():
        if swapped:
            x, y = reach_curve(group, xname)
        else:
            x, y = mean_curve(group, xname, yname)
        if len(x):
            ax.plot(x, y, color=colour(method), label=method, linewidth=1.6)
            drawn = True
    ax.set_xlabel(LABELS["correct" if swapped else xname])
    ax.set_ylabel(LABELS[xname if swapped else yname])
    ax.grid(True, alpha=0.3)
    if drawn:
        ax.legend(fontsize=8)
    else:
        ax.text(0.5, 0.5, "no runs", ha="center", va="center", transform=ax.transAxes)


FIGURES = (  # name, title, methods (None = all), panels (x, y, swapped)
    ("fig4_distance_time_vs_correct.png", "Scanning efficiency (paper Fig. 4)", None,
     (("distance_m", "correct", True), ("time_s", "correct", True))),
    ("fig4_correct_vs_distance.png", "Correctly labelled against distance (Fig. 4)", None,
     (("distance_m", "correct", False),)),
    ("fig4_correct_vs_time.png", "Correctly labelled against time (Fig. 4)", None,
     (("time_s", "correct", False),)),
    ("fig5_accuracy_objects_vs_distance.png", "Segmentation accuracy and objects (paper Fig. 5)",
     None, (("distance_m", "voxel_accuracy", False), ("distance_m", "objects", False))),
    ("fig6_entropy_ablation.png", "Entropy ablation (paper Fig. 6)",
     ("ours", "occupancy_only", "semantic_only"),
     (("distance_m", "correct", False), ("distance_m", "observed", False),
      ("distance_m", "entropy_nats", False))),
    ("fig7_field_vs_dijkstra.png", "Field-guided path against Dijkstra (paper Fig. 7)",
     ("ours", "dijkstra"), (("distance_m", "correct", False), ("time_s", "correct", False))),
)


def write_plots(runs, plots_dir):
    os.makedirs(plots_dir, exist_ok=True)
    generated = [r for r in runs if r.kind == "generated"]
    written = []
    for name, title, methods, panels in FIGURES:
        groups = {}
        for run in generated:
            if methods is None or run.method in methods:
                groups.setdefault(run.method, []).append(run)
        fig, axes = plt.subplots(1, len(panels), figsize=(5.0 * len(panels), 4.0), squeeze=False)
        for ax, (xname, yname, swapped) in zip(axes[0], panels):
            panel(ax, groups, xname, yname, swapped)
        fig.suptitle("%s: mean over %d generated scenes" % (
            title, len({r.scene for r in generated})), fontsize=10)
        fig.tight_layout()
        fig.savefig(os.path.join(plots_dir, name), dpi=DPI, metadata={"Software": None})
        plt.close(fig)
        written.append(name)
    return written


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", required=True, help="output directory (may be an input)")
    parser.add_argument("inputs", nargs="+", metavar="IN_DIR", help="directory holding runs/")
    args = parser.parse_args(argv)
    try:
        runs = load_runs(args.inputs, args.out)
        summary = clean(analyse(runs))
        copy_runs(runs, args.out)
        write_metrics(runs, os.path.join(args.out, "metrics.csv"))
        with open(os.path.join(args.out, "summary.json"), "w", encoding="utf-8") as f:
            f.write(json.dumps(summary, sort_keys=True, indent=2, allow_nan=False) + "\n")
        plots = write_plots(runs, os.path.join(args.out, "plots"))
        write_report(summary, plots, os.path.join(args.out, "report.md"))
    except (ReportError, OSError) as e:
        print("bench_report: error: %s" % e, file=sys.stderr)
        return 1
    missing = summary["missing_runs"]
    print("bench_report: %d runs -> %s%s" % (len(runs), args.out, " (%d missing runs)" % len(
        missing) if missing else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
