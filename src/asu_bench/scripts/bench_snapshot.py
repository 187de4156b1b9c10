#!/usr/bin/python3
"""Report of a sweep that is still running, or was cut off: the scenes whose runs are all complete.

  bench_snapshot.py SWEEP_OUT RESULTS_DIR

SWEEP_OUT is a sweep's --out (its runs/ is read, never changed). RESULTS_DIR gets report.md,
summary.json, metrics.csv, plots/ and runs/ of the scenes whose every expected run is complete
(what `asu_bench merge` writes for them), in_progress/ with the complete runs of the other scenes,
and SWEEP_OUT's provenance.txt; its other files (a README) stay. With no complete scene yet only
in_progress/ and provenance.txt change. The sweep continues from RESULTS_DIR alone: copy its runs/
and in_progress/ into a new SWEEP_OUT/runs/ and run the same sweep command there.
"""
import glob
import os
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_report  # noqa: E402
import bench_runs  # noqa: E402

REPORT_FILES = ("report.md", "summary.json", "metrics.csv")


def scene_of(run_id):
    """A run id is SCENE__METHOD (asu_bench's expected_runs name them so)."""
    return run_id.split("__")[0]


def split_runs(sweep_out, fresh_dir):
    """(complete scenes, the complete runs, expected run count).

    The runs are what bench_runs.load_runs reads (a run without its .json is unfinished); the
    scenes and their runs are the expected_runs of the run files."""
    if not glob.glob(os.path.join(sweep_out, "runs", "*.json")):
        return [], [], 0  # no run finished yet
    # load_runs takes the folder a fresh sweep would write into (OUT_DIR): one that does not
    # exist, so that only sweep_out's runs are read.
    runs = bench_runs.load_runs([sweep_out], fresh_dir)
    expected = runs[0].meta.get("expected_runs")
    for run in runs:
        if not isinstance(run.meta.get("expected_runs"), list):
            raise bench_report.ReportError("%s: no expected_runs list" % run.json_path)
        if run.meta["expected_runs"] != expected:
            raise bench_report.ReportError(
                "%s expects other runs than %s: two sweeps in one folder" % (run.json_path,
                                                                            runs[0].json_path))
    done = {run.run_id for run in runs}
    scenes = {}
    for run_id in expected:
        scenes.setdefault(scene_of(run_id), []).append(run_id)
    complete = [s for s, ids in scenes.items() if all(i in done for i in ids)]
    return complete, runs, len(expected)


def snapshot(sweep_out, results_dir):
    """Writes RESULTS_DIR as the module says; returns the complete scenes."""
    runs_dir = os.path.join(sweep_out, "runs")
    if not os.path.isdir(runs_dir):
        raise bench_report.ReportError("no %s" % runs_dir)
    with tempfile.TemporaryDirectory(prefix="bench_snapshot_") as tmp:
        complete, done, n_expected = split_runs(sweep_out, os.path.join(tmp, "none"))
        complete_runs = [r for r in done if scene_of(r.run_id) in complete]
        pending_runs = [r for r in done if scene_of(r.run_id) not in complete]
        bench_runs.copy_runs(complete_runs, os.path.join(tmp, "complete"))
        bench_runs.copy_runs(pending_runs, os.path.join(tmp, "pending"))
        if complete:  # the report first: when it fails RESULTS_DIR is left as it was
            report_dir = os.path.join(tmp, "report")
            if bench_report.main(["--out", report_dir, os.path.join(tmp, "complete")]) != 0:
                raise bench_report.ReportError("the report of the complete scenes failed")
        os.makedirs(results_dir, exist_ok=True)
        shutil.rmtree(os.path.join(results_dir, "in_progress"), ignore_errors=True)
        if pending_runs:
            shutil.copytree(os.path.join(tmp, "pending", "runs"),
                            os.path.join(results_dir, "in_progress"))
        provenance = os.path.join(sweep_out, "provenance.txt")
        if os.path.exists(provenance):
            shutil.copyfile(provenance, os.path.join(results_dir, "provenance.txt"))
        if complete:
            for name in ("runs", "plots"):
                shutil.rmtree(os.path.join(results_dir, name), ignore_errors=True)
                shutil.copytree(os.path.join(report_dir, name), os.path.join(results_dir, name))
            for name in REPORT_FILES:
                shutil.copyfile(os.path.join(report_dir, name), os.path.join(results_dir, name))
    print("bench_snapshot: %d of %d runs complete; scenes in the report (%d): %s%s"
          % (len(done), n_expected, len(complete), " ".join(complete) or "none",
             "" if complete else " (the report in %s left as it was)" % results_dir))
    return complete


def main(argv=None):
    args = sys.argv[1:] if argv is None else argv
    if args and args[0] in ("-h", "--help"):
        print(__doc__.strip())
        return 0
    if len(args) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    try:
        snapshot(args[0], args[1])
    except (bench_report.ReportError, OSError) as e:
        print("bench_snapshot: error: %s" % e, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
