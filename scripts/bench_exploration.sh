#!/usr/bin/env bash
# The paper's experiments (Section 4, docs/results/): every scene x method of the sweep explored
# by the whole loop in one process (asu_bench, Release build), then the report: metrics.csv,
# summary.json, report.md and plots/ in the output folder.
#   scripts/bench_exploration.sh [--out DIR] [--jobs N] [asu_bench options...]
# Defaults: --out out/bench_exploration, --jobs = the number of cores; the rest is asu_bench's
# (rosrun asu_bench asu_bench --help): 20 houses of 100-250 m2 from seed 1, the bookstore when
# ../shared has it, the six methods. Interrupted? Run the same command again: complete runs stay.
# Many machines: give each `--shard i/n` and its own --out, then
#   rosrun asu_bench asu_bench merge --out DIR SHARD_DIR...
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
OUT="$ROOT/out/bench_exploration"
JOBS="$(nproc)"
ARGS=()
while (($#)); do
  case "$1" in
    --out) OUT="$2"; shift 2 ;;
    --jobs) JOBS="$2"; shift 2 ;;
    -h|--help) sed -n 2,10p "$0"; exit 0 ;;
    *) ARGS+=("$1"); shift ;;
  esac
done
if [[ ! -x "$WS/devel/lib/asu_bench/asu_bench" ]]; then "$ROOT/scripts/setup.sh"; fi
"$ROOT/scripts/build.sh" asu_bench_sweep >/dev/null
asu_source_ws
mkdir -p "$OUT" "$ROS_HOME"
# Which code made the runs: appended once per start (a sweep resumed later adds a line).
{
  printf '%s commit %s' "$(date -u +%Y-%m-%dT%H:%M:%SZ)" "$(git -C "$ROOT" rev-parse HEAD 2>/dev/null || echo unknown)"
  if [[ -n "$(git -C "$ROOT" status --porcelain --untracked-files=no 2>/dev/null)" ]]; then printf ' (with uncommitted changes)'; fi
  printf ' args: --jobs %s %s\n' "$JOBS" "${ARGS[*]:-}"
} >> "$OUT/provenance.txt"
rosrun asu_bench asu_bench --out "$OUT" --jobs "$JOBS" "${ARGS[@]}"
echo "bench_exploration.sh: report in $OUT/report.md, figures in $OUT/plots/, targets in $OUT/summary.json"
