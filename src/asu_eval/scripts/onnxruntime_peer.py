#!/usr/bin/env python3
"""Peer run of the semantic benchmark: the same .onnx on the same cubes with onnxruntime.

  onnxruntime_peer.py --cubes DIR --model FILE.onnx --json OUT.json [--repeats 3]

DIR is written by asu_semantic_bench --dump-cubes (eval/bench_cubes.h): cubes.npy (float32
N x 6 x 24 x 24 x 24, the network input of N real blocks), opencv_logits.npy (float32 N x 17 x 512:
OpenCV DNN's combined logits, voxel x + 8 * (y + 8 * z)) and opencv.json (OpenCV's median time of
a batch-64 call with 1 thread, per block). This script runs the model with one intra-op thread,
feeds the three inputs (cube24 and its centre crops 16^3 at offset 4 and 10^3 at offset 7),
combines the three score tensors as training/asu_semnet/model.py combine_scores and the C++
semantic_model.cpp do, times batch-64 calls the same way (one warm-up call, then every full batch
`repeats` times, median), and writes the largest difference to OpenCV's logits and the time ratio.
Runs in the virtual environment made by scripts/bench_semantic.sh (pip packages onnxruntime,
numpy).
"""
import argparse
import json
import os
import statistics
import time

import numpy as np
import onnxruntime as ort

NUM_CLASSES = 17
CUBE, MID, FINE, BLOCK = 24, 16, 10, 8


def pixel_shuffle_3d(x, r, c):
    """(N, c*r^3, D, H, W) -> (N, c, D*r, H*r, W*r): model.py's pixel_shuffle_3d in NumPy."""
    n, _, d, h, w = x.shape
    x = x.reshape(n, c, r, r, r, d, h, w).transpose(0, 1, 5, 2, 6, 3, 7, 4)
    return x.reshape(n, c, d * r, h * r, w * r)


def combine_scores(coarse, mid, fine, num_classes=NUM_CLASSES):
    """(coarse, mid, fine) scores -> N x 17 x 8^3 logits (model.py combine_scores)."""
    return pixel_shuffle_3d(coarse, 4, num_classes) + pixel_shuffle_3d(mid, 2, num_classes) + fine


def feeds(cubes):
    a, b = (CUBE - MID) // 2, (CUBE - FINE) // 2  # 4 and 7
    return {
        "cube24": np.ascontiguousarray(cubes),
        "cube16": np.ascontiguousarray(cubes[:, :, a:a + MID, a:a + MID, a:a + MID]),
        "cube10": np.ascontiguousarray(cubes[:, :, b:b + FINE, b:b + FINE, b:b + FINE]),
    }


def infer(session, cubes):
    """The whole call as SemanticModel::infer does it: crops, network, combination."""
    coarse, mid, fine = session.run(["coarse_scores", "mid_scores", "fine_scores"], feeds(cubes))
    return combine_scores(coarse, mid, fine).reshape(cubes.shape[0], NUM_CLASSES, BLOCK ** 3)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cubes", required=True)
    ap.add_argument("--model", required=True)
    ap.add_argument("--json", required=True)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    cubes = np.load(os.path.join(args.cubes, "cubes.npy"))
    opencv_logits = np.load(os.path.join(args.cubes, "opencv_logits.npy"))
    with open(os.path.join(args.cubes, "opencv.json")) as f:
        opencv = json.load(f)
    batch = int(opencv["batch"])
    n = cubes.shape[0]
    if cubes.shape[1:] != (6, CUBE, CUBE, CUBE) or opencv_logits.shape != (n, NUM_CLASSES, BLOCK ** 3):
        raise SystemExit("onnxruntime_peer.py: %s: unexpected shapes %s, %s"
                         % (args.cubes, cubes.shape, opencv_logits.shape))

    options = ort.SessionOptions()
    options.intra_op_num_threads = 1
    options.inter_op_num_threads = 1
    options.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    session = ort.InferenceSession(args.model, options, providers=["CPUExecutionProvider"])

    logits = np.concatenate([infer(session, cubes[i:i + batch]) for i in range(0, n, batch)])
    max_abs_diff = float(np.max(np.abs(logits - opencv_logits)))

    infer(session, cubes[:batch])  # warm-up
    call_ms, run_ms = [], []
    for _ in range(args.repeats):
        for i in range(0, n - batch + 1, batch):
            chunk = cubes[i:i + batch]
            t0 = time.perf_counter()
            infer(session, chunk)
            call_ms.append(1000.0 * (time.perf_counter() - t0))
            f = feeds(chunk)
            t0 = time.perf_counter()
            session.run(["coarse_scores", "mid_scores", "fine_scores"], f)
            run_ms.append(1000.0 * (time.perf_counter() - t0))
    ort_ms_per_block = statistics.median(call_ms) / batch
    result = {
        "onnxruntime_version": ort.__version__,
        "onnxruntime_threads": 1,
        "onnxruntime_ms_per_block": ort_ms_per_block,
        "onnxruntime_run_only_ms_per_block": statistics.median(run_ms) / batch,
        "onnxruntime_max_abs_diff": max_abs_diff,
        "opencv_ms_per_block": opencv["opencv_ms_per_block"],
        "opencv_over_onnxruntime_time": opencv["opencv_ms_per_block"] / ort_ms_per_block,
        "peer_cubes": int(n),
        "peer_batch": batch,
        "peer_timed_calls": len(call_ms),
        "peer_note": "both times per block of a batch-%d call with 1 thread, crops and score "
                     "combination included (as SemanticModel::infer); run_only = session.run "
                     "alone" % batch,
    }
    with open(args.json, "w") as f:
        json.dump(result, f, indent=2)
    print("onnxruntime %s: %.3f ms/block (run only %.3f), OpenCV %.3f ms/block: OpenCV/onnxruntime "
          "time %.2f; max abs logit diff %.3g over %d cubes"
          % (ort.__version__, ort_ms_per_block, result["onnxruntime_run_only_ms_per_block"],
             opencv["opencv_ms_per_block"], result["opencv_over_onnxruntime_time"], max_abs_diff, n))


if __name__ == "__main__":
    main()
