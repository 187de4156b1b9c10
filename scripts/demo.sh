#!/usr/bin/env bash
# The run command (README.md): the robot explores a scene by itself until it is understood.
# Sets up and builds if needed, starts roscore and every node with rosrun (parameters from
# src/asu_planner/config/{exploration,planner}.yaml): the simulator on a generated house (or a
# scene / Gazebo world file), TSDF fusion, occupancy, semantic labelling, the planner, the
# referee (scores against the ground truth) and the LCM bridge; runs until the planner says done
# (or stuck) or --max-sim-time passes; records a rosbag and the LCM log; prints a summary
# (distance, time, coverage, voxel accuracy, collisions); writes the run report with a top-down
# PNG map; stops every process it started, by PID.
#   scripts/demo.sh [--seed N] [--world FILE] [--max-sim-time S] [--out DIR]
#                   [--objective NAME] [--path NAME] [--camera NAME] [--area M2]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

SEED=1
WORLD=""
MAX_SIM_TIME=600
OUT="$ROOT/out/demo"
AREA=60
PLANNER_ARGS=()
while (($#)); do
  case "$1" in
    --seed) SEED="$2"; shift 2 ;;
    --world) WORLD="$(realpath "$2")"; shift 2 ;;
    --max-sim-time) MAX_SIM_TIME="$2"; shift 2 ;;
    --out) OUT="$2"; shift 2 ;;
    --area) AREA="$2"; shift 2 ;;
    --objective) PLANNER_ARGS+=("_objective:=$2"); shift 2 ;;
    --path) PLANNER_ARGS+=("_path:=$2"); shift 2 ;;
    --camera) PLANNER_ARGS+=("_camera:=$2"); shift 2 ;;
    -h|--help) sed -n 2,11p "$0"; exit 0 ;;
    *) echo "demo.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done

if [[ ! -x "$WS/devel/lib/asu_planner/asu_planner_node" || ! -x "$WS/devel/lib/asu_sim/asu_sim_referee" ]]; then
  "$ROOT/scripts/setup.sh"
  "$ROOT/scripts/build.sh"
fi
asu_source_ws
mkdir -p "$OUT" "$ROS_HOME"
rm -f "$OUT/summary.json"
trap asu_stop_all EXIT INT TERM
CONFIG="$ROOT/src/asu_planner/config"

asu_start_roscore "$OUT/roscore.log"
rosparam set /use_sim_time true
rosparam load "$CONFIG/exploration.yaml" /
rosparam load "$CONFIG/planner.yaml" /asu_planner
SCENE_ARGS=(_seed:="$SEED" _target_floor_area_m2:="$AREA")
[[ -n "$WORLD" ]] && SCENE_ARGS+=(_scene_file:="$WORLD")
asu_start asu_sim "$OUT/asu_sim.log" rosrun asu_sim asu_sim_node "${SCENE_ARGS[@]}"
asu_start asu_fusion "$OUT/asu_fusion.log" rosrun asu_fusion asu_fusion_node
asu_start asu_occupancy "$OUT/asu_occupancy.log" rosrun asu_occupancy asu_occupancy_node
asu_start asu_semantic "$OUT/asu_semantic.log" rosrun asu_semantic asu_semantic_node
asu_start asu_sim_referee "$OUT/asu_sim_referee.log" rosrun asu_sim asu_sim_referee
asu_start asu_planner "$OUT/asu_planner.log" rosrun asu_planner asu_planner_node "${PLANNER_ARGS[@]}"
# LCM telemetry: over UDP multicast (recorded by lcm-logger) when this host has a multicast
# route, else the bridge writes the log itself through LCM's file:// provider.
LCM_URL="udpm://239.255.76.67:7667?ttl=0"
rm -f "$OUT/demo.lcmlog"
if ip route get 239.255.76.67 >/dev/null 2>&1 && command -v lcm-logger >/dev/null; then
  asu_start lcm_logger "$OUT/lcm_logger.log" \
    lcm-logger --lcm-url="$LCM_URL" --channel='ASU_.*' --quiet --force "$OUT/demo.lcmlog"
  LCM_LOGGER_PID=${ASU_PIDS[-1]}
  BRIDGE_URL="$LCM_URL"
else
  echo "no multicast route on this host: the bridge writes $OUT/demo.lcmlog through file://"
  LCM_LOGGER_PID=""
  BRIDGE_URL="file://$OUT/demo.lcmlog?mode=w"
fi
asu_start asu_lcm_bridge "$OUT/asu_lcm_bridge.log" rosrun asu_telemetry asu_lcm_bridge _lcm_url:="$BRIDGE_URL"
BRIDGE_PID=${ASU_PIDS[-1]}
# Images are large (3.4 MB per frame set): the bag keeps them at 1 Hz, everything else in full
# (the TSDF and semantic blocks are not recorded: the maps are saved as files at the end).
for t in rgb/image_raw depth/image_raw; do
  asu_start "throttle_${t%%/*}" "$OUT/throttle_${t%%/*}.log" \
    rosrun topic_tools throttle messages "camera/$t" 1.0 "demo/camera/$t" __name:="throttle_${t%%/*}"
done
asu_start rosbag "$OUT/rosbag.log" rosbag record -O "$OUT/demo.bag" /clock /tf /tf_static /odom \
  /ground_truth/odom /camera/rgb/camera_info /collisions /cmd_vel /camera/pan_cmd \
  /demo/camera/rgb/image_raw /demo/camera/depth/image_raw \
  /fusion_status /occupancy_status /obstacle_map /frontiers /semantic/status /semantic/objects \
  /planner/status /planner/nbv /planner/path /planner/markers /referee/score /diagnostics \
  __name:=demo_rosbag
echo "exploring (at most $MAX_SIM_TIME s of sim time; progress every 10 s)..."
rosrun asu_planner exploration_monitor.py _max_sim_time_s:="$MAX_SIM_TIME" \
  _summary_path:="$OUT/summary.json" || echo "demo.sh: the monitor failed (see above)" >&2
rosservice call /save_mesh "path: '$OUT/mesh.ply'" >/dev/null || echo "demo.sh: save_mesh failed (see $OUT/asu_fusion.log)" >&2
rosservice call /save_octomap "path: '$OUT/map.bt'" >/dev/null || echo "demo.sh: save_octomap failed (see $OUT/asu_occupancy.log)" >&2
echo "objects found (count per class):"; timeout 5 rostopic echo -n 1 /semantic/objects | grep "class_name" | sort | uniq -c || true
# The LCM log is complete once its writer closed it (SIGINT), before the report reads it.
kill -INT "$BRIDGE_PID" 2>/dev/null || true
[[ -n "$LCM_LOGGER_PID" ]] && kill -INT "$LCM_LOGGER_PID" 2>/dev/null || true
sleep 2
asu_stop_all
trap - EXIT INT TERM
echo
if [[ -s "$OUT/demo.lcmlog" ]]; then
  rosrun asu_telemetry asu_report "$OUT/demo.lcmlog" --bag "$OUT/demo.bag" --out "$OUT/report" \
    > "$OUT/asu_report.log" 2>&1 && echo "run report: $OUT/report/report.md (plots and the top-down map.png next to it)" \
    || echo "demo.sh: asu_report failed (see $OUT/asu_report.log)" >&2
fi
if [[ -s "$OUT/summary.json" ]]; then
  /usr/bin/python3 - "$OUT/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
p, r = s.get("planner") or {}, s.get("referee") or {}
print("summary (%s):" % s["ended"])
print("  sim time        %8.1f s" % s["sim_time_s"])
if r:
    print("  distance        %8.1f m" % r["distance_m"])
    print("  coverage        %8.1f %% of the observable ground-truth surface voxels observed" % (100 * r["observed_fraction"]))
    print("  labelled right  %8.1f %% of them correctly (voxel accuracy %.1f %% of the observed)" % (100 * r["correct_fraction"], 100 * r["voxel_accuracy"]))
    print("  objects         %8d of %d identified" % (r["objects_identified"], r["objects_total"]))
    print("  collisions      %8d" % r["collisions"])
if p:
    print("  next best views %8d chosen, %d reached" % (p["nbv_targets"], p["nbv_reached"]))
PY
fi
echo "demo finished: summary $OUT/summary.json, bag $OUT/demo.bag, LCM log $OUT/demo.lcmlog,"
echo "  mesh $OUT/mesh.ply, OctoMap $OUT/map.bt, report $OUT/report, logs in $OUT"
