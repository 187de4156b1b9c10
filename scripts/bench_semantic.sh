#!/usr/bin/env bash
# Semantic benchmark (issue #4, docs/benchmarks.md): on the held-out test houses of
# src/asu_semantic/training/splits.json, surveyed like the training scenes (Release build):
# online per-frame cost of incremental labelling, voxel accuracy and IoU when fully scanned,
# objects, incremental against full inference on 50% / 75% overlapping inputs, OpenCV DNN
# against onnxruntime on the same .onnx and cubes, the AWS bookstore world and every --world
# (per-class IoU each, JSON "worlds" keyed by file name), and the held-out-model split (the test
# houses furnished with the library models that splits.json "models" keeps out of training).
#   scripts/bench_semantic.sh [--json FILE] [--seeds A-B] [--model PATH] [--world FILE]...
#                             [--model-library DIR|none] [-- BENCH_OPTIONS...]
# Options after -- go to asu_semantic_bench (e.g. --frames 300, --window-pairs 2, --world-frames,
# --image-model FILE --image-weights 0,0.5,1,2: the 2-D path of issue #19, JSON "image_fusion").
# The bookstore is read from ../shared/worlds (reported skipped when absent); --model-library
# defaults to ../shared/models/<splits.json models.library> (pal_furniture); the split is skipped
# when the folder or splits.json models.heldout is absent.
# onnxruntime (PyPI) is installed into a virtual environment under out/ on first use; the tests
# never need it. The targets are checked and printed; the script exits 0 whatever they say.
# ASU_SKIP_BUILD=1 skips the build when the program is built already; ASU_SEMANTIC_BENCH=PATH
# runs that build of asu_semantic_bench instead (no build).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
PKG="$ROOT/src/asu_semantic"
JSON="$ROOT/out/bench_semantic.json"
SEEDS=""
MODEL="$PKG/model/semnet_v1.onnx"
EXTRA=()
WORLDS=()
LIBRARY=""  # default: ../shared/models/<splits.json models.library, else pal_furniture>
while (($#)); do
  case "$1" in
    --json) JSON="$2"; shift 2 ;;
    --seeds) SEEDS="$2"; shift 2 ;;
    --model) MODEL="$2"; shift 2 ;;
    --world)
      if [[ ! -f "$2" ]]; then echo "bench_semantic.sh: --world $2: no such file" >&2; exit 2; fi
      WORLDS+=(--world "$2"); shift 2 ;;
    --model-library) LIBRARY="$2"; shift 2 ;;
    --) shift; EXTRA=("$@"); break ;;
    -h|--help) sed -n 2,19p "$0"; exit 0 ;;
    *) echo "bench_semantic.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
if [[ -z "$SEEDS" ]]; then
  SEEDS=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['test']['seeds'])" \
    "$PKG/training/splits.json")
fi
if [[ ! -f "$MODEL" ]]; then
  echo "bench_semantic.sh: --model $MODEL: no such file" >&2
  exit 2
fi
BENCH="${ASU_SEMANTIC_BENCH:-$WS/devel/lib/asu_eval/asu_semantic_bench}"
if [[ -z "${ASU_SEMANTIC_BENCH:-}" && ( ! -x "$BENCH" || "${ASU_SKIP_BUILD:-0}" != 1 ) ]]; then
  "$ROOT/scripts/build.sh" asu_semantic_bench >/dev/null
fi
if [[ -z "${ASU_SEMANTIC_BENCH:-}" ]]; then
  asu_source_ws  # (another build's program keeps its own library path)
fi
ORT_VERSION=1.31.1
VENV="$ROOT/out/bench_venv_onnxruntime_$ORT_VERSION"
if ! "$VENV/bin/python" -c "import onnxruntime, numpy" 2>/dev/null; then
  echo "installing onnxruntime $ORT_VERSION into $VENV (once)"
  /usr/bin/python3 -m venv "$VENV"
  "$VENV/bin/pip" install --quiet "onnxruntime==$ORT_VERSION" numpy
fi
mkdir -p "$(dirname "$JSON")"
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
# Both engines read one copy of the model, so a model installed meanwhile changes neither run.
cp "$MODEL" "$WORK/model.onnx"
BOOKSTORE="$ROOT/../shared/worlds/aws_bookstore/worlds/bookstore.world"
# The held-out models: splits.json "models" "heldout" (a list or "a,b,c"), in the library folder.
if [[ -z "$LIBRARY" ]]; then
  LIBRARY="$ROOT/../shared/models/$(/usr/bin/python3 -c "
import json, sys
print(json.load(open(sys.argv[1])).get('models', {}).get('library', 'pal_furniture'))" \
    "$PKG/training/splits.json")"
fi
HELDOUT=()
if [[ "$LIBRARY" != none && -d "$LIBRARY" ]]; then
  NAMES=$(/usr/bin/python3 -c "
import json, sys
m = json.load(open(sys.argv[1])).get('models', {}).get('heldout', [])
print(m if isinstance(m, str) else ','.join(m))" "$PKG/training/splits.json")
  if [[ -n "$NAMES" ]]; then
    HELDOUT=(--model-library "$LIBRARY" --heldout-models "$NAMES")
  else
    echo "bench_semantic.sh: splits.json has no models.heldout: held-out-model split skipped"
  fi
elif [[ "$LIBRARY" == none ]]; then
  echo "bench_semantic.sh: --model-library none: held-out-model split skipped"
else
  echo "bench_semantic.sh: model library $LIBRARY absent: held-out-model split skipped"
fi
"$BENCH" --seeds "$SEEDS" --model "$WORK/model.onnx" --json "$WORK/ours.json" \
  --dump-cubes "$WORK/cubes" --bookstore "$BOOKSTORE" "${WORLDS[@]}" "${HELDOUT[@]}" "${EXTRA[@]}"
OMP_NUM_THREADS=1 "$VENV/bin/python" "$ROOT/src/asu_eval/scripts/onnxruntime_peer.py" \
  --cubes "$WORK/cubes" --model "$WORK/model.onnx" --json "$WORK/peer.json"
/usr/bin/python3 - "$WORK/ours.json" "$WORK/peer.json" "$JSON" "$MODEL" <<'PY'
import hashlib, json, sys
ours, peer = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
ours.update(peer)
ours["model_path"] = sys.argv[4]
ours["model_sha256"] = hashlib.sha256(open(sys.argv[4], "rb").read()).hexdigest()
targets = [  # issue #4: (key, comparison, target)
    ("voxel_accuracy", ">=", 0.90), ("mean_iou", ">=", 0.70),
    ("incremental_speedup_50", ">=", 1.6), ("incremental_speedup_75", ">=", 2.5),
    ("incremental_max_abs_diff", "<=", 1e-4),
    ("object_recall", ">=", 0.7), ("object_precision", ">=", 0.7),
    ("semantic_ms_per_frame", "<=", 50.0),
]
verdicts = {}
print("\nsemantic benchmark, %d test houses (%s), model %s" % (len(ours["seeds"]),
      ",".join(str(s) for s in ours["seeds"]), sys.argv[4]))
for key, op, target in targets:
    v = ours.get(key)
    ok = v is not None and (v >= target if op == ">=" else v <= target)
    verdicts[key] = "PASS" if ok else "FAIL"
    print("  %-26s %10s  target %s %-6g %s" % (key, "n/a" if v is None else "%.4g" % v, op, target,
                                                verdicts[key]))
ours["targets"] = {k: {"comparison": op, "target": t, "verdict": verdicts[k]} for k, op, t in targets}
print("  %-26s %10s" % ("online_voxel_accuracy", "%.4g" % ours["online_voxel_accuracy"]))
print("  %-26s %10s  (%d of %d)" % ("objects_identified", "%.4g" % (ours["objects_identified"] /
      max(1, ours["objects_total"])), ours["objects_identified"], ours["objects_total"]))
def reported(key, skipped_key):
    v = ours.get(key)
    print("  %-36s %10s" % (key, "skipped: " + str(ours.get(skipped_key, "")) if v is None
                            else "%.4g" % v))
for key in ("bookstore_voxel_accuracy", "bookstore_mean_iou"):
    reported(key, "bookstore_skipped")
for key in ("heldout_models_voxel_accuracy", "heldout_models_mean_iou",
            "heldout_models_object_voxel_accuracy"):
    reported(key, "heldout_models_skipped")
for name, w in ours.get("worlds", {}).items():
    if "skipped" in w:
        print("  world %s: skipped (%s)" % (name, w["skipped"]))
        continue
    ious = ", ".join("%s %.2f" % (c, v) for c, v in w["per_class_iou"].items() if v is not None)
    print("  world %s: accuracy %.4g, mIoU %.4g, %d voxels, load skipped %d, warnings %d\n"
          "    IoU: %s" % (name, w["voxel_accuracy"], w["mean_iou"], w["voxels"],
                         w["load_skipped"], w["load_warnings"], ious))
def image_fusion(where, entries):
    for e in entries or []:
        print("  image fusion %-14s weight %-5g accuracy %.4g, mIoU %.4g" % (
            where, e["weight"], e["voxel_accuracy"], e["mean_iou"]))
image_fusion("(houses)", ours.get("image_fusion"))
for name, w in ours.get("worlds", {}).items():
    image_fusion("(" + name + ")", w.get("image_fusion"))
image_fusion("(held-out)", ours.get("heldout_models", {}).get("image_fusion"))
print("  OpenCV %.3f ms/block vs onnxruntime %s %.3f ms/block (1 thread, batch 64): OpenCV/ORT time "
      "%.2f; max abs logit diff %.3g" % (ours["opencv_ms_per_block"], ours["onnxruntime_version"],
      ours["onnxruntime_ms_per_block"], ours["opencv_over_onnxruntime_time"],
      ours["onnxruntime_max_abs_diff"]))
json.dump(ours, open(sys.argv[3], "w"), indent=2)
print("wrote " + sys.argv[3])
PY
