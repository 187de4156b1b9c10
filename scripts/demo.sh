#!/usr/bin/env bash
# The run command (README.md): starts roscore, the simulator, TSDF fusion, occupancy mapping and
# semantic labelling with rosrun (no roslaunch), drives the robot through a generated house with a
# scripted motion while the camera pans, records a rosbag, prints topic rates and each node's
# status, writes one RGB, depth and label PNG, saves the fused mesh (PLY) and the OctoMap (.bt),
# and stops everything it started.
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

if [[ ! -x "$WS/devel/lib/asu_sim/asu_sim_node" || ! -x "$WS/devel/lib/asu_semantic/asu_semantic_node" ]]; then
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
asu_stop_all
trap - EXIT INT TERM
echo
rosbag info "$OUT/demo.bag" | sed -n '1,12p' || true
echo "demo finished: bag $OUT/demo.bag, images $OUT/{rgb,depth,label}.png, mesh $OUT/mesh.ply,"
echo "  OctoMap $OUT/map.bt, logs in $OUT"
