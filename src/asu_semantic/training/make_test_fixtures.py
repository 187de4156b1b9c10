#!/usr/bin/python3
"""Writes the models the C++ tests must refuse (test/fixtures/): SemNet exported with 5 input
channels, and with 12 classes (the catalog has 6 channels and 17 classes). Seeded; rerun only when
the network layout changes."""
import os
import sys

import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import export  # noqa: E402
from asu_semnet import model as semnet  # noqa: E402


def write(net, in_channels, path):
    net.eval()
    cube = torch.zeros(1, in_channels, semnet.CUBE, semnet.CUBE, semnet.CUBE)
    mid, fine = semnet.crops(cube)
    torch.onnx.export(semnet.ExportNet(net), (cube, mid.contiguous(), fine.contiguous()), path,
                      input_names=export.INPUTS, output_names=export.OUTPUTS, opset_version=11,
                      dynamic_axes={n: {0: "blocks"} for n in export.INPUTS + export.OUTPUTS})
    print("wrote", path, os.path.getsize(path), "bytes")


def main():
    torch.manual_seed(0)
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "test", "fixtures")
    os.makedirs(out, exist_ok=True)
    write(semnet.SemNet(in_channels=5), 5, os.path.join(out, "semnet_5_channels.onnx"))
    write(semnet.SemNet(num_classes=12), semnet.IN_CHANNELS, os.path.join(out, "semnet_12_classes.onnx"))


if __name__ == "__main__":
    main()
