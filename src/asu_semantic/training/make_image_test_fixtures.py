#!/usr/bin/python3
"""Writes the 2-D image models of the C++ tests (test/fixtures/, image_model_test.cpp): a tiny
random-weight per-pixel classifier with the contract of image_model.h (input `rgb` 1x3x120x160,
output `logits` 1x17x120x160) with its softmax at a few pixels of a synthetic image
(image_17_classes.reference.txt: the layout check), and three the loader must refuse: 12 classes, half-resolution
output (60x80) and 4 input channels. Seeded; rerun only when the contract changes."""
import os

import torch
from torch import nn

H, W, CLASSES = 120, 160, 17


class Tiny(nn.Module):
    def __init__(self, in_channels=3, classes=CLASSES, stride=1):
        super().__init__()
        self.a = nn.Conv2d(in_channels, 8, 3, stride=stride, padding=1)
        self.b = nn.Conv2d(8, classes, 1)

    def forward(self, rgb):
        return self.b(torch.relu(self.a(rgb)))


def write(net, in_channels, path):
    net.eval()
    torch.onnx.export(net, torch.zeros(1, in_channels, H, W), path, input_names=["rgb"],
                      output_names=["logits"], opset_version=11)
    print("wrote", path, os.path.getsize(path), "bytes")


def synthetic_rgb():
    """The test image of image_model_test.cpp: 160x120, bytes r = (3x + y) % 256,
    g = (x * y) % 256, b = 255 - x, as [0, 1] floats."""
    y, x = torch.meshgrid(torch.arange(H), torch.arange(W), indexing="ij")
    rgb = torch.stack([(3 * x + y) % 256, (x * y) % 256, 255 - x]).float() / 255.0
    return rgb.unsqueeze(0)


def write_reference(net, path):
    with torch.no_grad():
        prob = torch.softmax(net(synthetic_rgb()), dim=1)[0]
    pixels = [(0, 0), (159, 0), (0, 119), (80, 60), (17, 93), (159, 119)]
    with open(path, "w") as f:  # one line per pixel: x y p_0 ... p_16
        for x, y in pixels:
            f.write("%d %d %s\n" % (x, y, " ".join("%.9g" % v for v in prob[:, y, x].tolist())))
    print("wrote", path)


def main():
    torch.manual_seed(0)
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "test", "fixtures")
    os.makedirs(out, exist_ok=True)
    net = Tiny()
    write(net, 3, os.path.join(out, "image_17_classes.onnx"))
    write_reference(net, os.path.join(out, "image_17_classes.reference.txt"))
    write(Tiny(classes=12), 3, os.path.join(out, "image_12_classes.onnx"))
    write(Tiny(stride=2), 3, os.path.join(out, "image_half_resolution.onnx"))
    write(Tiny(in_channels=4), 4, os.path.join(out, "image_4_channels.onnx"))


if __name__ == "__main__":
    main()
