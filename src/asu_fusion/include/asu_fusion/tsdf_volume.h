// A sparse TSDF volume: blocks of block_size^3 voxels allocated on demand and found through a hash
// of their block index. Voxel data is stored per block as separate arrays (tsdf, weight, rgb) so
// that the integrator's inner loop runs over contiguous floats; the voxel order inside a block is
// x fastest, then y, then z (linear index x + s*(y + s*z)), the same as asu_msgs/TsdfBlock.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "asu_core/voxel_grid.h"
#include "asu_fusion/tsdf_config.h"

namespace asu::fusion {

// One voxel, as read through TsdfVolume::voxel() (the block stores the fields in arrays).
struct Voxel {
  float tsdf_m = 0.0f;  // signed distance to the surface, + in front (free), - behind
  float weight = 0.0f;  // 0 = never observed
  std::array<std::uint8_t, 3> rgb{{0, 0, 0}};
};

struct TsdfBlock {
  TsdfBlock(const BlockIndex& block_index, int block_size_voxels);

  Voxel voxel(int linear_index) const;
  void setVoxel(int linear_index, const Voxel& v);
  bool operator==(const TsdfBlock& other) const;  // bitwise equal data and index

  BlockIndex index;
  int block_size_voxels;
  std::vector<float> tsdf_m;      // block_size^3
  std::vector<float> weight;      // block_size^3, 0 = unobserved
  std::vector<std::uint8_t> rgb;  // 3 * block_size^3, R G B per voxel
};

// Lexicographic order on (x, y, z): the order in which changed blocks are reported.
struct BlockIndexLess {
  bool operator()(const BlockIndex& a, const BlockIndex& b) const {
    if (a.x() != b.x()) return a.x() < b.x();
    if (a.y() != b.y()) return a.y() < b.y();
    return a.z() < b.z();
  }
};

class TsdfVolume {
 public:
  // The config must pass validate() (checked by the caller; asserted here).
  explicit TsdfVolume(const TsdfConfig& config);

  const TsdfConfig& config() const { return config_; }
  std::size_t numBlocks() const { return blocks_.size(); }
  bool atBlockLimit() const { return blocks_.size() >= config_.max_blocks; }

  TsdfBlock* findBlock(const BlockIndex& index);
  const TsdfBlock* findBlock(const BlockIndex& index) const;
  // Returns the block, allocating an unobserved one when absent; nullptr when absent and the
  // volume holds max_blocks blocks already. *created tells whether it was allocated now.
  TsdfBlock* allocateBlock(const BlockIndex& index, bool* created = nullptr);
  bool removeBlock(const BlockIndex& index);
  void clear() { blocks_.clear(); }

  // Every allocated block index, sorted by BlockIndexLess.
  std::vector<BlockIndex> blockIndices() const;

  // The voxel at a global voxel index; false (and an unobserved voxel) when its block is absent.
  bool voxel(const VoxelIndex& index, Voxel* v) const;
  // Block index and linear index inside the block of a global voxel index.
  void locate(const VoxelIndex& index, BlockIndex* block, int* linear_index) const;

  // Same config geometry and bitwise-equal blocks.
  bool operator==(const TsdfVolume& other) const;

  // Exchanges contents (used to replace a volume only once a load has fully succeeded).
  void swap(TsdfVolume& other);

  using BlockMap = std::unordered_map<BlockIndex, std::unique_ptr<TsdfBlock>, IndexHash>;
  const BlockMap& blocks() const { return blocks_; }

 private:
  TsdfConfig config_;
  BlockMap blocks_;
};

}  // namespace asu::fusion
