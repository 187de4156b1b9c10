// Semantic information of surface voxels (paper eq. 6) and its per-cell sums for the InfoGrid.
//
// For a voxel with current distribution p_new and previous distribution p (asu_semantic keeps
// both, semantic_map.h):
//   label kept (argmax equal):                  I = H(p) - H(p_new)       (clamped at 0)
//   label changed and confidence increased:     I = H(p_new)
//   otherwise:                                   I = 0
// H(p) = -sum_s p_s ln p_s (nats). A voxel labelled for the first time (no previous
// distribution) counts as "label changed, confidence increased" (from nothing): I = H(p_new).
// The paper writes case 1 without a sign condition; an entropy that grew is no information
// gained, hence the clamp (the "otherwise" case).
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "asu_core/voxel_grid.h"
#include "asu_planner/info_grid.h"

namespace asu::planner {

double DistributionEntropyNats(const float* p, int num_classes);
// eq. 6; prev may be nullptr (no previous distribution).
double SemanticInformationNats(const float* prev, const float* current, int num_classes);

// One 8^3 block of the semantic map, as asu_semantic publishes it (SemanticBlock message or
// asu_semantic::SemanticBlock): voxels are linear indices x + 8 * (y + 8 * z) within the block;
// prob and prev_prob are voxels x num_classes, row-major; has_prev[i] says whether prev_prob of
// voxel i is meaningful. The pointers are only read during setBlock().
struct SemanticBlockView {
  BlockIndex index;
  int block_size_voxels = kDefaultBlockSizeVoxels;
  int num_classes = 0;
  std::size_t num_voxels = 0;
  const std::uint16_t* voxels = nullptr;
  const float* prob = nullptr;
  const float* prev_prob = nullptr;
  const std::uint8_t* has_prev = nullptr;
};

// Keeps, per block, its contribution to each coarse cell, so that a block update replaces its
// old contribution exactly and writes the new per-cell sums into the InfoGrid. A cell's sum is
// re-added from the contributions of the (at most 8) blocks overlapping it, in block-index
// order, rather than kept as a running double: a running sum drifts under add/subtract
// ((a + b) - b != a in floating point), the re-added one equals what a fresh layer computes.
class SemanticInfoLayer {
 public:
  explicit SemanticInfoLayer(InfoGrid* grid);  // grid outlives the layer

  void setBlock(const SemanticBlockView& block);
  void removeBlock(const BlockIndex& index);
  void clear();  // every block gone (the grid's semantic values to 0)

  double totalNats() const;  // sum of I_semantic over every voxel
  std::size_t numVoxels() const { return num_voxels_; }

 private:
  struct Contribution {
    std::vector<std::pair<CellIndex, double>> cells;  // sorted by cell index
    std::size_t voxels = 0;
    std::int64_t total_quanta = 0;  // sum over the block's voxels, 2^-32 nats
  };
  // Sum over the blocks overlapping c of their contribution to c, written to the grid as float.
  void writeCell(const CellIndex& c);
  InfoGrid* grid_;
  int block_size_voxels_ = kDefaultBlockSizeVoxels;  // of the blocks seen so far
  std::unordered_map<BlockIndex, Contribution, IndexHash> blocks_;
  std::int64_t total_quanta_ = 0;  // fixed point: the total is independent of update order
  std::size_t num_voxels_ = 0;
};

}  // namespace asu::planner
