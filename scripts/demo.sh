#!/usr/bin/env bash
# The run command (README.md): starts roscore, the simulator, TSDF fusion, occupancy mapping and
# semantic labelling with rosrun (no roslaunch), drives the robot through a generated house with a
# scripted motion while the camera pans, records a rosbag and the LCM telemetry (asu_lcm_bridge),
# prints topic rates and each node's status, writes one RGB, depth and label PNG, saves the fused
# mesh (PLY) and the OctoMap (.bt), writes the headless run report (asu_report), and stops
# everything it started.
#   scripts/demo.sh [--seed N] [--duration S] [--out DIR]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

SEED=1
DURATION=30
OUT="$ROOT/out/demo"
while (($#)); do
  case "$1" in
    --seed) SEED="$2"; shift 2 ;;
    --duration) DURATION="$2"; shift 2 ;;
    --out) OUT="$2"; shift 2 ;;
    -h|--help) sed -n 2,5p "$0"; exit 0 ;;
    *) echo "demo.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done

if [[ ! -x "$WS/devel/lib/asu_semantic/asu_semantic_node" || ! -x "$WS/devel/lib/asu_telemetry/asu_lcm_bridge" ]]; then
  "$ROOT/scripts/setup.sh"
  "$ROOT/scripts/build.sh"
fi
asu_source_ws
mkdir -p "$OUT" "$ROS_HOME"
trap asu_stop_all EXIT INT TERM

asu_start_roscore "$OUT/roscore.log"
rosparam set /use_sim_time true
asu_start asu_sim "$OUT/asu_sim.log" rosrun asu_sim asu_sim_node _seed:="$SEED" _real_time_factor:=1.0
asu_start asu_fusion "$OUT/asu_fusion.log" rosrun asu_fusion asu_fusion_node
asu_start asu_occupancy "$OUT/asu_occupancy.log" rosrun asu_occupancy asu_occupancy_node
asu_start asu_semantic "$OUT/asu_semantic.log" rosrun asu_semantic asu_semantic_node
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
# Images are large (3.4 MB per frame set): the bag keeps them at 2 Hz, everything else in full.
for t in rgb/image_raw depth/image_raw semantic/image_raw; do
  asu_start "throttle_${t%%/*}" "$OUT/throttle_${t%%/*}.log" \
    rosrun topic_tools throttle messages "camera/$t" 2.0 "demo/camera/$t" __name:="throttle_${t%%/*}"
done
asu_start rosbag "$OUT/rosbag.log" rosbag record -O "$OUT/demo.bag" /clock /tf /tf_static /odom \
  /ground_truth/odom /camera/rgb/camera_info /collisions /cmd_vel /camera/pan_cmd \
  /demo/camera/rgb/image_raw /demo/camera/depth/image_raw /demo/camera/semantic/image_raw \
  /fusion_status /occupancy_status /obstacle_map /frontiers \
  /semantic/status /semantic/objects /semantic/object_markers __name:=demo_rosbag
rosrun asu_sim scripted_driver.py _duration_s:="$DURATION" _snapshot_dir:="$OUT"
echo
rosservice call /save_mesh "path: '$OUT/mesh.ply'" || echo "demo.sh: save_mesh failed (see $OUT/asu_fusion.log)" >&2
rosservice call /save_octomap "path: '$OUT/map.bt'" || echo "demo.sh: save_octomap failed (see $OUT/asu_occupancy.log)" >&2
echo "last fusion status:"; timeout 5 rostopic echo -n 1 /fusion_status | grep -E "frames_|num_blocks|integrate_ms" || true
echo "last occupancy status:"; timeout 5 rostopic echo -n 1 /occupancy_status | grep -E "frames_|num_|entropy|insert_ms" || true
echo "last semantic status:"; timeout 5 rostopic echo -n 1 /semantic/status | grep -E "update_count|blocks_|surface_voxels|entropy|ms_per_fused_frame|num_objects" || true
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
    > "$OUT/asu_report.log" 2>&1 && echo "run report: $OUT/report/report.md (plots and map.png next to it)" \
    || echo "demo.sh: asu_report failed (see $OUT/asu_report.log)" >&2
fi
rosbag info "$OUT/demo.bag" | sed -n '1,12p' || true
echo "demo finished: bag $OUT/demo.bag, LCM log $OUT/demo.lcmlog, images $OUT/{rgb,depth,label}.png,"
echo "  mesh $OUT/mesh.ply, OctoMap $OUT/map.bt, report $OUT/report, logs in $OUT"
