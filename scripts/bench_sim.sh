#!/usr/bin/env bash
# Simulator benchmark (docs/benchmarks.md): Release build, seeded 150 m2 house.
#   scripts/bench_sim.sh [--json FILE] [--seed N]
# render_fps and core_real_time_factor come from asu_sim_bench (the core, one thread);
# real_time_factor is measured on the real node: asu_sim_node with ~real_time_factor 0 (as fast as
# possible), headless (no image subscribers), simulated seconds per wall second from /clock.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
asu_usage_if_help "$@"
JSON="$ROOT/out/bench_sim.json"
SEED=3
while (($#)); do
  case "$1" in
    --json) JSON="$2"; shift 2 ;;
    --seed) SEED="$2"; shift 2 ;;
    *) echo "bench_sim.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
"$ROOT/scripts/build.sh" >/dev/null
asu_source_ws
mkdir -p "$(dirname "$JSON")" "$ROS_HOME" "$ROOT/out"
CORE_JSON="$(mktemp)"
"$WS/devel/lib/asu_sim/asu_sim_bench" --seed "$SEED" --area 150 --json "$CORE_JSON"

trap asu_stop_all EXIT INT TERM
asu_start_roscore "$ROOT/out/bench_roscore.log"
asu_start asu_sim "$ROOT/out/bench_sim_node.log" rosrun asu_sim asu_sim_node _seed:="$SEED" \
  _target_floor_area_m2:=150 _real_time_factor:=0.0 __name:=asu_sim_bench_node
NODE_RTF=$(/usr/bin/python3 "$ROOT/scripts/measure_clock_rate.py" 10.0)
asu_stop_all
trap - EXIT INT TERM

/usr/bin/python3 - "$CORE_JSON" "$JSON" "$NODE_RTF" <<'PY'
import json, sys
core = json.load(open(sys.argv[1]))
core["real_time_factor"] = float(sys.argv[3])
core["real_time_factor_source"] = "asu_sim_node, ~real_time_factor 0, no image subscribers, 10 wall s"
json.dump(core, open(sys.argv[2], "w"), indent=2)
print("node: real time factor %.1f" % core["real_time_factor"])
print("wrote " + sys.argv[2])
PY
rm -f "$CORE_JSON"
