#include "asu_eval/bench_map_eval.h"

#include <algorithm>

#include "asu_semantic/semantic_input.h"

namespace asu::semantic {

namespace {

VoxelIndex GlobalVoxel(const BlockIndex& block, int linear, int s) {
  return block * s + VoxelIndex(linear % s, (linear / s) % s, linear / (s * s));
}

// Calls f(linear index, truth, predicted, labelled, instance) for every target voxel of a block.
template <typename F>
void ForEachTarget(const fusion::TsdfVolume& volume, const fusion::TsdfBlock& block,
                   const SemanticMap& map, const GroundTruthLookup& lookup, F f) {
  std::uint8_t target_class[kBlockVoxels];
  std::uint16_t target_instance[kBlockVoxels];
  if (TargetsForBlock(volume, block, lookup, target_class, target_instance) == 0) return;
  const SemanticBlock* labels = map.findBlock(block.index);
  std::size_t j = 0;  // walks labels->voxels (sorted)
  for (int i = 0; i < kBlockVoxels; ++i) {
    if (target_class[i] == kNoTargetClass) continue;
    ClassId predicted = 0;
    bool labelled = false;
    if (labels) {
      while (j < labels->voxels.size() && labels->voxels[j] < i) ++j;
      labelled = j < labels->voxels.size() && labels->voxels[j] == i;
      if (labelled) predicted = labels->label[j];
    }
    f(i, target_class[i], predicted, labelled, target_instance[i]);
  }
}

}  // namespace

MapConfusionStats AddMapConfusion(const fusion::TsdfVolume& volume, const SemanticMap& map,
                                  const GroundTruthLookup& lookup, ConfusionMatrix* confusion,
                                  std::vector<ObservedTarget>* targets) {
  MapConfusionStats stats;
  const int s = volume.config().block_size_voxels;
  for (const auto& kv : volume.blocks()) {
    ForEachTarget(volume, *kv.second, map, lookup,
                  [&](int i, ClassId truth, ClassId predicted, bool labelled, InstanceId instance) {
                    stats.unlabelled_targets += !labelled;
                    ++stats.target_voxels;
                    confusion->add(truth, predicted);
                    if (targets) targets->push_back(
                          {GlobalVoxel(kv.first, i, s), truth, instance, predicted});
                  });
  }
  return stats;
}

void IncrementalMapConfusion::refresh(const fusion::TsdfVolume& volume, const SemanticMap& map,
                                      const GroundTruthLookup& lookup,
                                      const std::vector<BlockIndex>& updated) {
  std::vector<std::uint32_t> cell(kNumClasses * kNumClasses);
  for (const BlockIndex& b : updated) {
    auto it = blocks_.find(b);
    if (it != blocks_.end()) {
      for (const auto& [k, n] : it->second) {
        totals_[k] -= n;
        target_voxels_ -= n;
      }
      blocks_.erase(it);
    }
    const fusion::TsdfBlock* block = volume.findBlock(b);
    if (!block) continue;
    std::fill(cell.begin(), cell.end(), 0u);
    bool any = false;
    ForEachTarget(volume, *block, map, lookup,
                  [&](int, ClassId truth, ClassId predicted, bool, InstanceId) {
                    ++cell[truth * kNumClasses + predicted];
                    any = true;
                  });
    if (!any) continue;
    Counts& counts = blocks_[b];
    for (std::size_t k = 0; k < cell.size(); ++k) {
      if (cell[k] == 0) continue;
      counts.push_back({static_cast<std::uint16_t>(k), cell[k]});
      totals_[k] += cell[k];
      target_voxels_ += cell[k];
    }
  }
}

ConfusionMatrix IncrementalMapConfusion::confusion() const {
  ConfusionMatrix cm;
  for (std::size_t k = 0; k < totals_.size(); ++k) {
    if (totals_[k] == 0) continue;
    cm.add(static_cast<ClassId>(k / kNumClasses), static_cast<ClassId>(k % kNumClasses),
           totals_[k]);
  }
  return cm;
}

std::vector<GroundTruthObject> ObservedGroundTruthObjects(
    const std::vector<ObservedTarget>& targets, double voxel_size_m,
    const ObjectEvalConfig& config) {
  sim::GroundTruthGrid grid;
  grid.voxel_size_m = voxel_size_m;
  grid.voxels.reserve(targets.size());
  for (const ObservedTarget& t : targets) {
    if (t.instance_id != kNoTargetInstance)
      grid.voxels.push_back({t.index, t.class_id, t.instance_id});
  }
  return GroundTruthObjects(grid, config);
}

Status ScoreObjects(const SemanticMap& map, const std::vector<ObservedTarget>& targets,
                    const sim::GroundTruthGrid& gt, double iou_threshold,
                    const ObjectTrackerConfig& tracker_config, ObjectScores* out) {
  if (Status s = tracker_config.validate(); !s.ok()) return Status::Error("object tracker: " + s.message());
  ObjectTracker tracker{tracker_config};
  ObjectUpdate objects;
  if (Status s = tracker.update(MapLabeledVoxels(map, kBlockSizeVoxels), gt.voxel_size_m, &objects);
      !s.ok()) {
    return Status::Error("object tracker: " + s.message());
  }
  ObjectEvalConfig observed;
  observed.object_classes = tracker.config().object_classes;
  out->matched =
      MatchObjects(objects.instances,
                   ObservedGroundTruthObjects(targets, gt.voxel_size_m, observed), iou_threshold)
          .total;
  const auto labels = MapLabels(map, kBlockSizeVoxels);
  out->identified = CountIdentifiedObjects(gt, LabelLookupFromMap(labels));
  return Status::Ok();
}

std::vector<LabeledVoxel> MapLabeledVoxels(const SemanticMap& map, int block_size_voxels) {
  std::vector<LabeledVoxel> out;
  out.reserve(map.numSurfaceVoxels());
  for (const auto& kv : map.blocks()) {
    const SemanticBlock& b = kv.second;
    for (std::size_t i = 0; i < b.numVoxels(); ++i) {
      const ClassId c = b.label[i];
      out.push_back({GlobalVoxel(b.index, b.voxels[i], block_size_voxels), c,
                     std::clamp(b.probOf(i)[c], 0.0f, 1.0f)});
    }
  }
  return out;
}

std::unordered_map<VoxelIndex, ClassId, IndexHash> MapLabels(const SemanticMap& map,
                                                             int block_size_voxels) {
  std::unordered_map<VoxelIndex, ClassId, IndexHash> out;
  out.reserve(map.numSurfaceVoxels());
  for (const auto& kv : map.blocks()) {
    const SemanticBlock& b = kv.second;
    for (std::size_t i = 0; i < b.numVoxels(); ++i) {
      out[GlobalVoxel(b.index, b.voxels[i], block_size_voxels)] = b.label[i];
    }
  }
  return out;
}

}  // namespace asu::semantic
