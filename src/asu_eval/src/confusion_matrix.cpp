#include "asu_eval/confusion_matrix.h"

namespace asu::semantic {

void ConfusionMatrix::add(ClassId truth, ClassId predicted, std::uint64_t n) {
  if (truth >= kNumClasses || predicted >= kNumClasses) return;
  counts_[truth * kNumClasses + predicted] += n;
}

void ConfusionMatrix::merge(const ConfusionMatrix& other) {
  for (std::size_t i = 0; i < counts_.size(); ++i) counts_[i] += other.counts_[i];
}

std::uint64_t ConfusionMatrix::total() const {
  std::uint64_t t = 0;
  for (std::uint64_t c : counts_) t += c;
  return t;
}

std::uint64_t ConfusionMatrix::truthCount(ClassId truth) const {
  std::uint64_t t = 0;
  for (int p = 0; p < kNumClasses; ++p) t += count(truth, static_cast<ClassId>(p));
  return t;
}

double ConfusionMatrix::accuracy() const {
  const std::uint64_t t = total();
  if (t == 0) return 0.0;
  std::uint64_t correct = 0;
  for (int c = 0; c < kNumClasses; ++c) correct += count(c, c);
  return static_cast<double>(correct) / static_cast<double>(t);
}

double ConfusionMatrix::iou(ClassId c) const {
  std::uint64_t tp = count(c, c), fp = 0, fn = 0;
  for (int o = 0; o < kNumClasses; ++o) {
    if (o == c) continue;
    fp += count(static_cast<ClassId>(o), c);
    fn += count(c, static_cast<ClassId>(o));
  }
  const std::uint64_t denom = tp + fp + fn;
  if (denom == 0) return -1.0;
  return static_cast<double>(tp) / static_cast<double>(denom);
}

std::vector<ClassId> ConfusionMatrix::presentClasses() const {
  std::vector<ClassId> present;
  for (int c = 0; c < kNumClasses; ++c)
    if (truthCount(static_cast<ClassId>(c)) > 0) present.push_back(static_cast<ClassId>(c));
  return present;
}

double ConfusionMatrix::meanIou() const {
  const std::vector<ClassId> present = presentClasses();
  if (present.empty()) return 0.0;
  double sum = 0.0;
  for (ClassId c : present) sum += iou(c);
  return sum / static_cast<double>(present.size());
}

}  // namespace asu::semantic
