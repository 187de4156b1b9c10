"""Run files of an asu_bench sweep: their format, reading and checking them, copying them.

Part of bench_report.py (the entry point): runs/<scene>__<method>.csv and .json, as the runner
writes them. Run reads and checks one run; load_runs reads every run of the inputs (the same
options everywhere; a run id found twice must have the same deterministic content).
"""
import csv
import json
import os
import re
import shutil
import sys

import numpy as np

METHODS = ("ours", "occupancy_only", "semantic_only", "nearest_frontier", "dijkstra",
           "fixed_forward")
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

