#!/usr/bin/python3
"""Trains SemNet on dataset folders written by asu_semantic_dataset, seeded, CPU only.

  train.py --data DIR --out DIR [--epochs 12] [--blocks-per-snapshot 160] [--seed 1]

Writes OUT/checkpoint.pt (best validation mean IoU), OUT/history.json (per-epoch loss and metrics)
and OUT/training.json (arguments, sample counts, class weights, final validation metrics). The
ONNX export and its check are done by export.py.
"""
import argparse
import json
import os
import sys
import time

import numpy as np
import torch
import torch.nn.functional as F

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from asu_semnet import data, metrics  # noqa: E402
from asu_semnet.model import NUM_CLASSES, SemNet  # noqa: E402
from asu_semnet.progress import Progress  # noqa: E402


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--data", required=True, help="dataset root (holds train/ and val/)")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--epochs", type=int, default=12)
    p.add_argument("--blocks-per-snapshot", type=int, default=160)
    p.add_argument("--val-blocks-per-snapshot", type=int, default=120)
    p.add_argument("--batch", type=int, default=32)
    p.add_argument("--lr", type=float, default=2e-3)
    p.add_argument("--weight-decay", type=float, default=1e-4)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--max-snapshots", type=int, default=0, help="use at most this many (0 = all)")
    p.add_argument("--colour-augment", choices=("on", "off"), default="on",
                   help="colour changes that keep the network from trusting our colours")
    p.add_argument("--device", choices=("auto", "cpu", "cuda"), default="auto",
                   help="auto: a CUDA device when PyTorch sees one")
    a = p.parse_args(argv)
    for name in ("epochs", "blocks_per_snapshot", "val_blocks_per_snapshot", "batch", "threads"):
        if getattr(a, name) <= 0:
            p.error(f"--{name.replace('_', '-')} must be positive")
    if not a.lr > 0:
        p.error("--lr must be positive")
    return a


class Cubes:
    """The quantised cubes in memory (about 55 kB per block); encoded to floats per batch."""

    def __init__(self, tsdf_q, rgb, z0, target, voxel_size):
        self.tsdf_q, self.rgb, self.z0, self.voxel_size = tsdf_q, rgb, z0, voxel_size
        self.target = torch.from_numpy(target.astype(np.int64))

    def __len__(self):
        return len(self.z0)

    def batch(self, idx):
        idx = np.asarray(idx)
        x = data.encode(self.tsdf_q[idx], self.rgb[idx], self.z0[idx], self.voxel_size)
        return torch.from_numpy(x), self.target[idx]


def augment(x, y, gen, colour=True):
    """Random rotation by k*90 deg about z and mirror in x (the scenes have no preferred
    orientation in the floor plane), and, with colour, a change of the colour channels that keeps
    the network from trusting the colours of our generator: every sample gets per-channel gains
    (0.7-1.3) and an offset (+-0.08); with probability 0.4 its channels are permuted (another hue),
    with 0.2 it is made grey (luminance), and with 0.15 its colour is taken away altogether (one
    grey level for every observed voxel, as an untextured world renders)."""
    k = int(torch.randint(0, 4, (1,), generator=gen))
    if k:
        x = torch.rot90(x, k, dims=(3, 4))
        y = torch.rot90(y, k, dims=(2, 3))
    if int(torch.randint(0, 2, (1,), generator=gen)):
        x = torch.flip(x, dims=(4,))
        y = torch.flip(y, dims=(3,))
    x = x.clone()
    n = x.shape[0]
    obs = x[:, 1:2]
    rgb = x[:, 2:5] + 0.5
    if colour:
        gain = 0.7 + 0.6 * torch.rand((n, 3, 1, 1, 1), generator=gen)
        offset = 0.16 * torch.rand((n, 1, 1, 1, 1), generator=gen) - 0.08
        rgb = rgb * gain + offset
        u = torch.rand((n, 3), generator=gen)
        perms = torch.stack([torch.randperm(3, generator=gen) for _ in range(n)])
        permute = u[:, 0] < 0.4
        if permute.any():
            rgb[permute] = torch.stack([rgb[i, perms[i]] for i in torch.nonzero(permute)[:, 0]])
        grey = u[:, 1] < 0.2
        if grey.any():
            lum = (0.299 * rgb[grey, 0] + 0.587 * rgb[grey, 1] + 0.114 * rgb[grey, 2])
            rgb[grey] = lum[:, None].expand(-1, 3, -1, -1, -1)
        flat = u[:, 2] < 0.15
        if flat.any():
            level = 0.3 + 0.4 * torch.rand((int(flat.sum()), 1, 1, 1, 1), generator=gen)
            rgb[flat] = level.expand(-1, 3, *rgb.shape[2:])
    else:
        rgb = rgb * (0.75 + 0.5 * torch.rand((n, 1, 1, 1, 1), generator=gen))
    x[:, 2:5] = rgb.clamp(0.0, 1.0) * obs - 0.5 * obs
    return x.contiguous(), y.contiguous()


def repo_path(path):
    """A path as training.json records it: relative to the repository when inside it (the file is
    shipped next to the model), else only its last component, so that no machine's folder is
    written into the repository."""
    repo = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../.."))
    full = os.path.abspath(path)
    if full == repo or full.startswith(repo + os.sep):
        return os.path.relpath(full, repo)
    return os.path.join("(outside the repository)", os.path.basename(os.path.normpath(full)))


def pick_device(name):
    """cpu, cuda, or auto (cuda when PyTorch sees a device). Training on CUDA uses the same seed
    and data; its floating-point sums differ in the last bits, so the model is not byte-identical
    to a CPU run, and the export check (OpenCV against torch) decides as on the CPU."""
    if name == "auto":
        name = "cuda" if torch.cuda.is_available() else "cpu"
    if name == "cuda" and not torch.cuda.is_available():
        raise SystemExit("train.py: --device cuda: PyTorch sees no CUDA device")
    return torch.device(name)


def evaluate(model, cubes, batch, device=torch.device("cpu")):
    model.eval()
    cm = np.zeros((NUM_CLASSES, NUM_CLASSES), dtype=np.int64)
    loss_sum, n = 0.0, 0
    with torch.no_grad():
        for i in range(0, len(cubes), batch):
            x, t = cubes.batch(range(i, min(i + batch, len(cubes))))
            logits = model.logits(x.to(device)).cpu()
            mask = t != data.IGNORE
            if mask.any():
                loss_sum += float(F.cross_entropy(logits, t, ignore_index=data.IGNORE,
                                                  reduction="sum"))
                n += int(mask.sum())
                pred = logits.argmax(dim=1)
                cm += metrics.confusion(t[mask].numpy(), pred[mask].numpy(), NUM_CLASSES)
    miou, per_class = metrics.mean_iou(cm)
    return {"loss": loss_sum / max(n, 1), "voxel_accuracy": metrics.accuracy(cm), "mean_iou": miou,
            "iou_per_class": per_class, "voxels": int(cm.sum())}


def main(argv=None):
    a = parse_args(argv)
    torch.manual_seed(a.seed)
    torch.set_num_threads(a.threads)
    rng = np.random.default_rng(a.seed)
    os.makedirs(a.out, exist_ok=True)

    train_folders = data.snapshot_folders(a.data, "train")
    val_folders = data.snapshot_folders(a.data, "val")
    if a.max_snapshots:
        train_folders = train_folders[:a.max_snapshots]
        val_folders = val_folders[:max(1, a.max_snapshots // 4)]
    print(f"train: {len(train_folders)} snapshots, val: {len(val_folders)} snapshots", flush=True)
    t0 = time.time()
    tq, tr, tz, ty, voxel, counts = data.build_samples(train_folders, a.blocks_per_snapshot, rng,
                                                        NUM_CLASSES)
    vq, vr, vz, vy, _, _ = data.build_samples(val_folders, a.val_blocks_per_snapshot, rng,
                                              NUM_CLASSES)
    xt = Cubes(tq, tr, tz, ty, voxel)
    xv = Cubes(vq, vr, vz, vy, voxel)
    print(f"samples: train {len(xt)} blocks, val {len(xv)} blocks ({time.time() - t0:.0f} s)",
          flush=True)
    weights = data.class_weights(counts)
    print("class weights:", " ".join(f"{c}:{w:.2f}" for c, w in enumerate(weights) if w > 0))

    device = pick_device(a.device)
    print(f"device: {device}", flush=True)
    model = SemNet().to(device)
    opt = torch.optim.AdamW(model.parameters(), lr=a.lr, weight_decay=a.weight_decay)
    steps_per_epoch = (len(xt) + a.batch - 1) // a.batch
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=a.lr, epochs=a.epochs,
                                                steps_per_epoch=steps_per_epoch)
    wt = torch.from_numpy(weights).to(device)
    gen = torch.Generator().manual_seed(a.seed)
    history, best = [], None
    for epoch in range(1, a.epochs + 1):
        model.train()
        perm = torch.randperm(len(xt), generator=gen)
        bar = Progress(len(xt), f"epoch {epoch}/{a.epochs}")
        loss_sum, nb = 0.0, 0
        t_epoch = time.time()
        for i in range(0, len(xt), a.batch):
            idx = perm[i:i + a.batch].numpy()
            x, y = augment(*xt.batch(idx), gen, colour=a.colour_augment == "on")
            loss = F.cross_entropy(model.logits(x.to(device)), y.to(device), weight=wt,
                                   ignore_index=data.IGNORE)
            opt.zero_grad()
            loss.backward()
            opt.step()
            sched.step()
            loss_sum += float(loss)
            nb += 1
            bar.update(len(idx), f"loss {loss_sum / nb:.3f}")
        bar.close()
        val = evaluate(model, xv, 64, device)
        row = {"epoch": epoch, "train_loss": loss_sum / max(nb, 1), "val_loss": val["loss"],
               "val_voxel_accuracy": val["voxel_accuracy"], "val_mean_iou": val["mean_iou"],
               "seconds": time.time() - t_epoch}
        history.append(row)
        print(f"epoch {epoch}: train loss {row['train_loss']:.4f}  val loss {val['loss']:.4f}  "
              f"val acc {val['voxel_accuracy']:.4f}  val mIoU {val['mean_iou']:.4f}  "
              f"({row['seconds']:.0f} s)", flush=True)
        if best is None or val["mean_iou"] > best["mean_iou"]:
            best = dict(val, epoch=epoch)
            torch.save({k: v.cpu() for k, v in model.state_dict().items()},
                       os.path.join(a.out, "checkpoint.pt"))
        with open(os.path.join(a.out, "history.json"), "w") as f:
            json.dump(history, f, indent=1)
    summary = {"args": dict(vars(a), data=repo_path(a.data), out=repo_path(a.out)),
               "train_snapshots": [os.path.basename(f) for f in train_folders],
               "val_snapshots": [os.path.basename(f) for f in val_folders],
               "train_blocks": len(xt), "val_blocks": len(xv), "voxel_size_m": voxel,
               "class_weights": weights.tolist(), "train_target_voxels": counts.tolist(),
               "best": best}
    with open(os.path.join(a.out, "training.json"), "w") as f:
        json.dump(summary, f, indent=1)
    print(f"best epoch {best['epoch']}: val acc {best['voxel_accuracy']:.4f} "
          f"mIoU {best['mean_iou']:.4f}; checkpoint {os.path.join(a.out, 'checkpoint.pt')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
