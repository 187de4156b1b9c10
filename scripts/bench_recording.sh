#!/usr/bin/env bash
# Real-time benchmark of mapping a recording (issue #20, docs/benchmarks.md): do fusion and
# occupancy keep up with a 30 Hz camera at -r 1? Writes a seeded simulated recording (asu_recordings
# asu_sim_recording: a generated house, kinect_v1 depth noise, camera pitched 20 deg down, stamps at
# 30 Hz), maps it with scripts/map_recording.sh --rate R (player, fusion, occupancy and semantic
# nodes at their defaults, like a user), and reports per node: frames published, received,
# processed, dropped per reason, dropped for lateness (stale + never received: a node that falls
# behind loses frames silently in its subscriber queue), per-frame time p50/p95/max and CPU cores
# while playing (from /proc, sampled every 0.5 s); the player's lateness against its own schedule
# (frame arrival at a light third subscriber, so an upper bound) and its real-time factor;
# the machine's load average at the start and its busy cores while playing (so a reader knows
# whether it ran idle). Writes the figures as JSON and prints a table. A node that does not keep
# up is a figure (keeps_up: false), not a failure: the exit status is non-zero only when the run
# itself failed. Runs its own roscore on a free port, so it never attaches to a running system.
#   scripts/bench_recording.sh [--json FILE] [--frames N (1800 = 60 s)] [--seed S (1)]
#                              [--format tum|redwood|7scenes] [--rate R (1)] [--keep DIR]
#                              [--pitch-deg D (20)] [--model FILE.onnx] [--no-build]
# --pitch-deg: how far the recording's camera looks down; --model: the semantic network
# (map_recording.sh --model; default the shipped model).
# --keep DIR keeps the recording (DIR/recording) and the run's output (DIR/run: map_recording.sh's
# summary, bag, logs) and the CPU samples (DIR/samples.json); otherwise they go to a scratch
# folder under out/ that is removed at the end. The default JSON is out/bench_recording.json.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
asu_usage_if_help "$@"
JSON="$ROOT/out/bench_recording.json"
FRAMES=1800
SEED=1
FORMAT=tum
RATE=1
KEEP=""
PITCH=20
MAP_ARGS=()
MODEL_NAME=shipped
BUILD=true
while (($#)); do
  case "$1" in
    --json) JSON="$2"; shift 2 ;;
    --frames) FRAMES="$2"; shift 2 ;;
    --seed) SEED="$2"; shift 2 ;;
    --format) FORMAT="$2"; shift 2 ;;
    --rate) RATE="$2"; shift 2 ;;
    --keep) KEEP="$2"; shift 2 ;;
    --pitch-deg) PITCH="$2"; shift 2 ;;
    --model) MAP_ARGS+=(--model "$(realpath "$2")"); MODEL_NAME="$(basename "$2")"; shift 2 ;;
    --no-build) BUILD=false; shift ;;
    *) echo "bench_recording.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
case "$FORMAT" in tum | redwood | 7scenes) ;; *)
  echo "bench_recording.sh: --format must be tum, redwood or 7scenes" >&2; exit 2 ;;
esac
LOADAVG="$(cut -d' ' -f1-3 /proc/loadavg)"
$BUILD && "$ROOT/scripts/build.sh" >/dev/null
asu_source_ws

mkdir -p "$ROOT/out" "$(dirname "$JSON")" "$ROS_HOME"
JSON="$(realpath "$JSON")"
if [[ -n "$KEEP" ]]; then
  mkdir -p "$KEEP"
  WORK="$(realpath "$KEEP")"
  rm -rf "$WORK/recording" "$WORK/run" "$WORK/samples.json"
  CLEANUP=""
else
  WORK="$(mktemp -d "$ROOT/out/bench_recording.XXXXXX")"
  CLEANUP="$WORK"
fi
cleanup() {
  asu_stop_all
  [[ -n "$CLEANUP" ]] && rm -rf "$CLEANUP"
  return 0
}
trap cleanup EXIT
trap 'exit 130' INT TERM

echo "load average at start: $LOADAVG ($(nproc) cores)"
echo "writing the recording: $FRAMES frames, $FORMAT, seed $SEED..."
t0=$(date +%s%N)
"$WS/devel/lib/asu_recordings/asu_sim_recording" --out "$WORK/recording" --format "$FORMAT" \
  --seed "$SEED" --frames "$FRAMES" --noise kinect_v1 --pitch-deg "$PITCH" >"$WORK/sim_recording.log" 2>&1 \
  || { cat "$WORK/sim_recording.log" >&2; echo "bench_recording.sh: the recording was not written" >&2; exit 1; }
WRITE_S=$(awk -v a="$t0" -v b="$(date +%s%N)" 'BEGIN { printf "%.1f", (b - a) / 1e9 }')

# A master of our own on a free port: map_recording.sh uses the one it finds on ROS_MASTER_URI.
PORT=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="http://127.0.0.1:$PORT"
asu_start_roscore "$WORK/roscore.log"
asu_start probe "$WORK/probe.log" /usr/bin/python3 "$ROOT/scripts/bench_recording.py" sample \
  --out "$WORK/samples.json" --root $$
PROBE_PID=${ASU_PIDS[-1]}
asu_start map_recording "$WORK/map_recording.log" "$ROOT/scripts/map_recording.sh" \
  "$WORK/recording" --format "$FORMAT" --out "$WORK/run" --rate "$RATE" "${MAP_ARGS[@]}"
MAP_PID=${ASU_PIDS[-1]}
tail -n +1 -f --pid="$MAP_PID" "$WORK/map_recording.log" | grep --line-buffered -E '^  playing|^player ' || true
MAP_RC=0
wait "$MAP_PID" || MAP_RC=$?
kill -INT "$PROBE_PID" 2>/dev/null || true
for _ in $(seq 50); do kill -0 "$PROBE_PID" 2>/dev/null || break; sleep 0.1; done
if ((MAP_RC != 0)); then
  echo "bench_recording.sh: map_recording.sh failed (exit $MAP_RC); its log:" >&2
  tail -20 "$WORK/map_recording.log" >&2
fi

COLLECT_RC=0
/usr/bin/python3 "$ROOT/scripts/bench_recording.py" collect --run "$WORK/run" \
  --samples "$WORK/samples.json" --json "$JSON" --rate "$RATE" --meta \
  "frames=$FRAMES" "seed=$SEED" "format=$FORMAT" "noise=kinect_v1" "pitch_deg=$PITCH" "model=$MODEL_NAME" \
  "loadavg_at_start=$LOADAVG" "recording_write_s=$WRITE_S" \
  "commit=$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown)" \
  "date=$(date -u +%Y-%m-%dT%H:%M:%SZ)" "map_recording_exit=$MAP_RC" || COLLECT_RC=$?
[[ -n "$KEEP" ]] && echo "kept: $WORK/recording, $WORK/run, $WORK/samples.json"
((MAP_RC == 0 && COLLECT_RC == 0)) || exit 1
