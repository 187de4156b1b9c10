// The referee's score: how much of a scene's ground-truth surface a semantic map has observed and
// labelled correctly, and how many objects it has identified (paper Section 4, "objects
// identified"). ROS-free; asu_sim_referee feeds it from semantic/blocks.
//
// Definitions (all voxels on the ground truth's grid, the shared 0.05 m grid by default):
// - gt voxels: ground-truth voxels with class_id > 0.
// - labelled voxels: the semantic map's surface voxels, each with a class id (0 = unlabeled counts
//   as a surface voxel whose label is never correct).
// - observed: a gt voxel with a labelled voxel at it or at one of its 26 neighbours, since the
//   fused surface lies up to a voxel off the true one.
// - predicted label of an observed gt voxel: the labelled voxel at the gt voxel if there is one,
//   else the nearest labelled neighbour: the 6 face neighbours first, then the 12 edge, then the
//   8 corner neighbours; within one ring the first in scan order (dz, then dy, then dx, each from
//   -1 to 1). correct: the predicted label equals the gt class.
// - objects: gt instances (instance_id > 0) with at least min_object_voxels gt voxels; with
//   furniture_only_objects, not those whose class (the majority class of their voxels, ties to the
//   lower id) is structure, i.e. named wall, floor, ceiling or door in the class catalog.
// - identified: an object with at least half of its gt voxels correct (2 * correct >= total).
#pragma once

#include <array>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "asu_core/class_catalog.h"
#include "asu_core/status.h"
#include "asu_core/voxel_grid.h"
#include "asu_sim/ground_truth.h"

namespace asu::sim {

struct CoverageConfig {
  int min_object_voxels = 40;          // smaller instances are not counted as objects
  bool furniture_only_objects = true;  // leave wall, floor, ceiling and door out of the objects
  Status validate() const;
};

struct CoverageScore {
  std::uint64_t gt_voxels = 0;
  std::uint64_t observed_voxels = 0;
  std::uint64_t correct_voxels = 0;
  std::uint64_t labelled_voxels = 0;
  std::uint32_t objects_total = 0;
  std::uint32_t objects_identified = 0;
  double observedFraction() const;  // observed / gt; 0 when there are no gt voxels
  double correctFraction() const;   // correct / gt; 0 when there are no gt voxels
  double accuracy() const;          // correct / observed; 0 when nothing is observed
};

class CoverageEvaluator {
 public:
  static constexpr int kBlockSizeVoxels = 8;
  static constexpr int kVoxelsPerBlock = kBlockSizeVoxels * kBlockSizeVoxels * kBlockSizeVoxels;
  // (linear index x + 8 * (y + 8 * z) inside the block, class id) per surface voxel.
  using BlockLabels = std::vector<std::pair<std::uint16_t, ClassId>>;

  // config must be valid (validate()); the ground truth is copied into a per-block layout.
  CoverageEvaluator(const GroundTruthGrid& gt, const CoverageConfig& config);

  // Replaces the labels of one block of the semantic map. A linear index >= 512 or a class id
  // >= kNumClasses is a data error: nothing changes and the error says which entry. A repeated
  // linear index keeps the last label.
  Status setBlock(const BlockIndex& block, const BlockLabels& labels);
  void removeBlock(const BlockIndex& block);
  void clear();

  // Recomputes the score from scratch: per gt block, the 27 neighbouring label blocks are looked
  // up once, so the cost is one hash lookup per block plus array reads per gt voxel.
  CoverageScore score() const;

  double voxelSizeM() const { return voxel_size_m_; }
  std::size_t numLabelBlocks() const { return labels_.size(); }
  std::uint64_t numLabelledVoxels() const { return labelled_voxels_; }
  std::uint32_t numObjects() const { return static_cast<std::uint32_t>(object_gt_voxels_.size()); }

 private:
  static constexpr ClassId kNoLabel = 0xFFFF;
  static constexpr std::uint32_t kNoObject = 0xFFFFFFFFu;

  struct GtVoxel {
    std::uint16_t linear;
    ClassId class_id;
    std::uint32_t object;  // index into object_gt_voxels_, or kNoObject
  };
  struct GtBlock {
    BlockIndex index;
    std::vector<GtVoxel> voxels;
  };
  struct LabelBlock {
    std::array<ClassId, kVoxelsPerBlock> label;
    std::uint32_t count = 0;
  };

  double voxel_size_m_;
  std::vector<GtBlock> gt_blocks_;               // sorted by block index (z, y, x)
  std::vector<std::uint32_t> object_gt_voxels_;  // per object, in instance id order
  std::uint64_t gt_voxels_ = 0;
  std::unordered_map<BlockIndex, LabelBlock, IndexHash> labels_;
  std::uint64_t labelled_voxels_ = 0;
};

}  // namespace asu::sim
