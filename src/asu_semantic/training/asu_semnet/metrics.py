"""Voxel accuracy and mean IoU over the classes present (the same definitions as the C++
ConfusionMatrix in asu_eval: include/asu_eval/confusion_matrix.h)."""
import numpy as np


def confusion(truth, pred, num_classes):
    idx = truth.astype(np.int64) * num_classes + pred.astype(np.int64)
    return np.bincount(idx, minlength=num_classes * num_classes).reshape(num_classes, num_classes)


def accuracy(cm):
    t = cm.sum()
    return float(np.trace(cm) / t) if t else 0.0


def mean_iou(cm):
    tp = np.diag(cm).astype(np.float64)
    fp = cm.sum(axis=0) - tp
    fn = cm.sum(axis=1) - tp
    present = cm.sum(axis=1) > 0
    if not present.any():
        return 0.0, {}
    iou = tp / np.maximum(tp + fp + fn, 1)
    return float(iou[present].mean()), {int(c): float(iou[c]) for c in np.nonzero(present)[0]}
