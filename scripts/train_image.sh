#!/usr/bin/env bash
# Trains the 2-D appearance network of issue #19 (ImageNet: per-pixel class logits of a 160x120
# RGB frame; src/asu_semantic/training/train_image.py, MODEL_CARD.md) from nothing, reproducibly:
#   1. renders the training and validation frames with asu_semantic_image_dataset: the houses of
#      training/splits.json "transfer" (the first --houses varied seeds with the model library's
#      training models, the first --classic classic seeds) and the "val" seeds (varied, every
#      library model), a --frames survey through each, every --every-th frame,
#   2. trains ImageNet with PyTorch (seeded; --device auto|cpu|cuda),
#   3. exports OUT/imagenet.onnx, kept only if OpenCV DNN reproduces torch (its .check.json).
#   scripts/train_image.sh [--out DIR] [--data DIR] [--houses 140] [--classic 30] [--every 20]
#                          [--frames 900] [--epochs 3] [--batch 16] [--seed 1] [--jobs N]
#                          [--shard i/n] [--device auto|cpu|cuda] [--install]
#   scripts/train_image.sh --smoke     # the whole pipeline on 3 tiny houses, 1 epoch, about 20 s
# The defaults make the shipped model: --install copies the accepted one to
# src/asu_semantic/model/imagenet_transfer.onnx (with its check, history and training.json).
# The dataset is resumable (seeds already written are kept).
# --jobs N runs N dataset processes (default 2); --shard i/n writes only the i-th of n parts of
# every split's seeds (seed k of the list when k mod n = i-1) and stops before training, as
# train_semantic.sh does: copy the shards' data folders together and run without --shard.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
PKG="$ROOT/src/asu_semantic"
OUT="$ROOT/out/image_training"
OUT_SET=0
DATA=""
HOUSES=140
CLASSIC=30
EVERY=20
FRAMES=900
EPOCHS=3
BATCH=16
SEED=1
SMOKE=0
INSTALL=0
JOBS="${ASU_DATASET_JOBS:-2}"
SHARD=""
DEVICE=auto
while (($#)); do
  case "$1" in
    --out) OUT="$2"; OUT_SET=1; shift 2 ;;
    --data) DATA="$2"; shift 2 ;;
    --houses) HOUSES="$2"; shift 2 ;;
    --classic) CLASSIC="$2"; shift 2 ;;
    --every) EVERY="$2"; shift 2 ;;
    --frames) FRAMES="$2"; shift 2 ;;
    --epochs) EPOCHS="$2"; shift 2 ;;
    --batch) BATCH="$2"; shift 2 ;;
    --seed) SEED="$2"; shift 2 ;;
    --smoke) SMOKE=1; shift ;;
    --install) INSTALL=1; shift ;;
    --jobs) JOBS="$2"; shift 2 ;;
    --shard) SHARD="$2"; shift 2 ;;
    --device) DEVICE="$2"; shift 2 ;;
    -h|--help) awk 'NR == 1 { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$0"; exit 0 ;;
    *) echo "train_image.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
for pair in "houses:$HOUSES" "classic:$CLASSIC"; do
  if ! [[ "${pair#*:}" =~ ^[0-9]+$ ]]; then
    echo "train_image.sh: --${pair%%:*} must be a non-negative integer, not '${pair#*:}'" >&2; exit 2
  fi
done
for pair in "jobs:$JOBS" "every:$EVERY" "frames:$FRAMES" "epochs:$EPOCHS" "batch:$BATCH"; do
  if ! [[ "${pair#*:}" =~ ^[1-9][0-9]*$ ]]; then
    echo "train_image.sh: --${pair%%:*} must be a positive integer, not '${pair#*:}'" >&2; exit 2
  fi
done
SHARD_I=1 SHARD_N=1
if [[ -n "$SHARD" ]]; then
  if ! [[ "$SHARD" =~ ^([1-9][0-9]*)/([1-9][0-9]*)$ ]] || ((BASH_REMATCH[1] > BASH_REMATCH[2])); then
    echo "train_image.sh: --shard must be i/n with 1 <= i <= n, not '$SHARD'" >&2; exit 2
  fi
  SHARD_I=${BASH_REMATCH[1]} SHARD_N=${BASH_REMATCH[2]}
fi
case "$DEVICE" in auto|cpu|cuda) ;; *)
  echo "train_image.sh: --device must be auto, cpu or cuda, not '$DEVICE'" >&2; exit 2 ;;
esac
if ((INSTALL && (SMOKE || ${#SHARD}))); then
  echo "train_image.sh: --install is refused with --smoke or --shard" >&2; exit 2
fi
if ((SMOKE)); then
  HOUSES=2 CLASSIC=1 EVERY=60 FRAMES=120 EPOCHS=1 BATCH=4
  ((OUT_SET)) || OUT="${OUT%/}_smoke"
fi
DATA="${DATA:-$OUT/data}"
if [[ ! -x "$WS/devel/lib/asu_eval/asu_semantic_image_dataset" || "${ASU_SKIP_BUILD:-0}" != 1 ]]; then
  "$ROOT/scripts/build.sh" asu_semantic_image_dataset >/dev/null
fi
DATASET="$WS/devel/lib/asu_eval/asu_semantic_image_dataset"
mkdir -p "$OUT" "$DATA"
SPLITS="$PKG/training/splits.json"

# seeds SPLIT KEY COUNT: the first COUNT seeds of splits.json[SPLIT][KEY] (0: all), this shard's.
seeds() {
  /usr/bin/python3 -c "
import json, sys
text = json.load(open(sys.argv[1]))[sys.argv[2]][sys.argv[3]]
out = []
for part in text.split(','):
    a, _, b = part.partition('-')
    out += [str(s) for s in range(int(a), int(b or a) + 1)]
count, i, n = int(sys.argv[4]), int(sys.argv[5]), int(sys.argv[6])
out = out[:count] if count else out
print(' '.join(s for k, s in enumerate(out) if k % n == i - 1))" \
    "$SPLITS" "$1" "$2" "$3" "$SHARD_I" "$SHARD_N"
}

# The model library (splits.json "models"): training houses without the held-out models.
LIBRARY="$ROOT/../shared/models/$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['models']['library'])" "$SPLITS")"
HELDOUT=$(/usr/bin/python3 -c "import json,sys; print(','.join(json.load(open(sys.argv[1]))['models']['heldout']))" "$SPLITS")
TRAIN_LIB=() VAL_LIB=()
if [[ -d "$LIBRARY" ]]; then
  TRAIN_LIB=(--model-library "$LIBRARY" --library-exclude "$HELDOUT")
  VAL_LIB=(--model-library "$LIBRARY")
elif ((SMOKE)); then
  echo "train_image.sh: no model library at $LIBRARY: the smoke run goes without it"
else
  echo "train_image.sh: the model library $LIBRARY (training/splits.json models.library) is missing" >&2
  exit 1
fi

# make_split SPLIT TAG "SEEDS" [OPTIONS...]: the seeds over $JOBS processes.
make_split() {
  local split="$1" tag="$2" all="$3"
  shift 3
  local extra=("$@") pids=() j mine
  [[ -z "$all" ]] && return 0
  for ((j = 0; j < JOBS; j++)); do
    mine=$(echo "$all" | tr ' ' '\n' | awk -v j="$j" -v n="$JOBS" 'NR % n == j' | paste -sd, -)
    [[ -z "$mine" ]] && continue
    "$DATASET" --seeds "$mine" --split "$split" --out "$DATA" --frames "$FRAMES" \
      --every "$EVERY" "${extra[@]}" >> "$OUT/image_dataset_${split}_${tag}_$j.log" 2>&1 &
    pids+=($!)
  done
  local failed=0 p
  for p in "${pids[@]}"; do wait "$p" || failed=1; done
  if ((failed)); then
    echo "train_image.sh: image dataset generation failed for split $split ($tag):" >&2
    tail -n 5 "$OUT"/image_dataset_"${split}_${tag}"_*.log >&2
    exit 1
  fi
}
make_split train varied "$(seeds transfer seeds "$HOUSES")" "${TRAIN_LIB[@]}"
((CLASSIC)) && make_split train classic "$(seeds transfer classic_seeds "$CLASSIC")" --house-style classic
VAL_COUNT=0
((SMOKE)) && VAL_COUNT=1
make_split val varied "$(seeds val seeds "$VAL_COUNT")" "${VAL_LIB[@]}"
echo "image dataset: $(ls -d "$DATA"/train/s*/ 2>/dev/null | wc -l) training and" \
  "$(ls -d "$DATA"/val/s*/ 2>/dev/null | wc -l) validation seeds in $DATA"
if [[ -n "$SHARD" ]]; then
  echo "shard $SHARD of the image dataset written to $DATA (train without --shard once all are in)"
  exit 0
fi
/usr/bin/python3 "$PKG/training/train_image.py" --data "$DATA" --out "$OUT" --seed "$SEED" \
  --epochs "$EPOCHS" --batch "$BATCH" --device "$DEVICE" --onnx "$OUT/imagenet.onnx" \
  2>&1 | tee "$OUT/train.log"
if ((INSTALL)); then
  cp "$OUT/imagenet.onnx" "$PKG/model/imagenet_transfer.onnx"
  cp "$OUT/imagenet.onnx.check.json" "$PKG/model/imagenet_transfer.onnx.check.json"
  cp "$OUT/training.json" "$PKG/model/imagenet_transfer.training.json"
  cp "$OUT/history.json" "$PKG/model/imagenet_transfer.history.json"
  echo "installed $PKG/model/imagenet_transfer.onnx"
fi
echo "done: $OUT"
