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
import json
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))  # bench_runs, bench_plots
try:
    import numpy as np
    from bench_plots import write_plots  # matplotlib
    from bench_runs import (HEADER, PER_SHARD_OPTIONS, SCENE_KINDS, STAGES, ReportError,
                            copy_runs, first_reach, load_runs, method_key, natural_key)
except ImportError:  # e.g. a pyenv python first in PATH: Debian's python3 has python3-matplotlib.
    if os.path.exists("/usr/bin/python3") and os.path.realpath(sys.executable) != \
            os.path.realpath("/usr/bin/python3") and __name__ == "__main__":
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    raise

THRESHOLD = 0.9


def median(values):
    return statistics.median(values) if values else None


def mean(values):
    values = [v for v in values if v is not None]
    return math.fsum(values) / len(values) if values else None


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
        # Scenes where both reached the level: a baseline that gave up below it (done or stuck
        # early) has no distance to it, and its final distance would make it look shorter.
        pairs = [(o["distance_to_90_m"], b[0]["distance_to_90_m"])
                 for o, b, _ in ours_and(base) if o["reached"] and b[0]["reached"]]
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
        "baseline_not_reached_scenes": {
            base: [s for _, b, s in ours_and(base) if not b[0]["reached"]]
            for base in ("dijkstra", "nearest_frontier")},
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


def target_value_text(value, limit, digits=3):
    """A target's value with the digits it needs: 3 decimals, more while the rounded value would
    read as the limit itself (0.99966 against >= 1.0 prints 0.9997, not 1.000 FAIL)."""
    if value is None or not math.isfinite(value) or limit is None:
        return fmt(value, digits)
    while digits < 6 and value != limit and round(value, digits) == round(limit, digits):
        digits += 1
    return fmt(value, digits)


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
            key, target_value_text(t["value"], t["limit"]),
            "%s %s" % (t["op"], t["limit"]) if t["limit"] is not None
            else "(reported)", {True: "PASS", False: "FAIL", None: "-"}[t["pass"]], t["scenes"]))
    out += ["", "The 90% level of a scene is 0.9 x the most correctly labelled voxels any method "
            "reached there; a run that never reaches it counts its final distance and time "
            "(lower bounds, marked ≥). The distance ratios are ratios of means over the scenes "
            "where both ours and the baseline reached the level. NBV ms: wall-clock time of one "
            "replanning (field update + NBV + A*).", ""]
    out.append("Ours did not reach the 90%% level in: %s." % (
        ", ".join(summary["ours_not_reached_scenes"]) or "none"))
    for base, where in sorted(summary["baseline_not_reached_scenes"].items()):
        out.append("%s did not reach it (left out of its ratio) in: %s." % (
            base, ", ".join(where) or "none"))
    missing = summary["missing_runs"]
    shown = ", ".join(missing[:12]) + (", ... (all of them in summary.json)" if len(missing) > 12
                                         else "")
    out += ["", "Missing runs (%d)%s" % (len(missing), ": " + shown if missing else ".")]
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
