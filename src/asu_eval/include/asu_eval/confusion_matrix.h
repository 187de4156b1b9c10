// Confusion matrix over the class catalog for voxel-level evaluation: accuracy, per-class IoU and
// the mean IoU over the classes present in the ground truth.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "asu_core/class_catalog.h"

namespace asu::semantic {

class ConfusionMatrix {
 public:
  ConfusionMatrix() { counts_.fill(0); }
  // Ids >= kNumClasses are ignored (not counted).
  void add(ClassId truth, ClassId predicted, std::uint64_t n = 1);
  void merge(const ConfusionMatrix& other);

  std::uint64_t total() const;
  std::uint64_t count(ClassId truth, ClassId predicted) const {
    return counts_[truth * kNumClasses + predicted];
  }
  std::uint64_t truthCount(ClassId truth) const;
  double accuracy() const;  // 0 when empty
  // IoU of one class: tp / (tp + fp + fn); negative when the class is neither true nor predicted.
  double iou(ClassId c) const;
  // Mean IoU over the classes with at least one true voxel (0 when empty).
  double meanIou() const;
  // The classes with at least one true voxel.
  std::vector<ClassId> presentClasses() const;

 private:
  std::array<std::uint64_t, kNumClasses * kNumClasses> counts_;
};

}  // namespace asu::semantic
