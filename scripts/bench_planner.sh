#!/usr/bin/env bash
# Planner benchmark (docs/benchmarks.md): one replanning (view scoring field update + NBV + A*)
# on seeded generated 150 m2 houses, with maps from a recorded point of an exploration by the
# whole loop in one process (asu_planner_bench; Release build, one thread).
#   scripts/bench_planner.sh [--json FILE] [--seeds 1,2,3] [--replans N]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
JSON="$ROOT/out/bench_planner.json"
ARGS=()
while (($#)); do
  case "$1" in
    --json) JSON="$2"; shift 2 ;;
    --seeds) ARGS+=(--seeds "$2"); shift 2 ;;
    --replans) ARGS+=(--replans "$2"); shift 2 ;;
    -h|--help) sed -n 2,5p "$0"; exit 0 ;;
    *) echo "bench_planner.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
"$ROOT/scripts/build.sh" asu_planner_bench >/dev/null
asu_source_ws
mkdir -p "$(dirname "$JSON")"
rosrun asu_bench asu_planner_bench --area 150 "${ARGS[@]}" --json "$JSON"
echo "bench_planner.sh: figures in $JSON"
