// The incremental semantic map: for every TSDF block with a surface voxel, the network's class
// distribution of each surface voxel (semantic_input.h: SurfaceMask), and the one before it.
//
// Exactness: the network's output for a block depends only on the block's 24^3 cube (the block
// and its 26 neighbours), so after markChanged(changed) only blocks in the 26-neighbourhood of a
// changed block are recomputed by update(); every other block keeps its stored result, which
// equals what a full recompute of the same volume would give. markAll() forces a full recompute.
//
// Change gate (markChanged(volume, changed) with relabel_min_input_change > 0, the paper's "bypass
// the known and unchanged voxels"): every frame in view nudges the TSDF of thousands of voxels by
// a fraction of a millimetre, and each nudge would re-label 27 blocks. A changed block re-labels
// its neighbourhood only when one of its voxels moved its network input (semantic_input.h:
// TSDF / truncation, colour / 255) by more than the threshold since the block last did, or became
// observed or unobserved. Bound: the input a stored block was labelled from differs from the
// current volume's by at most twice the threshold per voxel and channel (observed flags and
// heights are exact) once no update is pending.
//
// The previous distribution of a voxel is the one it had before the last recompute that changed
// it (a recompute giving the identical distribution keeps the older "previous"), which is what the
// planner's semantic information gain compares (paper eq. 6).
#pragma once

#include <cstdint>
#include <memory>
#include <set>
#include <unordered_map>
#include <vector>

#include "asu_core/class_catalog.h"
#include "asu_core/status.h"
#include "asu_core/voxel_grid.h"
#include "asu_fusion/tsdf_volume.h"
#include "asu_semantic/semantic_model.h"

namespace asu::semantic {

struct SemanticBlock {
  BlockIndex index;
  std::vector<std::uint16_t> voxels;  // linear indices (x + 8 * (y + 8 * z)) of surface voxels, sorted
  std::vector<float> prob;            // voxels.size() x kNumClasses: current distribution
  std::vector<float> prev_prob;       // voxels.size() x kNumClasses: previous one (if has_prev)
  std::vector<std::uint8_t> has_prev; // 1 when the voxel had an earlier, different distribution
  std::vector<ClassId> label;         // argmax of prob
  std::uint64_t updated = 0;          // update count of the last recompute
  double entropy_nats = 0.0;          // sum over voxels of -sum p log p

  std::size_t numVoxels() const { return voxels.size(); }
  const float* probOf(std::size_t i) const { return prob.data() + i * kNumClasses; }
  const float* prevProbOf(std::size_t i) const { return prev_prob.data() + i * kNumClasses; }
};

struct SemanticUpdateStats {
  std::size_t blocks_recomputed = 0;   // blocks run through the network in this update
  std::size_t blocks_reused = 0;       // blocks with a stored result that were not recomputed
  std::size_t blocks_removed = 0;      // blocks that lost their surface voxels or left the volume
  std::size_t blocks_pending = 0;      // dirty blocks left for the next update (max_blocks_per_update)
  std::size_t nan_blocks_skipped = 0;  // dirty blocks holding non-finite values: kept as they were
  std::size_t nonfinite_voxels = 0;    // non-finite voxels met in cubes (read as unobserved)
  std::size_t changes_gated = 0;       // changed blocks whose change stayed below the gate
                                       // (markChanged(volume, ...) calls since the last update)
  std::size_t surface_voxels = 0;      // in the whole map after the update
  double encode_ms = 0.0, network_ms = 0.0, store_ms = 0.0, total_ms = 0.0;
};

// The change gate of the semantic node and of asu_bench (docs/benchmarks.md: a third less network
// time in the exploration loop; on the semantic benchmark's houses the same accuracy and mIoU).
constexpr double kNodeRelabelMinInputChange = 0.1;

struct SemanticMapConfig {
  // At most this many blocks are recomputed per update() (0 = no limit); the rest stay dirty,
  // nearest-first is not attempted: the order is the block order (deterministic).
  std::size_t max_blocks_per_update = 0;
  // The change gate (above): the largest change of a voxel's network input (|d tsdf| /
  // truncation_distance_m, |d colour| / 255) that does not re-label its block's neighbourhood.
  // 0 = every change re-labels (the map equals a full recompute). Must be in [0, 1).
  double relabel_min_input_change = 0.0;
  Status validate() const;
};

// The semantic node's defaults (the same in asu_bench's loop).
inline SemanticMapConfig NodeSemanticMapConfig() {
  SemanticMapConfig c;
  c.relabel_min_input_change = kNodeRelabelMinInputChange;
  return c;
}

class SemanticMap {
 public:
  SemanticMap(std::shared_ptr<SemanticModel> model, const SemanticMapConfig& config);

  // Marks the blocks whose cube touches a changed block (the changed ones and their neighbours).
  void markChanged(const std::vector<BlockIndex>& changed);
  // The same through the change gate: `volume` holds the changed blocks' new data. With
  // relabel_min_input_change 0 it is markChanged(changed).
  void markChanged(const fusion::TsdfVolume& volume, const std::vector<BlockIndex>& changed);
  // Marks every block of the volume and every stored block (a full recompute).
  void markAll(const fusion::TsdfVolume& volume);
  std::size_t numDirty() const { return dirty_.size(); }

  // Recomputes dirty blocks of `volume` (the volume the changes were made to). The volume must
  // have 8^3 blocks (VolumeMatchesNetwork). On a network error nothing stored changes and the
  // blocks stay dirty. `updated` (optional) receives the blocks recomputed or removed, sorted.
  Status update(const fusion::TsdfVolume& volume, SemanticUpdateStats* stats,
                std::vector<BlockIndex>* updated = nullptr);

  const SemanticBlock* findBlock(const BlockIndex& index) const;
  const std::unordered_map<BlockIndex, SemanticBlock, IndexHash>& blocks() const { return blocks_; }
  std::vector<BlockIndex> blockIndices() const;  // sorted
  std::size_t numSurfaceVoxels() const { return surface_voxels_; }
  double totalEntropyNats() const { return total_entropy_; }
  std::uint64_t updateCount() const { return update_count_; }
  void clear();

 private:
  std::shared_ptr<SemanticModel> model_;
  SemanticMapConfig config_;
  std::unordered_map<BlockIndex, SemanticBlock, IndexHash> blocks_;
  std::set<BlockIndex, fusion::BlockIndexLess> dirty_;
  // The change gate's reference: each block's input as it was when it last re-labelled.
  struct InputSnapshot {
    std::vector<float> tsdf_m;      // NaN = unobserved
    std::vector<std::uint8_t> rgb;
  };
  std::unordered_map<BlockIndex, InputSnapshot, IndexHash> snapshots_;
  std::size_t changes_gated_ = 0;
  bool changedBeyondGate(const fusion::TsdfVolume& volume, const fusion::TsdfBlock* block) const;
  void takeSnapshot(const fusion::TsdfBlock& block);
  void markNeighbourhood(const BlockIndex& b);
  std::size_t surface_voxels_ = 0;
  double total_entropy_ = 0.0;
  std::uint64_t update_count_ = 0;
  std::vector<float> cubes_, logits_;  // scratch
};

}  // namespace asu::semantic
