#!/usr/bin/env bash
# A report of a sweep that is still running (or was cut off): the scenes whose runs are all
# complete go into the report, the complete runs of the other scenes are kept beside it, so that
# the sweep can continue on another machine from the results folder alone.
#   scripts/bench_snapshot.sh SWEEP_OUT RESULTS_DIR
# SWEEP_OUT: the --out of scripts/bench_exploration.sh. RESULTS_DIR (e.g. docs/results/exploration)
# gets report.md, summary.json, metrics.csv, plots/ and runs/ (= asu_bench merge of the complete
# scenes) and in_progress/ (the complete runs of the scenes not finished yet); its README.md and
# any other file stay (no complete scene yet: only in_progress/ changes). To continue the sweep:
#   mkdir -p OUT/runs && cp RESULTS_DIR/runs/* OUT/runs/ && cp RESULTS_DIR/in_progress/* OUT/runs/
#   scripts/bench_exploration.sh --out OUT
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
if (($# != 2)); then sed -n 2,11p "$0" >&2; exit 2; fi
SWEEP="$1"
RESULTS="$2"
[[ -d "$SWEEP/runs" ]] || { echo "bench_snapshot.sh: no $SWEEP/runs" >&2; exit 1; }
asu_source_ws
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
mkdir -p "$TMP/complete/runs" "$TMP/pending"
# A run is complete when both its files are there (asu_bench writes the .json last, atomically).
python3 - "$SWEEP/runs" "$TMP" <<'EOF'
import glob, json, os, shutil, sys
runs_dir, tmp = sys.argv[1], sys.argv[2]
done, expected = set(), []
for path in sorted(glob.glob(os.path.join(runs_dir, "*.json"))):
    run_id = os.path.basename(path)[:-len(".json")]
    if not os.path.exists(os.path.join(runs_dir, run_id + ".csv")):
        continue
    done.add(run_id)
    expected = expected or json.load(open(path))["expected_runs"]
scenes = {}
for run_id in expected:
    scenes.setdefault(run_id.split("__")[0], []).append(run_id)
complete = [s for s, ids in scenes.items() if all(i in done for i in ids)]
for run_id in sorted(done):
    target = "complete/runs" if run_id.split("__")[0] in complete else "pending"
    for ext in (".csv", ".json"):
        shutil.copyfile(os.path.join(runs_dir, run_id + ext), os.path.join(tmp, target, run_id + ext))
print("bench_snapshot.sh: %d of %d runs complete; scenes in the report (%d of %d): %s"
      % (len(done), len(expected), len(complete), len(scenes), " ".join(complete) or "none"))
EOF
mkdir -p "$RESULTS"
rm -rf "$RESULTS/in_progress"
if [[ -n "$(ls -A "$TMP/pending")" ]]; then cp -r "$TMP/pending" "$RESULTS/in_progress"; fi
if [[ -f "$SWEEP/provenance.txt" ]]; then cp "$SWEEP/provenance.txt" "$RESULTS/provenance.txt"; fi
if [[ -z "$(ls -A "$TMP/complete/runs")" ]]; then
  echo "bench_snapshot.sh: no scene has all its runs yet: the report in $RESULTS left as it was"
  exit 0
fi
rosrun asu_bench asu_bench merge --out "$TMP/report" "$TMP/complete"
rm -rf "$RESULTS/runs" "$RESULTS/plots"
for f in report.md summary.json metrics.csv; do cp "$TMP/report/$f" "$RESULTS/$f"; done
cp -r "$TMP/report/runs" "$TMP/report/plots" "$RESULTS/"
echo "bench_snapshot.sh: report in $RESULTS/report.md"
