#include "asu_fusion/tsdf_volume.h"

#include <algorithm>
#include <cassert>
#include <cstring>

namespace asu::fusion {

TsdfBlock::TsdfBlock(const BlockIndex& block_index, int block_size)
    : index(block_index),
      block_size_voxels(block_size),
      tsdf_m(static_cast<std::size_t>(block_size * block_size * block_size), 0.0f),
      weight(tsdf_m.size(), 0.0f),
      rgb(3 * tsdf_m.size(), 0) {}

Voxel TsdfBlock::voxel(int i) const {
  Voxel v;
  v.tsdf_m = tsdf_m[i];
  v.weight = weight[i];
  v.rgb = {rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]};
  return v;
}

void TsdfBlock::setVoxel(int i, const Voxel& v) {
  tsdf_m[i] = v.tsdf_m;
  weight[i] = v.weight;
  for (int c = 0; c < 3; ++c) rgb[3 * i + c] = v.rgb[c];
}

bool TsdfBlock::operator==(const TsdfBlock& other) const {
  // Bitwise, so that a save/load round trip is checked exactly (and NaN payloads would count).
  auto same_floats = [](const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
  };
  return index == other.index && block_size_voxels == other.block_size_voxels &&
         same_floats(tsdf_m, other.tsdf_m) && same_floats(weight, other.weight) && rgb == other.rgb;
}

TsdfVolume::TsdfVolume(const TsdfConfig& config) : config_(config) {
  assert(config_.validate().ok());
}

TsdfBlock* TsdfVolume::findBlock(const BlockIndex& index) {
  auto it = blocks_.find(index);
  return it == blocks_.end() ? nullptr : it->second.get();
}

const TsdfBlock* TsdfVolume::findBlock(const BlockIndex& index) const {
  auto it = blocks_.find(index);
  return it == blocks_.end() ? nullptr : it->second.get();
}

TsdfBlock* TsdfVolume::allocateBlock(const BlockIndex& index, bool* created) {
  if (created) *created = false;
  auto it = blocks_.find(index);
  if (it != blocks_.end()) return it->second.get();
  if (atBlockLimit()) return nullptr;
  auto block = std::make_unique<TsdfBlock>(index, config_.block_size_voxels);
  TsdfBlock* raw = block.get();
  blocks_.emplace(index, std::move(block));
  if (created) *created = true;
  return raw;
}

bool TsdfVolume::removeBlock(const BlockIndex& index) { return blocks_.erase(index) > 0; }

std::vector<BlockIndex> TsdfVolume::blockIndices() const {
  std::vector<BlockIndex> indices;
  indices.reserve(blocks_.size());
  for (const auto& entry : blocks_) indices.push_back(entry.first);
  std::sort(indices.begin(), indices.end(), BlockIndexLess());
  return indices;
}

void TsdfVolume::locate(const VoxelIndex& index, BlockIndex* block, int* linear_index) const {
  const int s = config_.block_size_voxels;
  *block = BlockIndexOf(index, s);
  const VoxelIndex local = index - *block * s;
  *linear_index = local.x() + s * (local.y() + s * local.z());
}

bool TsdfVolume::voxel(const VoxelIndex& index, Voxel* v) const {
  BlockIndex block_index;
  int linear = 0;
  locate(index, &block_index, &linear);
  const TsdfBlock* block = findBlock(block_index);
  if (!block) {
    *v = Voxel();
    return false;
  }
  *v = block->voxel(linear);
  return true;
}

bool TsdfVolume::operator==(const TsdfVolume& other) const {
  if (config_.voxel_size_m != other.config_.voxel_size_m ||
      config_.block_size_voxels != other.config_.block_size_voxels ||
      blocks_.size() != other.blocks_.size()) {
    return false;
  }
  for (const auto& entry : blocks_) {
    const TsdfBlock* theirs = other.findBlock(entry.first);
    if (!theirs || !(*theirs == *entry.second)) return false;
  }
  return true;
}

void TsdfVolume::swap(TsdfVolume& other) {
  std::swap(config_, other.config_);
  blocks_.swap(other.blocks_);
}

}  // namespace asu::fusion
