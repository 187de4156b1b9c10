#!/usr/bin/python3
"""Trains ImageNet (asu_semnet/image_model.py, the 2-D appearance module of issue #19) on the frames
written by asu_semantic_image_dataset, seeded and deterministic on the CPU, and exports it to ONNX
with a check against OpenCV DNN.

  train_image.py --data DIR --out DIR [--epochs 8] [--batch 16] [--seed 1] [--onnx MODEL.onnx]
  train_image.py --fixture MODEL.onnx        # a tiny randomly initialised model of the same contract

DIR holds train/ and val/, each with one folder per seed (rgb.npy (F, 120, 160, 3) uint8,
label.npy (F, 120, 160) uint8, meta.json). Writes OUT/checkpoint.pt (the epoch of the best
validation mean IoU), OUT/history.json (per epoch: loss, validation pixel accuracy, mean IoU) and
OUT/training.json (arguments, frame counts, class weights, parameters, time, final validation
metrics per class), then OUT/imagenet.onnx (or --onnx) with MODEL.onnx.check.json beside it:
cv2.dnn against torch on validation frames; the file is kept only when the max abs logit
difference is within --tolerance (exit 1 otherwise).
"""
import argparse
import glob
import json
import os
import sys
import tempfile
import time

import numpy as np
import torch
import torch.nn.functional as F

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from asu_semnet import metrics  # noqa: E402
from asu_semnet.image_model import (HEIGHT, NUM_CLASSES, WIDTH, ImageNet, export_onnx,  # noqa: E402
                                    num_parameters, opencv_logits)

IGNORE = 0  # class 0 (unlabeled / nothing rendered) is never a target
FIXTURE_WIDTHS = (4, 4, 4, 4)


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--data", help="dataset root (holds train/ and val/)")
    p.add_argument("--out", help="output folder")
    p.add_argument("--onnx", default="", help="where the exported model goes (default OUT/imagenet.onnx)")
    p.add_argument("--fixture", default="", metavar="MODEL.onnx",
                   help="only write a tiny randomly initialised model of the contract (and its check)")
    p.add_argument("--epochs", type=int, default=8)
    p.add_argument("--batch", type=int, default=16)
    p.add_argument("--lr", type=float, default=3e-3)
    p.add_argument("--weight-decay", type=float, default=1e-4)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--max-train-frames", type=int, default=0, help="use at most this many (0 = all)")
    p.add_argument("--colour-augment", choices=("on", "off"), default="on",
                   help="brightness, contrast, hue, saturation jitter, channel swaps, grey frames")
    p.add_argument("--device", choices=("auto", "cpu", "cuda"), default="auto",
                   help="auto: a CUDA device when PyTorch sees one")
    p.add_argument("--tolerance", type=float, default=1e-3,
                   help="export check: max abs logit difference cv2.dnn vs torch")
    a = p.parse_args(argv)
    if not a.fixture and (not a.data or not a.out):
        p.error("--data and --out are required (or --fixture)")
    for name in ("epochs", "batch", "threads"):
        if getattr(a, name) <= 0:
            p.error(f"--{name.replace('_', '-')} must be positive")
    if not a.lr > 0:
        p.error("--lr must be positive")
    return a


def pick_device(name):
    """As train.py: cpu, cuda, or auto. A CUDA model differs from a CPU one in the last bits."""
    if name == "auto":
        name = "cuda" if torch.cuda.is_available() else "cpu"
    if name == "cuda" and not torch.cuda.is_available():
        raise SystemExit("train_image.py: --device cuda: PyTorch sees no CUDA device")
    return torch.device(name)


def repo_path(path):
    """Relative to the repository when inside it, else only its last component (no machine's
    folders go into the shipped training.json)."""
    repo = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../.."))
    full = os.path.abspath(path)
    if full == repo or full.startswith(repo + os.sep):
        return os.path.relpath(full, repo)
    return os.path.join("(outside the repository)", os.path.basename(os.path.normpath(full)))


def load_split(root, split, max_frames=0):
    """All frames of a split: rgb (N, 120, 160, 3) uint8, label (N, 120, 160) uint8, and the seed
    folders in order."""
    folders = sorted(d for d in glob.glob(os.path.join(root, split, "s*"))
                     if os.path.exists(os.path.join(d, "meta.json")))
    if not folders:
        raise SystemExit(f"train_image.py: no seed folders with meta.json in {root}/{split}")
    rgbs, labels = [], []
    for d in folders:
        rgb, label = np.load(os.path.join(d, "rgb.npy")), np.load(os.path.join(d, "label.npy"))
        if rgb.shape[1:] != (HEIGHT, WIDTH, 3) or label.shape != rgb.shape[:3]:
            raise SystemExit(f"train_image.py: {d}: rgb {rgb.shape} / label {label.shape}, "
                             f"expected (F, {HEIGHT}, {WIDTH}, 3) / (F, {HEIGHT}, {WIDTH})")
        if label.max(initial=0) >= NUM_CLASSES:
            raise SystemExit(f"train_image.py: {d}: label {label.max()} >= {NUM_CLASSES}")
        rgbs.append(rgb)
        labels.append(label)
    rgb, label = np.concatenate(rgbs), np.concatenate(labels)
    if max_frames and len(rgb) > max_frames:  # an even subsample, deterministic
        keep = np.linspace(0, len(rgb) - 1, max_frames).round().astype(np.int64)
        rgb, label = rgb[keep], label[keep]
    return rgb, label, folders


def to_input(rgb_u8):
    """(N, H, W, 3) uint8 -> (N, 3, H, W) float32 in [0, 1], the network's input."""
    return torch.from_numpy(np.ascontiguousarray(rgb_u8)).permute(0, 3, 1, 2).float() / 255.0


def augment(x, y, gen, colour=True):
    """Mirror in u with p 0.5 (a frame and its mirror image are equally likely scenes), and with
    colour a per-frame colour change in the spirit of train.py --colour-augment, so that the
    network cannot rely on our generator's colours: brightness gain 0.6-1.4, contrast 0.6-1.4
    about the frame's mean, saturation 0-1.6, a hue rotation by up to +-180 deg (in the YIQ chroma
    plane), per-channel gains 0.85-1.15, with p 0.3 the channels permuted, with p 0.15 grey, and
    Gaussian pixel noise (sigma up to 0.03)."""
    n = x.shape[0]
    flip = torch.rand(n, generator=gen) < 0.5
    if flip.any():
        x = x.clone()
        y = y.clone()
        x[flip] = torch.flip(x[flip], dims=(3,))
        y[flip] = torch.flip(y[flip], dims=(2,))
    if not colour:
        return x, y
    u = torch.rand((n, 10), generator=gen)
    lum_w = torch.tensor([0.299, 0.587, 0.114]).view(1, 3, 1, 1)
    # hue and saturation: rotate and scale the chroma of YIQ
    to_yiq = torch.tensor([[0.299, 0.587, 0.114], [0.596, -0.274, -0.322], [0.211, -0.523, 0.312]])
    from_yiq = torch.linalg.inv(to_yiq)
    angle = (u[:, 0] * 2.0 - 1.0) * np.pi
    sat = u[:, 1] * 1.6
    c, s = torch.cos(angle) * sat, torch.sin(angle) * sat
    rot = torch.zeros((n, 3, 3))
    rot[:, 0, 0] = 1.0
    rot[:, 1, 1], rot[:, 1, 2], rot[:, 2, 1], rot[:, 2, 2] = c, -s, s, c
    m = from_yiq.unsqueeze(0) @ rot @ to_yiq.unsqueeze(0)  # (n, 3, 3)
    gains = 0.85 + 0.3 * torch.rand((n, 3), generator=gen)
    m = gains.unsqueeze(2) * m
    perm = u[:, 2] < 0.3
    for i in torch.nonzero(perm)[:, 0].tolist():
        m[i] = m[i][torch.randperm(3, generator=gen)]
    grey = u[:, 3] < 0.15
    if grey.any():
        m[grey] = lum_w.view(1, 1, 3).expand(int(grey.sum()), 3, 3)
    x = torch.einsum("nij,njhw->nihw", m, x)
    mean = (x * lum_w).sum(1, keepdim=True).mean(dim=(2, 3), keepdim=True)
    contrast = (0.6 + 0.8 * u[:, 4]).view(n, 1, 1, 1)
    x = (x - mean) * contrast + mean
    x = x * (0.6 + 0.8 * u[:, 5]).view(n, 1, 1, 1)
    x = x + torch.randn(x.shape, generator=gen) * (0.03 * u[:, 6]).view(n, 1, 1, 1)
    return x.clamp(0.0, 1.0), y


def class_weights(labels):
    """1 / sqrt(pixel frequency) of the target classes, capped at 20x the smallest, mean 1 over
    the classes present (class 0 and absent classes weigh 0)."""
    counts = np.bincount(labels.reshape(-1), minlength=NUM_CLASSES).astype(np.float64)
    counts[IGNORE] = 0
    w = np.zeros(NUM_CLASSES)
    present = counts > 0
    w[present] = 1.0 / np.sqrt(counts[present] / counts.sum())
    w[present] = np.minimum(w[present], 20.0 * w[present].min())
    w[present] /= w[present].mean()
    return w.astype(np.float32), counts.astype(np.int64)


def evaluate(model, rgb, label, batch, device):
    model.eval()
    cm = np.zeros((NUM_CLASSES, NUM_CLASSES), dtype=np.int64)
    loss_sum, n = 0.0, 0
    with torch.no_grad():
        for i in range(0, len(rgb), batch):
            x = to_input(rgb[i:i + batch]).to(device)
            t = torch.from_numpy(label[i:i + batch].astype(np.int64))
            logits = model(x).cpu()
            mask = t != IGNORE
            if mask.any():
                loss_sum += float(F.cross_entropy(logits, t, ignore_index=IGNORE, reduction="sum"))
                n += int(mask.sum())
                pred = logits.argmax(dim=1)
                cm += metrics.confusion(t[mask].numpy(), pred[mask].numpy(), NUM_CLASSES)
    miou, per_class = metrics.mean_iou(cm)
    return {"loss": loss_sum / max(n, 1), "pixel_accuracy": metrics.accuracy(cm),
            "mean_iou": miou, "iou_per_class": per_class, "pixels": int(cm.sum())}, cm


def export_checked(model, onnx_path, frames, tolerance, extra=None):
    """Exports model to onnx_path only when cv2.dnn reproduces torch on frames (N, 3, H, W) within
    tolerance (max abs logit difference); writes onnx_path.check.json either way. True on pass."""
    import cv2
    model = model.cpu().eval()
    fd, tmp = tempfile.mkstemp(suffix=".onnx", dir=os.path.dirname(os.path.abspath(onnx_path)))
    os.close(fd)
    try:
        export_onnx(model, tmp)
        with torch.no_grad():
            ref = model(torch.from_numpy(frames)).numpy()
        got = opencv_logits(tmp, frames)
        diff = float(np.abs(got - ref).max()) if got.shape == ref.shape else float("inf")
        report = {
            "onnx": os.path.basename(onnx_path), "opencv": cv2.__version__,
            "torch": torch.__version__, "opset": 11, "frames": int(len(frames)),
            "input": {"name": "rgb", "shape": [1, 3, HEIGHT, WIDTH]},
            "output": {"name": "logits", "shape": [1, NUM_CLASSES, HEIGHT, WIDTH],
                       "opencv_shape": list(got.shape[1:])},
            "max_abs_logit_diff": diff, "max_abs_logit": float(np.abs(ref).max()),
            "argmax_agreement": float((got.argmax(1) == ref.argmax(1)).mean())
            if got.shape == ref.shape else 0.0,
            "tolerance": tolerance, "passed": bool(diff <= tolerance)}
        if extra:
            report.update(extra)
        with open(onnx_path + ".check.json", "w") as f:
            json.dump(report, f, indent=2)
            f.write("\n")
        if report["passed"]:
            os.chmod(tmp, 0o644)  # mkstemp makes it private
            os.replace(tmp, onnx_path)
        print(f"export check: max abs logit diff {diff:.3g} (logits up to "
              f"{report['max_abs_logit']:.3g}), argmax agreement {report['argmax_agreement']:.4f}"
              f" -> {'ok, ' + onnx_path if report['passed'] else 'FAILED'}", flush=True)
        return report["passed"]
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def write_fixture(path, seed):
    """A tiny ImageNet with random weights and random BatchNorm statistics (so that every layer
    does something), checked like a trained model on random frames."""
    torch.manual_seed(seed)
    model = ImageNet(FIXTURE_WIDTHS)
    with torch.no_grad():
        for mod in model.modules():
            if isinstance(mod, torch.nn.BatchNorm2d):
                mod.running_mean.uniform_(-0.2, 0.2)
                mod.running_var.uniform_(0.5, 2.0)
    frames = np.random.RandomState(seed).rand(3, 3, HEIGHT, WIDTH).astype(np.float32)
    ok = export_checked(model, path, frames, 1e-4, extra={
        "fixture": f"randomly initialised, widths {list(FIXTURE_WIDTHS)}, seed {seed}, "
                   f"{num_parameters(model)} parameters; not a trained model"})
    return 0 if ok else 1


def main(argv=None):
    a = parse_args(argv)
    torch.set_num_threads(a.threads)
    if a.fixture:
        return write_fixture(a.fixture, a.seed)
    torch.manual_seed(a.seed)
    np.random.seed(a.seed)
    device = pick_device(a.device)
    os.makedirs(a.out, exist_ok=True)
    onnx_path = a.onnx or os.path.join(a.out, "imagenet.onnx")

    t_load = time.time()
    xt, yt, train_folders = load_split(a.data, "train", a.max_train_frames)
    xv, yv, val_folders = load_split(a.data, "val")
    weights, counts = class_weights(yt)
    print(f"device: {device}; {len(xt)} training frames from {len(train_folders)} seeds, "
          f"{len(xv)} validation frames from {len(val_folders)} seeds "
          f"({time.time() - t_load:.1f} s to load)", flush=True)

    model = ImageNet().to(device)
    print(f"ImageNet widths {list(model.widths)}: {num_parameters(model)} parameters", flush=True)
    opt = torch.optim.AdamW(model.parameters(), lr=a.lr, weight_decay=a.weight_decay)
    steps_per_epoch = (len(xt) + a.batch - 1) // a.batch
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=a.lr, epochs=a.epochs,
                                                steps_per_epoch=steps_per_epoch)
    wt = torch.from_numpy(weights).to(device)
    gen = torch.Generator().manual_seed(a.seed)
    history, best, best_state = [], None, None
    t_train = time.time()
    for epoch in range(1, a.epochs + 1):
        model.train()
        t0 = time.time()
        order = torch.randperm(len(xt), generator=gen).numpy()
        loss_sum, nb = 0.0, 0
        for b in range(steps_per_epoch):
            idx = np.sort(order[b * a.batch:(b + 1) * a.batch])
            x = to_input(xt[idx])
            y = torch.from_numpy(yt[idx].astype(np.int64))
            x, y = augment(x, y, gen, colour=a.colour_augment == "on")
            loss = F.cross_entropy(model(x.to(device)), y.to(device), weight=wt,
                                   ignore_index=IGNORE)
            opt.zero_grad()
            loss.backward()
            opt.step()
            sched.step()
            loss_sum += float(loss)
            nb += 1
            if b % 50 == 0:
                print(f"  epoch {epoch} batch {b}/{steps_per_epoch} loss {loss_sum / nb:.4f} "
                      f"({time.time() - t0:.0f} s)", flush=True)
        val, _ = evaluate(model, xv, yv, 32, device)
        row = {"epoch": epoch, "train_loss": loss_sum / max(nb, 1), "val_loss": val["loss"],
               "val_pixel_accuracy": val["pixel_accuracy"], "val_mean_iou": val["mean_iou"],
               "seconds": time.time() - t0}
        history.append(row)
        print(f"epoch {epoch}: train loss {row['train_loss']:.4f}, val loss {val['loss']:.4f}, "
              f"pixel accuracy {val['pixel_accuracy']:.4f}, mean IoU {val['mean_iou']:.4f} "
              f"({row['seconds']:.0f} s)", flush=True)
        with open(os.path.join(a.out, "history.json"), "w") as f:
            json.dump(history, f, indent=2)
        if best is None or val["mean_iou"] > best["val_mean_iou"]:
            best = row
            best_state = {k: v.detach().cpu().clone() for k, v in model.state_dict().items()}
            torch.save({"state_dict": best_state, "widths": list(model.widths), "epoch": epoch},
                       os.path.join(a.out, "checkpoint.pt"))
    train_seconds = time.time() - t_train

    model.load_state_dict(best_state)
    model = model.cpu()
    val, cm = evaluate(model, xv, yv, 32, torch.device("cpu"))
    names = class_names()
    info = {
        "args": {k: (repo_path(v) if k in ("data", "out", "onnx") and v else v)
                 for k, v in vars(a).items()},
        "model": {"widths": list(model.widths), "parameters": num_parameters(model)},
        "train_seeds": [os.path.basename(d) for d in train_folders],
        "val_seeds": [os.path.basename(d) for d in val_folders],
        "train_frames": int(len(xt)), "val_frames": int(len(xv)),
        "train_pixels_per_class": {names[c]: int(counts[c]) for c in range(1, NUM_CLASSES)},
        "class_weights": {names[c]: float(weights[c]) for c in range(1, NUM_CLASSES)},
        "best_epoch": best["epoch"], "train_seconds": train_seconds,
        "val": {"pixel_accuracy": val["pixel_accuracy"], "mean_iou": val["mean_iou"],
                "pixels": val["pixels"],
                "iou_per_class": {names[c]: v for c, v in val["iou_per_class"].items()}},
        "val_confusion": cm.tolist(),
    }
    with open(os.path.join(a.out, "training.json"), "w") as f:
        json.dump(info, f, indent=2)
    print(f"best epoch {best['epoch']}: pixel accuracy {val['pixel_accuracy']:.4f}, "
          f"mean IoU {val['mean_iou']:.4f}; {train_seconds / 60:.1f} min of training", flush=True)
    for c, v in sorted(val["iou_per_class"].items(), key=lambda kv: -kv[1]):
        print(f"  {names[c]:16s} IoU {v:.3f}")

    rng = np.random.RandomState(a.seed)
    pick = np.sort(rng.choice(len(xv), size=min(8, len(xv)), replace=False))
    frames = to_input(xv[pick]).numpy()
    ok = export_checked(model, onnx_path, frames, a.tolerance,
                        extra={"check_frames": "validation frames " + ",".join(map(str, pick))})
    return 0 if ok else 1


def class_names():
    """The names of asu_core/class_catalog.h, read from the header so that they cannot drift."""
    header = os.path.join(os.path.dirname(os.path.abspath(__file__)),
                          "../../asu_core/include/asu_core/class_catalog.h")
    names = {0: "unlabeled"}
    try:
        import re
        with open(header) as f:
            for m in re.finditer(r"k(\w+) = (\d+),", f.read()):
                names[int(m.group(2))] = re.sub(r"(?<!^)([A-Z])", r"_\1", m.group(1)).lower()
    except OSError:
        pass
    return {c: names.get(c, str(c)) for c in range(NUM_CLASSES)}


if __name__ == "__main__":
    sys.exit(main())
