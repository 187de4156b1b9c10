#include "asu_semantic/ros/semantic_msg_conversions.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "asu_semantic/semantic_input.h"

namespace asu::semantic {
namespace {

constexpr bool kHostBigEndian = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;

double EntropyNats(const float* p) {
  double h = 0.0;
  for (int k = 0; k < kNumClasses; ++k)
    if (p[k] > 0.0f) h -= static_cast<double>(p[k]) * std::log(static_cast<double>(p[k]));
  return h;
}

std::string SizeError(const char* field, std::size_t got, std::size_t expected) {
  return std::string("SemanticBlock.") + field + " holds " + std::to_string(got) +
         " values, expected " + std::to_string(expected);
}

sensor_msgs::PointField Field(const char* name, std::uint32_t offset, std::uint8_t datatype) {
  sensor_msgs::PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = datatype;
  f.count = 1;
  return f;
}

}  // namespace

void ToSemanticBlockMsg(const SemanticBlock& block, asu_msgs::SemanticBlock* msg) {
  const std::size_t n = block.numVoxels();
  msg->index = {block.index.x(), block.index.y(), block.index.z()};
  msg->voxels = block.voxels;
  msg->labels.resize(n);
  msg->confidence.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    msg->labels[i] = static_cast<std::uint8_t>(block.label[i]);
    msg->confidence[i] = block.probOf(i)[block.label[i]];
  }
  msg->prob = block.prob;
  msg->prev_prob = block.prev_prob;
  msg->has_prev = block.has_prev;
}

Status FromSemanticBlockMsg(const asu_msgs::SemanticBlock& msg, int num_classes,
                            SemanticBlock* block) {
  if (num_classes != kNumClasses) {
    return Status::Error("SemanticBlocks.num_classes is " + std::to_string(num_classes) +
                         ", the class catalog has " + std::to_string(kNumClasses));
  }
  const std::size_t n = msg.voxels.size();
  const std::size_t nk = n * kNumClasses;
  if (msg.labels.size() != n) return Status::Error(SizeError("labels", msg.labels.size(), n));
  if (msg.confidence.size() != n)
    return Status::Error(SizeError("confidence", msg.confidence.size(), n));
  if (msg.has_prev.size() != n) return Status::Error(SizeError("has_prev", msg.has_prev.size(), n));
  if (msg.prob.size() != nk) return Status::Error(SizeError("prob", msg.prob.size(), nk));
  if (msg.prev_prob.size() != nk)
    return Status::Error(SizeError("prev_prob", msg.prev_prob.size(), nk));
  for (std::size_t i = 0; i < n; ++i) {
    if (msg.voxels[i] >= kBlockVoxels || (i > 0 && msg.voxels[i] <= msg.voxels[i - 1])) {
      return Status::Error("SemanticBlock.voxels must be ascending and below " +
                           std::to_string(kBlockVoxels) + " (entry " + std::to_string(i) + " is " +
                           std::to_string(msg.voxels[i]) + ")");
    }
    if (msg.labels[i] >= kNumClasses) {
      return Status::Error("SemanticBlock.labels[" + std::to_string(i) + "] is " +
                           std::to_string(msg.labels[i]) + ", not a class id");
    }
  }
  SemanticBlock b;
  b.index = BlockIndex(msg.index[0], msg.index[1], msg.index[2]);
  b.voxels = msg.voxels;
  b.prob = msg.prob;
  b.prev_prob = msg.prev_prob;
  b.has_prev = msg.has_prev;
  b.label.assign(msg.labels.begin(), msg.labels.end());
  for (std::size_t i = 0; i < n; ++i) b.entropy_nats += EntropyNats(b.probOf(i));
  *block = std::move(b);
  return Status::Ok();
}

std::vector<BlockIndex> AllBlockIndices(const SemanticBlockStore& blocks) {
  std::vector<BlockIndex> out;
  out.reserve(blocks.size());
  for (const auto& kv : blocks) out.push_back(kv.first);
  std::sort(out.begin(), out.end(), fusion::BlockIndexLess());
  return out;
}

void ToSemanticBlocksMsg(const SemanticBlockStore& blocks, const std::vector<BlockIndex>& changed,
                         bool full_map, double voxel_size_m, std::uint64_t update_count,
                         const std_msgs::Header& header, asu_msgs::SemanticBlocks* msg) {
  msg->header = header;
  msg->voxel_size_m = voxel_size_m;
  msg->block_size_voxels = kBlockSizeVoxels;
  msg->num_classes = kNumClasses;
  msg->update_count = update_count;
  msg->full_map = full_map;
  msg->removed_blocks.clear();
  msg->blocks.clear();
  msg->blocks.reserve(changed.size());
  for (const BlockIndex& index : changed) {
    const auto it = blocks.find(index);
    if (it == blocks.end()) {
      if (!full_map)
        msg->removed_blocks.insert(msg->removed_blocks.end(), {index.x(), index.y(), index.z()});
      continue;
    }
    msg->blocks.emplace_back();
    ToSemanticBlockMsg(it->second, &msg->blocks.back());
  }
}

VoxelIndex GlobalVoxelIndex(const BlockIndex& block, int linear) {
  constexpr int s = kBlockSizeVoxels;
  return block * s + VoxelIndex(linear % s, (linear / s) % s, linear / (s * s));
}

float PackRgb(const std::array<std::uint8_t, 3>& rgb) {
  const std::uint32_t bits = (static_cast<std::uint32_t>(rgb[0]) << 16) |
                             (static_cast<std::uint32_t>(rgb[1]) << 8) | rgb[2];
  float f;
  std::memcpy(&f, &bits, sizeof(f));
  return f;
}

void ToSemanticCloudMsg(const SemanticBlockStore& blocks, double voxel_size_m,
                        const std_msgs::Header& header, sensor_msgs::PointCloud2* msg) {
  using sensor_msgs::PointField;
  constexpr std::uint32_t kPointStep = 24;
  std::size_t n = 0;
  for (const auto& kv : blocks) n += kv.second.numVoxels();
  msg->header = header;
  msg->height = 1;
  msg->width = static_cast<std::uint32_t>(n);
  msg->fields = {
      Field("x", 0, PointField::FLOAT32),     Field("y", 4, PointField::FLOAT32),
      Field("z", 8, PointField::FLOAT32),     Field("rgb", 12, PointField::FLOAT32),
      Field("label", 16, PointField::UINT32), Field("confidence", 20, PointField::FLOAT32)};
  msg->is_bigendian = kHostBigEndian;
  msg->point_step = kPointStep;
  msg->row_step = kPointStep * msg->width;
  msg->is_dense = true;
  msg->data.resize(static_cast<std::size_t>(kPointStep) * n);
  std::uint8_t* out = msg->data.data();
  for (const BlockIndex& index : AllBlockIndices(blocks)) {
    const SemanticBlock& b = blocks.at(index);
    for (std::size_t i = 0; i < b.numVoxels(); ++i, out += kPointStep) {
      const Eigen::Vector3f c =
          VoxelCenter(GlobalVoxelIndex(index, b.voxels[i]), voxel_size_m).cast<float>();
      const ClassId label = b.label[i];
      const float rgb = PackRgb(ClassInfoOf(label).rgb);
      const std::uint32_t label32 = label;
      const float confidence = b.probOf(i)[label];
      std::memcpy(out, c.data(), 12);
      std::memcpy(out + 12, &rgb, 4);
      std::memcpy(out + 16, &label32, 4);
      std::memcpy(out + 20, &confidence, 4);
    }
  }
}

std::array<std::uint32_t, kNumClasses> VoxelsPerClass(const SemanticBlockStore& blocks) {
  std::array<std::uint32_t, kNumClasses> counts{};
  for (const auto& kv : blocks)
    for (const ClassId label : kv.second.label)
      if (label < kNumClasses) ++counts[label];
  return counts;
}

}  // namespace asu::semantic
