"""SemNet: labels one 8^3 TSDF block from the 24^3 cube around it (the block and an 8-voxel halo).

Three paths, all with valid (unpadded) convolutions, so a block's output depends only on its cube
(receptive radius at most 8 voxels, see semantic_input.h), and only operations OpenCV 4.6 DNN runs
(no ConvTranspose3d, no 3-D Resize):
  coarse (0.20 m cells) on the whole cube 24^3: 4^3 patch conv, two 3^3 convs -> 2^3 cells
  mid    (0.10 m cells) on the centre 16^3:    2^3 patch conv, two 3^3 convs -> 4^3 cells
  fine   (0.05 m)       on the centre 10^3:    3^3 conv, 1^3 conv            -> 8^3 voxels
Each path ends in a 1x1x1 convolution to class scores for every voxel of its cells (r^3 * 17
channels, the "3-D pixel shuffle" layout), and a voxel's logits are the sum of the three paths'
scores for it. The ONNX file (ExportNet) stops before the shuffle: it returns the three score
tensors, and the C++ side (semantic_model.h) adds them and takes the softmax only for the surface
voxels it needs, which is much cheaper than permuting whole tensors in OpenCV DNN.

Layout of a path's scores: channel (k * r + sz) * r^2 + sy * r + sx holds class k for the voxel at
offset (sz, sy, sx) inside the cell (r = 4 coarse, 2 mid, 1 fine); voxel (z, y, x) of the block
lies in cell (z // r, y // r, x // r) at offset (z % r, y % r, x % r).
"""
import torch
import torch.nn as nn

NUM_CLASSES = 17
IN_CHANNELS = 6
CUBE = 24
BLOCK = 8
HALO = 8
MID = 16    # centre crop of the mid path (halo 4)
FINE = 10   # centre crop of the fine path (halo 1)


def pixel_shuffle_3d(x, r, c):
    """(N, c*r^3, D, H, W) -> (N, c, D*r, H*r, W*r)."""
    d, h, w = x.shape[2], x.shape[3], x.shape[4]
    x = x.reshape(-1, c, r, r, r, d, h, w)
    x = x.permute(0, 1, 5, 2, 6, 3, 7, 4)
    return x.reshape(-1, c, d * r, h * r, w * r)


def crops(cube):
    """The mid (16^3) and fine (10^3) centre crops of a 24^3 cube."""
    a, b = (CUBE - MID) // 2, (CUBE - FINE) // 2
    return cube[:, :, a:a + MID, a:a + MID, a:a + MID], cube[:, :, b:b + FINE, b:b + FINE, b:b + FINE]


class SemNet(nn.Module):
    def __init__(self, num_classes=NUM_CLASSES, in_channels=IN_CHANNELS):
        super().__init__()
        k = num_classes
        self.num_classes = k
        self.coarse = nn.Sequential(
            nn.Conv3d(in_channels, 24, kernel_size=4, stride=4), nn.ReLU(),
            nn.Conv3d(24, 32, 3), nn.ReLU(),
            nn.Conv3d(32, 32, 3), nn.ReLU(),
            nn.Conv3d(32, k * 64, 1))
        self.mid = nn.Sequential(
            nn.Conv3d(in_channels, 16, kernel_size=2, stride=2), nn.ReLU(),
            nn.Conv3d(16, 16, 3), nn.ReLU(),
            nn.Conv3d(16, 24, 3), nn.ReLU(),
            nn.Conv3d(24, k * 8, 1))
        self.fine = nn.Sequential(
            nn.Conv3d(in_channels, 16, 3), nn.ReLU(),
            nn.Conv3d(16, 16, 1), nn.ReLU(),
            nn.Conv3d(16, k, 1))

    def scores(self, cube, mid, fine):
        return self.coarse(cube), self.mid(mid), self.fine(fine)

    def logits(self, cube):
        mid, fine = crops(cube)
        c, m, f = self.scores(cube, mid, fine)
        k = self.num_classes
        return pixel_shuffle_3d(c, 4, k) + pixel_shuffle_3d(m, 2, k) + f

    def forward(self, cube):
        return torch.softmax(self.logits(cube), dim=1)


class ExportNet(nn.Module):
    """What goes into the ONNX file: three inputs (the cube and its two crops), three outputs."""

    def __init__(self, net):
        super().__init__()
        self.net = net

    def forward(self, cube, mid, fine):
        return self.net.scores(cube, mid, fine)


def combine_scores(coarse, mid, fine, num_classes=NUM_CLASSES):
    """NumPy version of the C++ combination: (coarse, mid, fine) scores -> N x 17 x 8^3 logits."""
    t = torch.from_numpy
    return (pixel_shuffle_3d(t(coarse), 4, num_classes) + pixel_shuffle_3d(t(mid), 2, num_classes)
            + t(fine)).numpy()
