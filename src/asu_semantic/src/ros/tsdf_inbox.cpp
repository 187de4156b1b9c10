#include "asu_semantic/ros/tsdf_inbox.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "asu_semantic/semantic_input.h"

namespace asu::semantic {

Status TsdfGeometryFromMsg(const asu_msgs::TsdfBlocks& msg, fusion::TsdfConfig* geometry) {
  fusion::TsdfConfig c;
  c.voxel_size_m = msg.voxel_size_m;
  c.block_size_voxels = msg.block_size_voxels;
  c.truncation_distance_m = msg.truncation_distance_m;
  c.max_blocks = std::numeric_limits<std::size_t>::max();
  if (Status s = c.validate(); !s.ok())
    return Status::Error("TsdfBlocks with " + DescribeGeometry(c) + ": " + s.message());
  if (!VolumeMatchesNetwork(c)) {
    return Status::Error("TsdfBlocks with " + DescribeGeometry(c) + ": the network labels " +
                         std::to_string(kBlockSizeVoxels) + "^3 blocks");
  }
  *geometry = c;
  return Status::Ok();
}

bool SameGeometry(const fusion::TsdfConfig& a, const fusion::TsdfConfig& b) {
  return a.voxel_size_m == b.voxel_size_m && a.block_size_voxels == b.block_size_voxels &&
         a.truncation_distance_m == b.truncation_distance_m;
}

std::string DescribeGeometry(const fusion::TsdfConfig& g) {
  char text[128];
  std::snprintf(text, sizeof(text), "voxel %g m, %d^3 blocks, truncation %g m", g.voxel_size_m,
                g.block_size_voxels, g.truncation_distance_m);
  return text;
}

Status TsdfBlockFromMsg(const asu_msgs::TsdfBlock& msg, int block_size_voxels,
                        fusion::TsdfBlock* block) {
  const std::string name = "TsdfBlock (" + std::to_string(msg.index[0]) + ", " +
                           std::to_string(msg.index[1]) + ", " + std::to_string(msg.index[2]) + ")";
  for (int k = 0; k < 3; ++k) {
    if (std::abs(static_cast<long>(msg.index[k])) > kMaxAbsBlockIndex)
      return Status::Error(name + ": index beyond +-" + std::to_string(kMaxAbsBlockIndex));
  }
  const std::size_t n =
      static_cast<std::size_t>(block_size_voxels) * block_size_voxels * block_size_voxels;
  if (msg.tsdf_m.size() != n || msg.weight.size() != n || msg.rgb.size() != 3 * n) {
    return Status::Error(name + ": tsdf_m/weight/rgb hold " + std::to_string(msg.tsdf_m.size()) +
                         "/" + std::to_string(msg.weight.size()) + "/" +
                         std::to_string(msg.rgb.size()) + " values, expected " + std::to_string(n) +
                         "/" + std::to_string(n) + "/" + std::to_string(3 * n));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(msg.tsdf_m[i]) || !std::isfinite(msg.weight[i])) {
      return Status::Error(name + ": non-finite value at voxel " + std::to_string(i) + " (tsdf_m " +
                           std::to_string(msg.tsdf_m[i]) + ", weight " +
                           std::to_string(msg.weight[i]) + ")");
    }
  }
  fusion::TsdfBlock b(BlockIndex(msg.index[0], msg.index[1], msg.index[2]), block_size_voxels);
  b.tsdf_m = msg.tsdf_m;
  b.weight = msg.weight;
  b.rgb = msg.rgb;
  *block = std::move(b);
  return Status::Ok();
}

Status TsdfInbox::add(const asu_msgs::TsdfBlocks& msg, ros::WallTime arrival,
                      std::string* block_error) {
  ++counts_.messages;
  if (block_error) block_error->clear();
  fusion::TsdfConfig geometry;
  Status s = TsdfGeometryFromMsg(msg, &geometry);
  if (s.ok() && has_geometry_ && !msg.full_volume && !SameGeometry(geometry, geometry_)) {
    s = Status::Error("TsdfBlocks with " + DescribeGeometry(geometry) +
                      " differ from the volume so far (" + DescribeGeometry(geometry_) +
                      "); only a full_volume message may change the geometry");
  }
  if (!s.ok()) {
    ++counts_.rejected_messages;
    return s;
  }
  if (msg.full_volume || !has_geometry_) {
    // Everything staged before describes a volume that is being replaced.
    batch_.blocks.clear();
    batch_.reset = true;
  }
  has_geometry_ = true;
  geometry_ = geometry;
  batch_.geometry = geometry;
  for (const asu_msgs::TsdfBlock& b : msg.blocks) {
    fusion::TsdfBlock block(BlockIndex::Zero(), geometry.block_size_voxels);
    if (Status bs = TsdfBlockFromMsg(b, geometry.block_size_voxels, &block); !bs.ok()) {
      ++counts_.rejected_blocks;
      if (block_error && block_error->empty()) *block_error = bs.message();
      continue;
    }
    const BlockIndex index = block.index;
    batch_.blocks.insert_or_assign(index, std::move(block));
  }
  if (batch_.messages == 0) batch_.oldest_arrival = arrival;
  ++batch_.messages;
  batch_.newest_integration_count = msg.integration_count;
  batch_.newest_stamp = msg.header.stamp;
  return Status::Ok();
}

TsdfBatch TsdfInbox::take() {
  TsdfBatch out = std::move(batch_);
  batch_ = TsdfBatch();
  return out;
}

bool ApplyTsdfBatch(TsdfBatch batch, std::unique_ptr<fusion::TsdfVolume>* mirror, SemanticMap* map,
                    bool* geometry_changed) {
  if (geometry_changed) *geometry_changed = false;
  if (batch.empty()) return false;
  const bool reset = batch.reset || !*mirror;
  if (reset) {
    if (geometry_changed)
      *geometry_changed = !*mirror || !SameGeometry((*mirror)->config(), batch.geometry);
    *mirror = std::make_unique<fusion::TsdfVolume>(batch.geometry);
    map->clear();
  }
  std::vector<BlockIndex> changed;
  changed.reserve(batch.blocks.size());
  for (auto& kv : batch.blocks) {
    fusion::TsdfBlock* dst = (*mirror)->allocateBlock(kv.first);
    if (!dst) continue;  // unreachable: the mirror's max_blocks is unbounded
    *dst = std::move(kv.second);
    changed.push_back(kv.first);
  }
  if (reset) {
    map->markAll(**mirror);
  } else {
    map->markChanged(**mirror, changed);
  }
  return reset;
}

}  // namespace asu::semantic
