"""Dataset folders written by `asu_semantic_dataset` -> training cubes.

A snapshot folder holds every allocated TSDF block of a partially scanned house (blocks.npy, tsdf.npy
int8 with -128 = unobserved, rgb.npy, target.npy with 255 = no target, meta.json). A training sample is
one block with a target voxel: its 24^3 cube is assembled from the 27 blocks around it and encoded
exactly as semantic_input.h (EncodeBlockInput) does.
"""
import json
import os

import numpy as np

from .model import BLOCK, CUBE, IN_CHANNELS

HEIGHT_OFFSET_M = 1.25
HEIGHT_SCALE_M = 1.25
IGNORE = 255


def snapshot_folders(root, split):
    base = os.path.join(root, split)
    if not os.path.isdir(base):
        raise FileNotFoundError(f"no dataset split folder {base} (run asu_semantic_dataset)")
    names = sorted(n for n in os.listdir(base)
                   if os.path.isfile(os.path.join(base, n, "meta.json")))
    return [os.path.join(base, n) for n in names]


class Snapshot:
    def __init__(self, folder):
        with open(os.path.join(folder, "meta.json")) as f:
            self.meta = json.load(f)
        if self.meta.get("format") != 1 or self.meta.get("block_size_voxels") != BLOCK:
            raise ValueError(f"{folder}: unsupported dataset format or block size")
        self.folder = folder
        self.blocks = np.load(os.path.join(folder, "blocks.npy"))
        self.tsdf = np.load(os.path.join(folder, "tsdf.npy"))
        self.rgb = np.load(os.path.join(folder, "rgb.npy"))
        self.target = np.load(os.path.join(folder, "target.npy"))
        self.voxel_size_m = float(self.meta["voxel_size_m"])
        self.row = {tuple(b): i for i, b in enumerate(self.blocks.tolist())}

    def target_blocks(self):
        """Rows of the blocks holding at least one target voxel."""
        return np.nonzero((self.target != IGNORE).reshape(len(self.blocks), -1).any(axis=1))[0]

    def cube(self, row):
        """(tsdf int8 24^3 with -128 unobserved, rgb uint8 24^3 x 3) around block `row`."""
        t = np.full((CUBE, CUBE, CUBE), -128, dtype=np.int8)
        c = np.zeros((CUBE, CUBE, CUBE, 3), dtype=np.uint8)
        bx, by, bz = self.blocks[row]
        for dz in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dx in (-1, 0, 1):
                    r = self.row.get((bx + dx, by + dy, bz + dz))
                    if r is None:
                        continue
                    sz, sy, sx = (dz + 1) * BLOCK, (dy + 1) * BLOCK, (dx + 1) * BLOCK
                    t[sz:sz + BLOCK, sy:sy + BLOCK, sx:sx + BLOCK] = self.tsdf[r]
                    c[sz:sz + BLOCK, sy:sy + BLOCK, sx:sx + BLOCK] = self.rgb[r]
        return t, c

    def block_z0(self, row):
        """Voxel z index of the cube's first layer."""
        return int(self.blocks[row][2]) * BLOCK - BLOCK


def encode(tsdf_q, rgb, z0, voxel_size_m):
    """Network input (N x 6 x 24^3 float32) from quantised cubes (N x 24^3, N x 24^3 x 3) and their
    first voxel z indices (N), as EncodeBlockInput does."""
    n = len(z0)
    obs = tsdf_q != -128
    x = np.zeros((n, IN_CHANNELS, CUBE, CUBE, CUBE), dtype=np.float32)
    x[:, 0] = np.where(obs, tsdf_q.astype(np.float32) / 127.0, 0.0)
    x[:, 1] = obs
    for k in range(3):
        x[:, 2 + k] = np.where(obs, rgb[..., k].astype(np.float32) / 255.0 - 0.5, 0.0)
    z_m = (np.asarray(z0)[:, None] + np.arange(CUBE)[None, :] + 0.5) * voxel_size_m
    x[:, 5] = ((z_m - HEIGHT_OFFSET_M) / HEIGHT_SCALE_M).astype(np.float32)[:, :, None, None]
    return x


def class_weights(counts, power=0.5, max_ratio=20.0):
    """Inverse-frequency^power weights over classes with counts, normalised to mean 1 over them."""
    counts = np.asarray(counts, dtype=np.float64)
    w = np.zeros_like(counts)
    present = counts > 0
    w[present] = 1.0 / np.power(counts[present], power)
    w[present] = np.minimum(w[present], w[present].min() * max_ratio)
    w[present] /= w[present].mean()
    return w.astype(np.float32)


def build_samples(folders, blocks_per_snapshot, rng, num_classes, log=print):
    """Chooses up to blocks_per_snapshot target blocks per snapshot, favouring blocks with rare
    classes, and returns (tsdf_q N x 24^3, rgb N x 24^3 x 3, z0 N, target N x 8^3, voxel_size_m)."""
    tsdfs, rgbs, z0s, targets = [], [], [], []
    counts = np.zeros(num_classes, dtype=np.int64)
    voxel_size = None
    for i, folder in enumerate(folders):
        snap = Snapshot(folder)
        if voxel_size is None:
            voxel_size = snap.voxel_size_m
        elif abs(voxel_size - snap.voxel_size_m) > 1e-9:
            raise ValueError(f"{folder}: voxel size differs from the other snapshots")
        rows = snap.target_blocks()
        if len(rows) == 0:
            continue
        tgt = snap.target[rows].reshape(len(rows), -1)
        hist = np.stack([(tgt == c).sum(axis=1) for c in range(num_classes)], axis=1)
        freq = hist.sum(axis=0) + 1
        # Score of a block: its voxels weighted by 1 / class frequency in this snapshot.
        score = (hist / freq[None, :]).sum(axis=1) + 1e-9
        k = min(blocks_per_snapshot, len(rows))
        chosen = rng.choice(len(rows), size=k, replace=False, p=score / score.sum())
        for j in np.sort(chosen):
            row = rows[j]
            t, c = snap.cube(row)
            tsdfs.append(t)
            rgbs.append(c)
            z0s.append(snap.block_z0(row))
            targets.append(snap.target[row])
        counts += hist[chosen].sum(axis=0)
        if log and (i + 1) % 20 == 0:
            log(f"  loaded {i + 1}/{len(folders)} snapshots, {len(tsdfs)} blocks")
    if not tsdfs:
        raise ValueError("no target blocks in the dataset")
    return (np.stack(tsdfs), np.stack(rgbs), np.asarray(z0s, dtype=np.int32), np.stack(targets),
            voxel_size, counts)
