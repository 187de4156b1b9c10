#!/usr/bin/env bash
# Maps a recorded RGB-D sequence (README.md, "Your own robot or recording"): starts roscore, the
# player (asu_recordings asu_rgbd_player, simulated time on /clock), TSDF fusion, occupancy and
# semantic labelling, plays the recording once, and writes into --out: the mesh (mesh.ply), the
# OctoMap (map.bt), the labelled surface (labelled_surface.ply, with a class field), the class
# shares (class_shares.json) and the run report (summary.md / summary.json, the top-down
# labelled_map.png, and asu_report's report/ with the nodes' timing and dropped-frame counts);
# logs of every process in --out. Stops every process it started, by PID.
#   scripts/map_recording.sh DIR [--format auto|tum|redwood|7scenes] [--out DIR] [--rate R]
#                            [--max-frames N] [--camera NAME] [--T-map-world 'x y z qx qy qz qw']
#                            [--depth-encoding 32FC1|16UC1] [--model FILE.onnx]
# --model: the semantic network (asu_semantic_node ~model_path; default the shipped model).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
asu_usage_if_help "$@"

if (($# < 1)) || [[ "$1" == --* ]]; then
  echo "map_recording.sh: the recording's folder comes first (see --help)" >&2
  exit 2
fi
DIR="$(realpath "$1")"
shift
FORMAT=auto
OUT="$ROOT/out/recording"
PLAYER_ARGS=()
SEMANTIC_ARGS=()
while (($#)); do
  case "$1" in
    --format) FORMAT="$2"; shift 2 ;;
    --out) OUT="$2"; shift 2 ;;
    --rate) PLAYER_ARGS+=("_rate:=$2"); shift 2 ;;
    --max-frames) PLAYER_ARGS+=("_max_frames:=$2"); shift 2 ;;
    --camera) PLAYER_ARGS+=("_camera:=$2"); shift 2 ;;
    --depth-encoding) PLAYER_ARGS+=("_depth_encoding:=$2"); shift 2 ;;
    --model) SEMANTIC_ARGS+=("_model_path:=$(realpath "$2")"); shift 2 ;;
    --T-map-world) PLAYER_ARGS+=("_T_map_world:=$2"); shift 2 ;;
    *) echo "map_recording.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
[[ -d "$DIR" ]] || { echo "map_recording.sh: $DIR is not a folder" >&2; exit 2; }

if [[ ! -x "$WS/devel/lib/asu_recordings/asu_rgbd_player" ]]; then
  "$ROOT/scripts/setup.sh"
  "$ROOT/scripts/build.sh"
fi
asu_source_ws
mkdir -p "$OUT" "$ROS_HOME"
OUT="$(realpath "$OUT")"
rm -f "$OUT"/{mesh.ply,map.bt,labelled_surface.ply,class_shares.json,summary.json,summary.md} \
  "$OUT"/{labelled_map.png,run.bag,run.lcmlog,player_info.json}
trap asu_stop_all EXIT INT TERM

asu_start_roscore "$OUT/roscore.log"
rosparam set /use_sim_time true
asu_start asu_fusion "$OUT/asu_fusion.log" rosrun asu_fusion asu_fusion_node
asu_start asu_occupancy "$OUT/asu_occupancy.log" rosrun asu_occupancy asu_occupancy_node
asu_start asu_semantic "$OUT/asu_semantic.log" rosrun asu_semantic asu_semantic_node \
  "${SEMANTIC_ARGS[@]}"
# Telemetry to an LCM log through the file:// provider (no multicast needed), for asu_report.
asu_start asu_lcm_bridge "$OUT/asu_lcm_bridge.log" \
  rosrun asu_telemetry asu_lcm_bridge _lcm_url:="file://$OUT/run.lcmlog?mode=w"
BRIDGE_PID=${ASU_PIDS[-1]}
# No images in the bag (the recording has them): statuses, tf, the maps' small topics and the
# labelled cloud (asu_report draws it).
asu_start rosbag "$OUT/rosbag.log" rosbag record -O "$OUT/run.bag" /clock /tf /camera/rgb/camera_info \
  /fusion_status /occupancy_status /obstacle_map /semantic/status /semantic/objects /semantic/cloud \
  /player/status /diagnostics __name:=map_recording_rosbag
ROSBAG_PID=${ASU_PIDS[-1]}
# The player waits for fusion and occupancy to subscribe, then plays; it keeps /clock running
# after the last frame, so the semantic node's timers finish the labelling.
asu_start asu_rgbd_player "$OUT/asu_rgbd_player.log" rosrun asu_recordings asu_rgbd_player \
  _dir:="$DIR" _format:="$FORMAT" _min_subscribers:=2 _info_path:="$OUT/player_info.json" \
  "${PLAYER_ARGS[@]}"
PLAYER_PID=${ASU_PIDS[-1]}

echo "playing $DIR (progress every 10 s)..."
status=""
last_print=$SECONDS
while true; do
  if ! kill -0 "$PLAYER_PID" 2>/dev/null; then
    echo "map_recording.sh: the player stopped early:" >&2
    tail -5 "$OUT/asu_rgbd_player.log" >&2
    exit 1
  fi
  status="$(timeout 5 rostopic echo -n 1 /player/status 2>/dev/null | sed -n 's/^data: //p' | tr -d "\"'")" || true
  [[ "$status" == finished* ]] && break
  if ((SECONDS - last_print >= 10)); then
    echo "  ${status:-waiting for the player}"
    last_print=$SECONDS
  fi
  sleep 1
done
echo "player $status"
# Labelling catches up: the semantic node publishes its status after every update; it is done
# when it reports nothing pending, or publishes nothing for 5 s (no update left to run).
for _ in $(seq 60); do
  pending="$(timeout 5 rostopic echo -n 1 /semantic/status/blocks_pending 2>/dev/null | head -1)" || true
  [[ -z "$pending" || "$pending" == "0" ]] && break
  sleep 1
done
sleep 3  # one more update and a fresh semantic/cloud (every 2 s of sim time)

ok=true
rosservice call /save_mesh "path: '$OUT/mesh.ply'" >/dev/null || { ok=false; echo "map_recording.sh: save_mesh failed (see $OUT/asu_fusion.log)" >&2; }
rosservice call /save_octomap "path: '$OUT/map.bt'" >/dev/null || { ok=false; echo "map_recording.sh: save_octomap failed (see $OUT/asu_occupancy.log)" >&2; }
rosrun asu_recordings asu_save_labelled_surface _path:="$OUT/labelled_surface.ply" \
  _shares_path:="$OUT/class_shares.json" _timeout_s:=30 > "$OUT/asu_save_labelled_surface.log" 2>&1 \
  || { ok=false; echo "map_recording.sh: no labelled surface (see $OUT/asu_save_labelled_surface.log)" >&2; }
# The LCM log and the bag are complete once their writers closed them (SIGINT).
kill -INT "$BRIDGE_PID" "$ROSBAG_PID" 2>/dev/null || true
sleep 2
asu_stop_all
trap - EXIT INT TERM

# A recording written by asu_sim_recording carries its ground truth: the report compares with it.
GT_ARGS=()
if [[ -f "$DIR/ground_truth.ply" && -f "$DIR/sim_sequence.txt" ]]; then
  GT_ARGS=(--ground-truth "$DIR/ground_truth.ply"
           --T-world-gt "$(sed -n 's/^T_world_map //p' "$DIR/sim_sequence.txt")")
fi
/usr/bin/python3 "$ROOT/src/asu_recordings/scripts/recording_report.py" "$OUT" "${GT_ARGS[@]}" \
  > "$OUT/recording_report.log" 2>&1 \
  || { ok=false; echo "map_recording.sh: the summary is incomplete (see $OUT/recording_report.log)" >&2; }
if [[ -s "$OUT/run.lcmlog" ]]; then
  rosrun asu_telemetry asu_report "$OUT/run.lcmlog" --bag "$OUT/run.bag" --out "$OUT/report" \
    > "$OUT/asu_report.log" 2>&1 || echo "map_recording.sh: asu_report reported a problem (see $OUT/asu_report.log)" >&2
fi
[[ -s "$OUT/summary.md" ]] && cat "$OUT/summary.md"
echo
echo "map_recording.sh: mesh $OUT/mesh.ply, OctoMap $OUT/map.bt, labelled surface $OUT/labelled_surface.ply,"
echo "  report $OUT/summary.md, $OUT/labelled_map.png, $OUT/report/report.md; logs in $OUT"
$ok || exit 1
