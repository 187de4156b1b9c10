#!/usr/bin/env bash
# Trains the semantic network from scratch, reproducibly (src/asu_semantic/training/):
#   1. renders and fuses the training and validation houses of training/splits.json with
#      asu_semantic_dataset (partial volumes along survey trajectories, with ground-truth targets;
#      varied and classic houses, furniture of the model library in ../shared/models, the Kinect v1
#      sensor with its missing returns and a drifting localisation error),
#   2. trains SemNet with PyTorch on the CPU (seeded),
#   3. exports ONNX and accepts it only if OpenCV DNN reproduces torch (export.py).
#   scripts/train_semantic.sh [--out DIR] [--data DIR] [--epochs N] [--seed N] [--install]
#                             [--jobs N] [--shard i/n] [--device auto|cpu|cuda]
#                             [--recipe shipped|transfer]
#   scripts/train_semantic.sh --smoke      # the whole pipeline on a tiny dataset, in seconds (CI)
# --install copies the accepted model to src/asu_semantic/model/semnet_v1.onnx (the shipped one).
# Datasets are resumable: snapshots already written are kept. --jobs N runs N dataset processes
# (default 2). --shard i/n exports only the i-th of n parts of every split's seeds (seed k of the
# list when k mod n = i-1) and stops before training: run one shard per machine, copy the data
# folders together, then run without --shard (existing snapshots are skipped) to train.
# --device: training on a CUDA device when PyTorch sees one (auto, the default), same seed.
# --recipe shipped (default) makes the shipped model: classic houses surveyed by the robot's
# camera with Gaussian depth noise and true poses (training/splits.json "train", "val"), plus
# classic houses surveyed with a hand-held camera's views and the Kinect v1 sensor (splits.json
# "handheld", asu_semantic_dataset --camera-motion handheld); --recipe transfer the transfer
# experiment of MODEL_CARD.md (splits.json "transfer"; output in out/semantic_training_transfer
# by default).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
PKG="$ROOT/src/asu_semantic"
OUT="$ROOT/out/semantic_training"
OUT_SET=0
DATA=""
EPOCHS=12
SEED=1
SMOKE=0
INSTALL=0
JOBS="${ASU_DATASET_JOBS:-2}"
SHARD=""
DEVICE=auto
RECIPE=shipped
while (($#)); do
  case "$1" in
    --out) OUT="$2"; OUT_SET=1; shift 2 ;;
    --data) DATA="$2"; shift 2 ;;
    --epochs) EPOCHS="$2"; shift 2 ;;
    --seed) SEED="$2"; shift 2 ;;
    --smoke) SMOKE=1; shift ;;
    --install) INSTALL=1; shift ;;
    --jobs) JOBS="$2"; shift 2 ;;
    --shard) SHARD="$2"; shift 2 ;;
    --device) DEVICE="$2"; shift 2 ;;
    --recipe) RECIPE="$2"; shift 2 ;;
    -h|--help) sed -n 2,18p "$0"; exit 0 ;;
    *) echo "train_semantic.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
if ! [[ "$JOBS" =~ ^[1-9][0-9]*$ ]]; then
  echo "train_semantic.sh: --jobs must be a positive integer, not '$JOBS'" >&2; exit 2
fi
SHARD_I=1 SHARD_N=1
if [[ -n "$SHARD" ]]; then
  if ! [[ "$SHARD" =~ ^([1-9][0-9]*)/([1-9][0-9]*)$ ]] || ((BASH_REMATCH[1] > BASH_REMATCH[2])); then
    echo "train_semantic.sh: --shard must be i/n with 1 <= i <= n, not '$SHARD'" >&2; exit 2
  fi
  SHARD_I=${BASH_REMATCH[1]} SHARD_N=${BASH_REMATCH[2]}
fi
if [[ -n "$SHARD" ]] && ((INSTALL)); then
  echo "train_semantic.sh: --install is refused with --shard (a shard does not train)" >&2; exit 2
fi
case "$RECIPE" in shipped|transfer) ;; *)
  echo "train_semantic.sh: --recipe must be shipped or transfer, not '$RECIPE'" >&2; exit 2 ;;
esac
if [[ "$RECIPE" != shipped ]] && ((!SMOKE && !OUT_SET)); then
  OUT="${OUT%/}_$RECIPE"
fi
case "$DEVICE" in auto|cpu|cuda) ;; *)
  echo "train_semantic.sh: --device must be auto, cpu or cuda, not '$DEVICE'" >&2; exit 2 ;;
esac
if ((SMOKE && !OUT_SET)); then
  OUT="${OUT%/}_smoke"
fi
DATA="${DATA:-$OUT/data}"
if [[ ! -x "$WS/devel/lib/asu_eval/asu_semantic_dataset" || "${ASU_SKIP_BUILD:-0}" != 1 ]]; then
  "$ROOT/scripts/build.sh" asu_semantic_dataset >/dev/null
fi
DATASET="$WS/devel/lib/asu_eval/asu_semantic_dataset"
split_field() {  # split_field SPLIT KEY
  /usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]][sys.argv[3]])" \
    "$PKG/training/splits.json" "$1" "$2"
}
mkdir -p "$OUT" "$DATA"

# The furniture model library (training/splits.json "models"): training houses use its "train"
# models, validation houses all of them. Without the folder the full pipeline stops (the shipped
# model cannot be reproduced without it); --smoke trains without it and says so.
LIBRARY="$ROOT/../shared/models/$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['models']['library'])" "$PKG/training/splits.json")"
HELDOUT=$(/usr/bin/python3 -c "import json,sys; print(','.join(json.load(open(sys.argv[1]))['models']['heldout']))" "$PKG/training/splits.json")
TRAIN_LIB=() VAL_LIB=()
if [[ -d "$LIBRARY" ]]; then
  TRAIN_LIB=(--model-library "$LIBRARY" --library-exclude "$HELDOUT")
  VAL_LIB=(--model-library "$LIBRARY")
elif ((SMOKE)) || [[ "$RECIPE" != transfer ]]; then
  ((SMOKE)) && echo "train_semantic.sh: no model library at $LIBRARY: the smoke run trains without it"
else
  echo "train_semantic.sh: the model library $LIBRARY (training/splits.json models.library) is missing" >&2
  exit 1
fi

# make_split SPLIT SEEDS FRAMES SNAPSHOTS [DATASET OPTIONS...]: the seeds are split over $JOBS
# processes; the options go to every asu_semantic_dataset call (house style, model library).
make_split() {
  local split="$1" seeds="$2" frames="$3" snaps="$4"
  shift 4
  local extra=("$@")
  local all
  all=$(/usr/bin/python3 -c "
import sys
out = []
for part in sys.argv[1].split(','):
    a, _, b = part.partition('-')
    out += [str(s) for s in range(int(a), int(b or a) + 1)]
i, n = int(sys.argv[2]), int(sys.argv[3])
print(' '.join(s for k, s in enumerate(out) if k % n == i - 1))" "$seeds" "$SHARD_I" "$SHARD_N")
  local pids=() j=0
  for ((j = 0; j < JOBS; j++)); do
    local mine
    mine=$(echo "$all" | tr ' ' '\n' | awk -v j="$j" -v n="$JOBS" 'NR % n == j' | paste -sd, -)
    [[ -z "$mine" ]] && continue
    "$DATASET" --seeds "$mine" --split "$split" --out "$DATA" --frames "$frames" \
      --snapshots "$snaps" "${extra[@]}" >> "$OUT/dataset_${split}_$j.log" 2>&1 &
    pids+=($!)
  done
  local failed=0
  for p in "${pids[@]}"; do wait "$p" || failed=1; done
  if ((failed)); then
    echo "train_semantic.sh: dataset generation failed for split $split:" >&2
    tail -n 5 "$OUT"/dataset_"${split}"_*.log >&2
    exit 1
  fi
  echo "dataset $split: $(ls -d "$DATA/$split"/*/ 2>/dev/null | wc -l) snapshots in $DATA/$split"
}

if ((SMOKE)); then
  FRAMES=$(split_field smoke frames); SNAPS=$(split_field smoke snapshots)
  make_split train "$(split_field smoke train_seeds)" "$FRAMES" "$SNAPS" "${TRAIN_LIB[@]}"
  make_split train "$(split_field smoke classic_seeds)" "$FRAMES" "$SNAPS" --house-style classic
  make_split val "$(split_field smoke val_seeds)" "$FRAMES" "$SNAPS" "${VAL_LIB[@]}"
  TRAIN_ARGS=(--epochs 1 --blocks-per-snapshot 12 --val-blocks-per-snapshot 8 --batch 8)
elif [[ "$RECIPE" == transfer ]]; then
  FRAMES=$(split_field train frames); SNAPS=$(split_field train snapshots)
  make_split train "$(split_field transfer seeds)" "$FRAMES" "$SNAPS" "${TRAIN_LIB[@]}"
  make_split train "$(split_field transfer classic_seeds)" "$FRAMES" "$SNAPS" --house-style classic
  make_split val "$(split_field val seeds)" "$(split_field val frames)" "$(split_field val snapshots)" \
    "${VAL_LIB[@]}"
  TRAIN_ARGS=(--epochs "$EPOCHS")
else
  # The shipped model's data: the benchmark's classic houses and sensor ...
  SHIPPED=(--house-style classic --sensor gaussian --pose-error-m 0 --pose-error-deg 0)
  make_split train "$(split_field train seeds)" "$(split_field train frames)" \
    "$(split_field train snapshots)" "${SHIPPED[@]}"
  # ... and the same houses' kind seen as a person's recording sees them.
  make_split train "$(split_field handheld seeds)" "$(split_field train frames)" \
    "$(split_field train snapshots)" --house-style classic --sensor "$(split_field handheld sensor)" \
    --pose-error-m 0 --pose-error-deg 0 --camera-motion handheld
  make_split val "$(split_field val seeds)" "$(split_field val frames)" "$(split_field val snapshots)" \
    "${SHIPPED[@]}"
  TRAIN_ARGS=(--epochs "$EPOCHS" --colour-augment off)
fi
if [[ -n "$SHARD" ]]; then
  echo "shard $SHARD of the dataset written to $DATA (train without --shard once all are in)"
  exit 0
fi
/usr/bin/python3 "$PKG/training/train.py" --data "$DATA" --out "$OUT" --seed "$SEED" "${TRAIN_ARGS[@]}" \
  --device "$DEVICE" \
  2>&1 | tee "$OUT/train.log"
/usr/bin/python3 "$PKG/training/export.py" --checkpoint "$OUT/checkpoint.pt" --onnx "$OUT/semnet.onnx" \
  --data "$DATA"
if ((INSTALL)); then
  if ((SMOKE)); then echo "train_semantic.sh: --install is refused with --smoke" >&2; exit 2; fi
  if [[ "$RECIPE" != shipped ]]; then
    echo "train_semantic.sh: --install is refused with --recipe $RECIPE (not the shipped model)" >&2
    exit 2
  fi
  cp "$OUT/semnet.onnx" "$PKG/model/semnet_v1.onnx"
  cp "$OUT/semnet.onnx.check.json" "$PKG/model/semnet_v1.onnx.check.json"
  cp "$OUT/training.json" "$PKG/model/semnet_v1.training.json"
  cp "$OUT/history.json" "$PKG/model/semnet_v1.history.json"
  echo "installed $PKG/model/semnet_v1.onnx (update MODEL_CARD.md with scripts/bench_semantic.sh)"
fi
echo "done: $OUT"
