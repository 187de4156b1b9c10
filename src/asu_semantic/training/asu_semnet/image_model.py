"""ImageNet (the 2-D appearance module of issue #19): per-pixel class logits of one RGB frame.

The contract with the C++ side that back-projects the pixels' class distributions into the
volume (fixed; MODEL_CARD.md, "2-D appearance module"):
  input  `rgb`    1 x 3 x 120 x 160 float32, RGB order, values in [0, 1]: the 640x480 render
                  downsampled by 4 with area averaging (cv2.INTER_AREA);
  output `logits` 1 x 17 x 120 x 160 float32, the 17 classes of asu_core/class_catalog.h
                  (id 0 = unlabeled, never a target); output pixel (u, v) covers input pixel (u, v).

A small fully convolutional encoder-decoder (U-Net shape): a full-resolution stem, three stride-2
downsamplings (to 60x80, 30x40, 15x20), a dilated context block at 1/8 resolution, and three
decoder stages that upsample by 2 (nearest neighbour, which OpenCV 4.6 DNN reproduces exactly),
concatenate the encoder's features of that resolution and convolve. Every convolution is 3x3 with
padding ("same"), followed by BatchNorm and ReLU; only Conv, BatchNormalization, Relu, Resize
(nearest, 2-D) and Concat go into the ONNX file. Any input whose sides are multiples of 8 runs;
the export fixes 120x160.
"""
import torch
import torch.nn as nn
import torch.nn.functional as F

NUM_CLASSES = 17
HEIGHT = 120
WIDTH = 160
INPUT_NAME = "rgb"
OUTPUT_NAME = "logits"
DEFAULT_WIDTHS = (16, 32, 48, 64)


def conv_bn(c_in, c_out, stride=1, dilation=1):
    return nn.Sequential(
        nn.Conv2d(c_in, c_out, 3, stride=stride, padding=dilation, dilation=dilation, bias=False),
        nn.BatchNorm2d(c_out), nn.ReLU(inplace=True))


class ImageNet(nn.Module):
    def __init__(self, widths=DEFAULT_WIDTHS, num_classes=NUM_CLASSES):
        super().__init__()
        w0, w1, w2, w3 = widths
        self.widths = tuple(widths)
        self.num_classes = num_classes
        self.stem = nn.Sequential(conv_bn(3, w0), conv_bn(w0, w0))              # 1/1
        self.down1 = nn.Sequential(conv_bn(w0, w1, stride=2), conv_bn(w1, w1))  # 1/2
        self.down2 = nn.Sequential(conv_bn(w1, w2, stride=2), conv_bn(w2, w2))  # 1/4
        self.down3 = nn.Sequential(conv_bn(w2, w3, stride=2), conv_bn(w3, w3),  # 1/8
                                   conv_bn(w3, w3, dilation=2), conv_bn(w3, w3, dilation=4))
        self.up2 = conv_bn(w3 + w2, w2)
        self.up1 = conv_bn(w2 + w1, w1)
        self.up0 = conv_bn(w1 + w0, w0)
        self.head = nn.Conv2d(w0, num_classes, 1)

    @staticmethod
    def _up(x, skip):
        x = F.interpolate(x, scale_factor=2.0, mode="nearest")
        return torch.cat([x, skip], dim=1)

    def forward(self, rgb):
        """rgb: (N, 3, H, W) in [0, 1], H and W multiples of 8 -> logits (N, classes, H, W)."""
        f0 = self.stem(rgb - 0.5)
        f1 = self.down1(f0)
        f2 = self.down2(f1)
        f3 = self.down3(f2)
        x = self.up2(self._up(f3, f2))
        x = self.up1(self._up(x, f1))
        x = self.up0(self._up(x, f0))
        return self.head(x)


def num_parameters(model):
    return sum(p.numel() for p in model.parameters())


def export_onnx(model, path):
    """Writes the eval-mode model (BatchNorm with its running statistics) as opset 11 ONNX with the
    fixed input and output names and shapes of the contract."""
    model.eval()
    dummy = torch.zeros(1, 3, HEIGHT, WIDTH)
    torch.onnx.export(model, dummy, path, input_names=[INPUT_NAME], output_names=[OUTPUT_NAME],
                      opset_version=11, do_constant_folding=True)


def opencv_logits(onnx_path, frames):
    """Logits from the ONNX file run by cv2.dnn, one frame at a time as the C++ side runs it.
    frames: (N, 3, HEIGHT, WIDTH) float32 in [0, 1]."""
    import cv2
    import numpy as np
    net = cv2.dnn.readNetFromONNX(onnx_path)
    out = []
    for x in frames:
        net.setInput(np.ascontiguousarray(x[None], dtype=np.float32), INPUT_NAME)
        out.append(net.forward(OUTPUT_NAME))
    return np.concatenate(out)
