// Evaluation of a SemanticMap against the ground-truth targets (label_targets.h) of the volume it
// labels, for the semantic benchmark: voxel confusion, the ground-truth objects as observed, and
// the map's labels in the forms the object tracker and CountIdentifiedObjects take.
#pragma once

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "asu_core/class_catalog.h"
#include "asu_core/voxel_grid.h"
#include "asu_fusion/tsdf_volume.h"
#include "asu_eval/confusion_matrix.h"
#include "asu_eval/label_targets.h"
#include "asu_eval/object_eval.h"
#include "asu_semantic/object_tracker.h"
#include "asu_semantic/semantic_map.h"

namespace asu::semantic {

// A voxel with a target: an observed surface voxel with ground truth at or next to it.
struct ObservedTarget {
  VoxelIndex index;
  ClassId class_id = 0;
  InstanceId instance_id = 0;
  ClassId predicted = 0;  // the map's label (0 where it has none)
};

struct MapConfusionStats {
  std::size_t target_voxels = 0;
  std::size_t unlabelled_targets = 0;  // target voxels the map has no label for (counted as 0)
};

// Adds (target, predicted) of every target voxel of the volume (TargetsForBlock) to *confusion;
// predicted = the map's label of that voxel (argmax of its distribution), 0 (unlabeled) where the
// map has none. Appends the target voxels to *targets when given.
MapConfusionStats AddMapConfusion(const fusion::TsdfVolume& volume, const SemanticMap& map,
                                  const GroundTruthLookup& lookup, ConfusionMatrix* confusion,
                                  std::vector<ObservedTarget>* targets = nullptr);

// AddMapConfusion kept up to date as the map is: after each SemanticMap::update, refresh()
// re-scores only the blocks that update recomputed or removed. That is exact: a block's targets
// (its surface voxels, which read its face neighbours) and its labels change only when a block of
// its 26-neighbourhood changed, which makes it dirty, and a dirty block is recomputed (or removed
// when it lost its surface voxels; one that never had any has no targets).
class IncrementalMapConfusion {
 public:
  void refresh(const fusion::TsdfVolume& volume, const SemanticMap& map,
               const GroundTruthLookup& lookup, const std::vector<BlockIndex>& updated);
  ConfusionMatrix confusion() const;  // over every block scored so far
  std::size_t targetVoxels() const { return target_voxels_; }

 private:
  // Per block: (truth * kNumClasses + predicted, count) of its target voxels.
  using Counts = std::vector<std::pair<std::uint16_t, std::uint32_t>>;
  std::unordered_map<BlockIndex, Counts, IndexHash> blocks_;
  std::vector<std::uint64_t> totals_ = std::vector<std::uint64_t>(kNumClasses * kNumClasses, 0);
  std::size_t target_voxels_ = 0;
};

// The ground-truth objects as far as they were observed: the target voxels grouped by their
// instance id (GroundTruthObjects on them: object classes, at least config.min_gt_voxels observed
// target voxels, the box spanning those voxels).
std::vector<GroundTruthObject> ObservedGroundTruthObjects(
    const std::vector<ObservedTarget>& targets, double voxel_size_m,
    const ObjectEvalConfig& config);

struct ObjectScores {
  ObjectCounts matched;  // predicted, ground truth (observed), true positives
  IdentifiedObjects identified;
};

// The object figures of a fully scanned map: ObjectTracker (with `tracker`) on every labelled
// voxel -> predicted instances, matched by MatchObjects at iou_threshold against
// ObservedGroundTruthObjects(targets) (ObjectEvalConfig's defaults: at least 40 observed target
// voxels, whatever the tracker keeps); and CountIdentifiedObjects on the whole ground truth `gt`.
// Errors are the tracker's.
Status ScoreObjects(const SemanticMap& map, const std::vector<ObservedTarget>& targets,
                    const sim::GroundTruthGrid& gt, double iou_threshold,
                    const ObjectTrackerConfig& tracker, ObjectScores* out);

// Every surface voxel of the map with its label and that label's probability (tracker input).
std::vector<LabeledVoxel> MapLabeledVoxels(const SemanticMap& map, int block_size_voxels);

// The map's label of every surface voxel (for LabelLookupFromMap / CountIdentifiedObjects).
std::unordered_map<VoxelIndex, ClassId, IndexHash> MapLabels(const SemanticMap& map,
                                                             int block_size_voxels);

}  // namespace asu::semantic
