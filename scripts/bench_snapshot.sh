#!/usr/bin/env bash
# A report of a sweep that is still running (or was cut off): the scenes whose runs are all
# complete go into the report, the complete runs of the other scenes are kept beside it, so that
# the sweep can continue on another machine from the results folder alone. No build needed.
#   scripts/bench_snapshot.sh SWEEP_OUT RESULTS_DIR
# SWEEP_OUT: the --out of scripts/bench_exploration.sh. RESULTS_DIR (e.g. docs/results/exploration)
# gets report.md, summary.json, metrics.csv, plots/ and runs/ (= asu_bench merge of the complete
# scenes), in_progress/ (the complete runs of the scenes not finished yet) and provenance.txt; its
# README.md and any other file stay (no complete scene yet: only in_progress/ changes).
# To continue the sweep from RESULTS_DIR:
#   mkdir -p OUT/runs && cp RESULTS_DIR/runs/* OUT/runs/ && cp RESULTS_DIR/in_progress/* OUT/runs/
#   scripts/bench_exploration.sh --out OUT
set -euo pipefail
case "${1:-}" in -h | --help)
  awk 'NR == 1 { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$0"; exit 0 ;;
esac
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if (($# != 2)); then sed -n 2,12p "$0" >&2; exit 2; fi
# Debian's python3 (numpy, matplotlib), not a pyenv one first in PATH.
exec /usr/bin/python3 "$ROOT/src/asu_bench/scripts/bench_snapshot.py" "$1" "$2"
