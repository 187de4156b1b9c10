#!/usr/bin/python3
"""Exports a SemNet checkpoint to ONNX and accepts it only when OpenCV DNN (the runtime of the C++
node) reproduces torch on real cubes.

  export.py --checkpoint OUT/checkpoint.pt --onnx MODEL.onnx [--data DIR] [--tolerance 1e-4]

The check runs torch and cv2.dnn on the same inputs (validation cubes from DIR when given, plus
random and all-unobserved cubes) and compares the class probabilities (max_abs_diff; the
logit difference is reported too); on failure nothing is written to
--onnx and the exit status is 1. A JSON report goes next to the model (MODEL.onnx.check.json).
"""
import argparse
import json
import os
import sys
import tempfile

import numpy as np
import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from asu_semnet import data  # noqa: E402
from asu_semnet.model import (CUBE, FINE, IN_CHANNELS, MID, NUM_CLASSES, ExportNet, SemNet,  # noqa: E402
                              combine_scores, crops)


INPUTS = ["cube24", "cube16", "cube10"]
OUTPUTS = ["coarse_scores", "mid_scores", "fine_scores"]


def export_onnx(model, path):
    model.eval()
    cube = torch.zeros(2, IN_CHANNELS, CUBE, CUBE, CUBE)
    mid, fine = crops(cube)
    axes = {name: {0: "blocks"} for name in INPUTS + OUTPUTS}
    torch.onnx.export(ExportNet(model), (cube, mid.contiguous(), fine.contiguous()), path,
                      input_names=INPUTS, output_names=OUTPUTS, opset_version=11,
                      do_constant_folding=True, dynamic_axes=axes)


def check_inputs(data_root, rng, count=48):
    xs = []
    if data_root:
        folders = data.snapshot_folders(data_root, "val")[:4]
        q, r, z, _, voxel, _ = data.build_samples(folders, count // max(len(folders), 1), rng,
                                                  NUM_CLASSES, log=None)
        xs.append(data.encode(q, r, z, voxel))
    rand = rng.uniform(-1.0, 1.0, size=(8, IN_CHANNELS, CUBE, CUBE, CUBE)).astype(np.float32)
    rand[:, 1] = rand[:, 1] > 0
    xs.append(rand)
    empty = np.zeros((2, IN_CHANNELS, CUBE, CUBE, CUBE), dtype=np.float32)
    empty[:, 5] = rng.uniform(-1.0, 1.0, size=(2, 1, 1, 1)).astype(np.float32)
    xs.append(empty)
    return np.concatenate(xs)


def opencv_forward(onnx_path, x, batch=16):
    """Logits from the ONNX file run by cv2.dnn, combined as the C++ side does."""
    import cv2
    net = cv2.dnn.readNetFromONNX(onnx_path)
    out = []
    a, b = (CUBE - MID) // 2, (CUBE - FINE) // 2
    for i in range(0, len(x), batch):
        cube = x[i:i + batch]
        net.setInput(np.ascontiguousarray(cube), INPUTS[0])
        net.setInput(np.ascontiguousarray(cube[:, :, a:a + MID, a:a + MID, a:a + MID]), INPUTS[1])
        net.setInput(np.ascontiguousarray(cube[:, :, b:b + FINE, b:b + FINE, b:b + FINE]), INPUTS[2])
        c, m, f = net.forward(OUTPUTS)
        out.append(combine_scores(c, m, f))
    return np.concatenate(out), cv2.__version__


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--checkpoint", required=True)
    p.add_argument("--onnx", required=True)
    p.add_argument("--data", default="", help="dataset root: check on its validation cubes")
    p.add_argument("--tolerance", type=float, default=1e-4)
    p.add_argument("--seed", type=int, default=7)
    a = p.parse_args(argv)
    torch.set_num_threads(2)
    model = SemNet()
    model.load_state_dict(torch.load(a.checkpoint, map_location="cpu"))
    model.eval()
    out_dir = os.path.dirname(os.path.abspath(a.onnx))
    os.makedirs(out_dir, exist_ok=True)
    fd, tmp = tempfile.mkstemp(suffix=".onnx", dir=out_dir)
    os.close(fd)
    try:
        export_onnx(model, tmp)
        import onnx
        onnx.checker.check_model(onnx.load(tmp))
        x = check_inputs(a.data, np.random.default_rng(a.seed))
        with torch.no_grad():
            ref = model.logits(torch.from_numpy(x)).numpy()
        got, cv_version = opencv_forward(tmp, x)
        if got.shape != ref.shape:
            print(f"export refused: OpenCV output shape {got.shape} != torch {ref.shape}")
            return 1
        logit_diff = float(np.abs(got - ref).max())
        prob_ref = torch.softmax(torch.from_numpy(ref), dim=1).numpy()
        prob_got = torch.softmax(torch.from_numpy(got), dim=1).numpy()
        diff = float(np.abs(prob_got - prob_ref).max())
        agree = float((got.argmax(1) == ref.argmax(1)).mean())
        report = {"cubes": int(len(x)), "max_abs_diff": diff, "max_abs_logit_diff": logit_diff,
                  "max_abs_logit": float(np.abs(ref).max()), "argmax_agreement": agree,
                  "tolerance": a.tolerance, "opencv": cv_version, "torch": torch.__version__,
                  "onnx_opset": 11}
        print(json.dumps(report))
        if not diff <= a.tolerance:
            print(f"export refused: OpenCV's probabilities differ from torch's by {diff:g} > "
                  f"{a.tolerance:g}")
            return 1
        os.chmod(tmp, 0o644)  # mkstemp makes it private
        os.replace(tmp, a.onnx)
        tmp = None
        with open(a.onnx + ".check.json", "w") as f:
            json.dump(report, f, indent=1)
        print(f"exported {a.onnx} (OpenCV {cv_version} matches torch: max probability diff "
              f"{diff:.2e}, logit diff {logit_diff:.2e})")
        return 0
    finally:
        if tmp and os.path.exists(tmp):
            os.remove(tmp)


if __name__ == "__main__":
    sys.exit(main())
