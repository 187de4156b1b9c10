#!/usr/bin/env bash
# Mapping benchmark (docs/benchmarks.md): TSDF fusion against Open3D's ScalableTSDFVolume and our
# occupancy inserter against plain OctoMap insertPointCloud, on a fixed, seeded 300-frame
# trajectory through a generated 150 m2 house (Release build, one thread each).
#   scripts/bench_mapping.sh [--json FILE] [--seed N] [--frames N]
# Open3D (PyPI open3d-cpu) is installed into a virtual environment under out/ on first use; the
# tests never need it.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
asu_usage_if_help "$@"
JSON="$ROOT/out/bench_mapping.json"
SEED=3
FRAMES=300
while (($#)); do
  case "$1" in
    --json) JSON="$2"; shift 2 ;;
    --seed) SEED="$2"; shift 2 ;;
    --frames) FRAMES="$2"; shift 2 ;;
    *) echo "bench_mapping.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
"$ROOT/scripts/build.sh" >/dev/null
asu_source_ws
# open3d-cpu 0.20.0's legacy ScalableTSDFVolume integrates nothing (an empty mesh even for a plane
# in front of the camera; 0.19.0 and UniformTSDFVolume work): pinned to 0.19.0.
OPEN3D_VERSION=0.19.0
VENV="$ROOT/out/bench_venv_open3d_$OPEN3D_VERSION"
if ! "$VENV/bin/python" -c "import open3d" 2>/dev/null; then
  echo "installing open3d-cpu $OPEN3D_VERSION into $VENV (once)"
  /usr/bin/python3 -m venv "$VENV"
  "$VENV/bin/pip" install --quiet "open3d-cpu==$OPEN3D_VERSION" numpy
fi
mkdir -p "$(dirname "$JSON")"
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
"$WS/devel/lib/asu_bench/asu_mapping_bench" --seed "$SEED" --frames "$FRAMES" --json "$WORK/ours.json" \
  --dump-frames "$WORK" --our-mesh "$WORK/ours_mesh.ply"
# One thread for the peer too, as for ours.
OMP_NUM_THREADS=1 "$VENV/bin/python" "$ROOT/src/asu_bench/scripts/open3d_tsdf_peer.py" \
  --frames "$WORK" --our-mesh "$WORK/ours_mesh.ply" --json "$WORK/peer.json"
/usr/bin/python3 - "$WORK/ours.json" "$WORK/peer.json" "$JSON" <<'PY'
import json, sys
ours, peer = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
ours.update(peer)
ours["fusion_speedup_vs_open3d"] = peer["open3d_ms_per_frame"] / ours["fusion_ms_per_frame"]
ours["open3d_threads"] = 1
json.dump(ours, open(sys.argv[3], "w"), indent=2)
print("fusion %.2f ms/frame vs Open3D %.2f ms/frame: %.2fx; chamfer ours %.4f m, Open3D %.4f m"
      % (ours["fusion_ms_per_frame"], peer["open3d_ms_per_frame"], ours["fusion_speedup_vs_open3d"],
         ours["fusion_chamfer_m"], ours["open3d_chamfer_m"]))
print("wrote " + sys.argv[3])
PY
