#include "asu_sim/coverage_eval.h"

#include <algorithm>
#include <cassert>
#include <cstdlib>
#include <map>
#include <string>

namespace asu::sim {
namespace {

constexpr int kB = CoverageEvaluator::kBlockSizeVoxels;

struct Offset {
  int dx, dy, dz;
};

// The 26 neighbour offsets in the order the predicted label is looked for: face, edge, corner
// rings, each in scan order (dz, dy, dx from -1 to 1). A stable sort by ring keeps scan order.
std::array<Offset, 26> NeighbourOrder() {
  std::array<Offset, 26> order{};
  int n = 0;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (dx != 0 || dy != 0 || dz != 0) order[n++] = {dx, dy, dz};
  std::stable_sort(order.begin(), order.end(), [](const Offset& a, const Offset& b) {
    return std::abs(a.dx) + std::abs(a.dy) + std::abs(a.dz) <
           std::abs(b.dx) + std::abs(b.dy) + std::abs(b.dz);
  });
  return order;
}

// Structure is decided by name so that the catalog stays the one place where ids are assigned.
std::array<bool, kNumClasses> StructureClasses() {
  std::array<bool, kNumClasses> structure{};
  for (const char* name : {"wall", "floor", "ceiling", "door"}) {
    ClassId id = 0;
    if (ClassIdFromName(name, &id)) structure[id] = true;
  }
  return structure;
}

bool BlockLess(const BlockIndex& a, const BlockIndex& b) {
  if (a.z() != b.z()) return a.z() < b.z();
  if (a.y() != b.y()) return a.y() < b.y();
  return a.x() < b.x();
}

}  // namespace

Status CoverageConfig::validate() const {
  if (min_object_voxels < 1) {
    return Status::Error("min_object_voxels must be >= 1 (got " +
                         std::to_string(min_object_voxels) + ")");
  }
  return Status::Ok();
}

double CoverageScore::observedFraction() const {
  return gt_voxels > 0 ? double(observed_voxels) / double(gt_voxels) : 0.0;
}
double CoverageScore::correctFraction() const {
  return gt_voxels > 0 ? double(correct_voxels) / double(gt_voxels) : 0.0;
}
double CoverageScore::accuracy() const {
  return observed_voxels > 0 ? double(correct_voxels) / double(observed_voxels) : 0.0;
}

CoverageEvaluator::CoverageEvaluator(const GroundTruthGrid& gt, const CoverageConfig& config)
    : voxel_size_m_(gt.voxel_size_m) {
  assert(config.validate().ok());
  // Instances: voxel count and class histogram, in instance id order (std::map) so that object
  // indices do not depend on hashing.
  struct InstanceStats {
    std::uint32_t voxels = 0;
    std::array<std::uint32_t, kNumClasses> per_class{};
  };
  std::map<InstanceId, InstanceStats> instances;
  for (const LabeledVoxel& v : gt.voxels) {
    if (v.class_id == 0 || v.class_id >= kNumClasses) continue;
    ++gt_voxels_;
    if (v.instance_id == 0) continue;
    InstanceStats& s = instances[v.instance_id];
    ++s.voxels;
    ++s.per_class[v.class_id];
  }
  const std::array<bool, kNumClasses> structure = StructureClasses();
  std::map<InstanceId, std::uint32_t> object_of;
  for (const auto& [id, s] : instances) {
    const auto majority = std::max_element(s.per_class.begin(), s.per_class.end());  // first max
    const ClassId class_id = static_cast<ClassId>(majority - s.per_class.begin());
    if (s.voxels < static_cast<std::uint32_t>(config.min_object_voxels)) continue;
    if (config.furniture_only_objects && structure[class_id]) continue;
    object_of[id] = static_cast<std::uint32_t>(object_gt_voxels_.size());
    object_gt_voxels_.push_back(s.voxels);
  }
  // Group the gt voxels by block, blocks in (z, y, x) order.
  std::map<BlockIndex, std::vector<GtVoxel>, decltype(&BlockLess)> by_block(&BlockLess);
  for (const LabeledVoxel& v : gt.voxels) {
    if (v.class_id == 0 || v.class_id >= kNumClasses) continue;
    const BlockIndex b = BlockIndexOf(v.index, kB);
    const VoxelIndex local = v.index - b * kB;
    const auto obj = v.instance_id == 0 ? object_of.end() : object_of.find(v.instance_id);
    by_block[b].push_back(
        {static_cast<std::uint16_t>(local.x() + kB * (local.y() + kB * local.z())), v.class_id,
         obj == object_of.end() ? kNoObject : obj->second});
  }
  gt_blocks_.reserve(by_block.size());
  for (auto& [index, voxels] : by_block) gt_blocks_.push_back({index, std::move(voxels)});
}

Status CoverageEvaluator::setBlock(const BlockIndex& block, const BlockLabels& labels) {
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i].first >= kVoxelsPerBlock) {
      return Status::Error("voxel " + std::to_string(i) + ": linear index " +
                           std::to_string(labels[i].first) +
                           " >= " + std::to_string(kVoxelsPerBlock));
    }
    if (labels[i].second >= kNumClasses) {
      return Status::Error("voxel " + std::to_string(i) + ": class id " +
                           std::to_string(labels[i].second) + " is not in the class catalog");
    }
  }
  removeBlock(block);
  if (labels.empty()) return Status::Ok();
  LabelBlock& b = labels_[block];
  b.label.fill(kNoLabel);
  for (const auto& [linear, class_id] : labels) {
    if (b.label[linear] == kNoLabel) ++b.count;
    b.label[linear] = class_id;
  }
  labelled_voxels_ += b.count;
  return Status::Ok();
}

void CoverageEvaluator::removeBlock(const BlockIndex& block) {
  const auto it = labels_.find(block);
  if (it == labels_.end()) return;
  labelled_voxels_ -= it->second.count;
  labels_.erase(it);
}

void CoverageEvaluator::clear() {
  labels_.clear();
  labelled_voxels_ = 0;
}

CoverageScore CoverageEvaluator::score() const {
  static const std::array<Offset, 26> kOrder = NeighbourOrder();
  CoverageScore s;
  s.gt_voxels = gt_voxels_;
  s.labelled_voxels = labelled_voxels_;
  s.objects_total = numObjects();
  std::vector<std::uint32_t> object_correct(object_gt_voxels_.size(), 0);
  for (const GtBlock& gb : gt_blocks_) {
    // The 27 label blocks around this gt block, slot (dz + 1) * 9 + (dy + 1) * 3 + (dx + 1).
    std::array<const LabelBlock*, 27> near{};
    bool any = false;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = labels_.find(gb.index + BlockIndex(dx, dy, dz));
          const LabelBlock* p = it == labels_.end() ? nullptr : &it->second;
          near[(dz + 1) * 9 + (dy + 1) * 3 + (dx + 1)] = p;
          any = any || p != nullptr;
        }
    if (!any) continue;
    // Label at local coordinates in [-1, 8] of this block (kNoLabel where there is none).
    const auto label_at = [&near](int x, int y, int z) -> ClassId {
      const int bx = x < 0 ? 0 : (x >= kB ? 2 : 1);
      const int by = y < 0 ? 0 : (y >= kB ? 2 : 1);
      const int bz = z < 0 ? 0 : (z >= kB ? 2 : 1);
      const LabelBlock* p = near[bz * 9 + by * 3 + bx];
      if (p == nullptr) return kNoLabel;
      const int lx = x - (bx - 1) * kB, ly = y - (by - 1) * kB, lz = z - (bz - 1) * kB;
      return p->label[lx + kB * (ly + kB * lz)];
    };
    for (const GtVoxel& v : gb.voxels) {
      const int x = v.linear % kB, y = (v.linear / kB) % kB, z = v.linear / (kB * kB);
      ClassId predicted = label_at(x, y, z);
      for (std::size_t i = 0; predicted == kNoLabel && i < kOrder.size(); ++i) {
        predicted = label_at(x + kOrder[i].dx, y + kOrder[i].dy, z + kOrder[i].dz);
      }
      if (predicted == kNoLabel) continue;
      ++s.observed_voxels;
      if (predicted != v.class_id) continue;
      ++s.correct_voxels;
      if (v.object != kNoObject) ++object_correct[v.object];
    }
  }
  for (std::size_t i = 0; i < object_correct.size(); ++i) {
    if (2ull * object_correct[i] >= object_gt_voxels_[i]) ++s.objects_identified;
  }
  return s;
}

}  // namespace asu::sim
