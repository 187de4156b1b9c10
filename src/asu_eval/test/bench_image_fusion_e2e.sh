#!/usr/bin/env bash
# End to end (ctest asu_semantic_bench_image_fusion): asu_semantic_bench on one small house with
# the fixture image model runs, writes image_fusion beside the 3-D figures, and its weight 0
# equals the 3-D figures of the same run and of a run without --image-model exactly (every other
# figure but times equal too).
#   bench_image_fusion_e2e.sh BENCH FIXTURE.onnx
set -euo pipefail
BENCH="$1"
FIXTURE="$2"
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
COMMON=(--seeds 1000 --frames 24 --window-pairs 0 --bookstore none)
"$BENCH" "${COMMON[@]}" --json "$WORK/plain.json" >"$WORK/plain.log"
"$BENCH" "${COMMON[@]}" --json "$WORK/image.json" --image-model "$FIXTURE" --image-every 4 \
  --image-weights 0,1,4 >"$WORK/image.log"
/usr/bin/python3 - "$WORK/plain.json" "$WORK/image.json" <<'PY'
import json, sys
plain, image = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
def flat(d, p=""):
    if isinstance(d, dict):
        return {k2: v2 for k, v in d.items() for k2, v2 in flat(v, p + "/" + k).items()}
    if isinstance(d, list):
        return {k2: v2 for i, v in enumerate(d) for k2, v2 in flat(v, p + "/%d" % i).items()}
    return {p: d}
timing = ("ms", "second", "image_fusion", "model_path")
fp, fi = flat(plain), flat(image)
bad = [k for k in fp if not any(t in k for t in timing) and fp[k] != fi.get(k, "missing")]
assert not bad, "figures changed by --image-model: %s" % bad[:10]
w = image["image_fusion"]
assert [e["weight"] for e in w] == [0, 1, 4], w
for key, ref in (("voxel_accuracy", "voxel_accuracy"), ("mean_iou", "mean_iou"),
                 ("per_class_iou", "class_iou")):
    assert w[0][key] == plain[ref], (key, w[0][key], plain[ref])
assert image["scenes"][0]["image_fusion"][0]["voxel_accuracy"] == plain["scenes"][0]["voxel_accuracy"]
st = image["image_fusion_stats"]
assert st["images"] == 6, st["images"]
assert st["covered_own_fraction"] > 0.2, st["covered_own_fraction"]
print("weight 0 = 3-D figures: accuracy %.4f, mIoU %.4f; weight 4: %.4f; %.1f ms/image"
      % (w[0]["voxel_accuracy"], w[0]["mean_iou"], w[2]["voxel_accuracy"],
         st["ms_per_image_median"]))
PY
