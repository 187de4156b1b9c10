// Message conversions of the semantic node (no roscore needed).
#include "asu_semantic/ros/semantic_msg_conversions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace asu::semantic {
namespace {

// A block whose voxel i has most of its mass on class labels[i]; voxel 0 has a previous one.
SemanticBlock MakeBlock(const BlockIndex& index, const std::vector<std::uint16_t>& voxels,
                        const std::vector<ClassId>& labels) {
  SemanticBlock b;
  b.index = index;
  b.voxels = voxels;
  const std::size_t n = voxels.size();
  b.prob.assign(n * kNumClasses, 0.2f / (kNumClasses - 1));
  b.prev_prob.assign(n * kNumClasses, 0.0f);
  b.has_prev.assign(n, 0);
  b.label = labels;
  for (std::size_t i = 0; i < n; ++i) {
    b.prob[i * kNumClasses + labels[i]] = 0.8f;
    double h = 0.0;
    for (int k = 0; k < kNumClasses; ++k) h -= b.probOf(i)[k] * std::log(b.probOf(i)[k]);
    b.entropy_nats += h;
  }
  if (n > 0) {
    b.has_prev[0] = 1;
    for (int k = 0; k < kNumClasses; ++k) b.prev_prob[k] = 1.0f / kNumClasses;
  }
  return b;
}

TEST(SemanticMsgConversions, BlockRoundTrip) {
  const SemanticBlock block = MakeBlock(BlockIndex(3, -2, 1), {0, 9, 511}, {2, 1, 16});
  asu_msgs::SemanticBlock msg;
  ToSemanticBlockMsg(block, &msg);
  EXPECT_EQ(msg.index[0], 3);
  EXPECT_EQ(msg.index[1], -2);
  EXPECT_EQ(msg.index[2], 1);
  ASSERT_EQ(msg.labels.size(), 3u);
  EXPECT_EQ(msg.labels[2], 16);
  ASSERT_EQ(msg.confidence.size(), 3u);
  EXPECT_FLOAT_EQ(msg.confidence[1], 0.8f);
  EXPECT_EQ(msg.prob.size(), 3u * kNumClasses);
  EXPECT_EQ(msg.prev_prob.size(), 3u * kNumClasses);
  EXPECT_EQ(msg.has_prev, (std::vector<std::uint8_t>{1, 0, 0}));

  SemanticBlock back;
  ASSERT_TRUE(FromSemanticBlockMsg(msg, kNumClasses, &back).ok());
  EXPECT_EQ(back.index, block.index);
  EXPECT_EQ(back.voxels, block.voxels);
  EXPECT_EQ(back.label, block.label);
  EXPECT_EQ(back.prob, block.prob);
  EXPECT_EQ(back.prev_prob, block.prev_prob);
  EXPECT_EQ(back.has_prev, block.has_prev);
  EXPECT_NEAR(back.entropy_nats, block.entropy_nats, 1e-4);
}

TEST(SemanticMsgConversions, InconsistentBlocksAreErrorsNamingTheField) {
  asu_msgs::SemanticBlock good;
  ToSemanticBlockMsg(MakeBlock(BlockIndex(0, 0, 0), {4, 5}, {1, 2}), &good);
  SemanticBlock out = MakeBlock(BlockIndex(7, 7, 7), {1}, {3});
  auto expect_error = [&](const asu_msgs::SemanticBlock& m, const std::string& word, int k) {
    const Status s = FromSemanticBlockMsg(m, k, &out);
    ASSERT_FALSE(s.ok()) << word;
    EXPECT_NE(s.message().find(word), std::string::npos) << s.message();
    EXPECT_EQ(out.index, BlockIndex(7, 7, 7));  // untouched
  };
  expect_error(good, "num_classes", kNumClasses - 1);
  asu_msgs::SemanticBlock m = good;
  m.prob.pop_back();
  expect_error(m, "prob", kNumClasses);
  m = good;
  m.prev_prob.push_back(0.0f);
  expect_error(m, "prev_prob", kNumClasses);
  m = good;
  m.labels.push_back(1);
  expect_error(m, "labels", kNumClasses);
  m = good;
  m.confidence.clear();
  expect_error(m, "confidence", kNumClasses);
  m = good;
  m.has_prev.push_back(0);
  expect_error(m, "has_prev", kNumClasses);
  m = good;
  m.voxels = {5, 4};
  expect_error(m, "ascending", kNumClasses);
  m = good;
  m.voxels = {4, 512};
  expect_error(m, "voxels", kNumClasses);
  m = good;
  m.labels[1] = kNumClasses;
  expect_error(m, "labels[1]", kNumClasses);
}

TEST(SemanticMsgConversions, UpdateListsRecomputedAndRemovedBlocks) {
  SemanticBlockStore store;
  store[BlockIndex(0, 0, 0)] = MakeBlock(BlockIndex(0, 0, 0), {1, 2}, {2, 2});
  store[BlockIndex(-1, 0, 2)] = MakeBlock(BlockIndex(-1, 0, 2), {3}, {1});
  std_msgs::Header header;
  header.frame_id = "map";
  header.stamp = ros::Time(12.5);
  asu_msgs::SemanticBlocks msg;
  ToSemanticBlocksMsg(store, {BlockIndex(-1, 0, 2), BlockIndex(4, 5, -6)}, false, 0.05, 7, header,
                      &msg);
  EXPECT_EQ(msg.header.frame_id, "map");
  EXPECT_EQ(msg.header.stamp, ros::Time(12.5));
  EXPECT_DOUBLE_EQ(msg.voxel_size_m, 0.05);
  EXPECT_EQ(msg.block_size_voxels, 8);
  EXPECT_EQ(msg.num_classes, kNumClasses);
  EXPECT_EQ(msg.update_count, 7u);
  EXPECT_FALSE(msg.full_map);
  ASSERT_EQ(msg.blocks.size(), 1u);
  EXPECT_EQ(msg.blocks[0].index[0], -1);
  EXPECT_EQ(msg.blocks[0].index[2], 2);
  EXPECT_EQ(msg.removed_blocks, (std::vector<std::int32_t>{4, 5, -6}));

  ToSemanticBlocksMsg(store, AllBlockIndices(store), true, 0.05, 8, header, &msg);
  EXPECT_TRUE(msg.full_map);
  EXPECT_TRUE(msg.removed_blocks.empty());
  ASSERT_EQ(msg.blocks.size(), 2u);
  EXPECT_EQ(msg.blocks[0].index[0], -1);  // sorted
  EXPECT_EQ(msg.blocks[1].index[0], 0);
}

TEST(SemanticMsgConversions, GlobalVoxelIndexWithNegativeBlocks) {
  EXPECT_EQ(GlobalVoxelIndex(BlockIndex(0, 0, 0), 0), VoxelIndex(0, 0, 0));
  EXPECT_EQ(GlobalVoxelIndex(BlockIndex(0, 0, 0), 1 + 8 * (2 + 8 * 3)), VoxelIndex(1, 2, 3));
  EXPECT_EQ(GlobalVoxelIndex(BlockIndex(-1, 2, -3), 7 + 8 * (0 + 8 * 7)), VoxelIndex(-1, 16, -17));
}

struct CloudPoint {
  float x, y, z, rgb;
  std::uint32_t label;
  float confidence;
};

TEST(SemanticMsgConversions, CloudHoldsVoxelCentresClassColoursLabelsAndConfidence) {
  SemanticBlockStore store;
  store[BlockIndex(1, -1, 0)] = MakeBlock(BlockIndex(1, -1, 0), {0, 9}, {2, 6});
  store[BlockIndex(0, 0, 0)] = MakeBlock(BlockIndex(0, 0, 0), {511}, {1});
  std_msgs::Header header;
  header.frame_id = "map";
  sensor_msgs::PointCloud2 cloud;
  ToSemanticCloudMsg(store, 0.05, header, &cloud);
  EXPECT_EQ(cloud.header.frame_id, "map");
  ASSERT_EQ(cloud.fields.size(), 6u);
  const char* names[6] = {"x", "y", "z", "rgb", "label", "confidence"};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(cloud.fields[i].name, names[i]);
    EXPECT_EQ(cloud.fields[i].offset, 4u * i);
    EXPECT_EQ(cloud.fields[i].count, 1u);
  }
  EXPECT_EQ(cloud.fields[4].datatype, sensor_msgs::PointField::UINT32);
  EXPECT_EQ(cloud.fields[5].datatype, sensor_msgs::PointField::FLOAT32);
  ASSERT_EQ(cloud.width * cloud.height, 3u);
  EXPECT_EQ(cloud.point_step, sizeof(CloudPoint));
  EXPECT_EQ(cloud.row_step, 3u * cloud.point_step);
  ASSERT_EQ(cloud.data.size(), 3u * sizeof(CloudPoint));
  CloudPoint p[3];
  std::memcpy(p, cloud.data.data(), sizeof(p));
  // Block order: (0,0,0) before (1,-1,0).
  EXPECT_FLOAT_EQ(p[0].x, 7.5f * 0.05f);
  EXPECT_FLOAT_EQ(p[0].z, 7.5f * 0.05f);
  EXPECT_EQ(p[0].label, 1u);
  EXPECT_FLOAT_EQ(p[1].x, 8.5f * 0.05f);
  EXPECT_FLOAT_EQ(p[1].y, -7.5f * 0.05f);
  EXPECT_FLOAT_EQ(p[1].z, 0.5f * 0.05f);
  EXPECT_EQ(p[1].label, 2u);
  EXPECT_FLOAT_EQ(p[2].x, 9.5f * 0.05f);
  EXPECT_FLOAT_EQ(p[2].y, -6.5f * 0.05f);
  EXPECT_EQ(p[2].label, 6u);
  EXPECT_FLOAT_EQ(p[2].confidence, 0.8f);
  std::uint32_t bits;
  std::memcpy(&bits, &p[1].rgb, 4);
  const auto& floor_rgb = ClassInfoOf(2).rgb;
  EXPECT_EQ(bits, (std::uint32_t{floor_rgb[0]} << 16) | (std::uint32_t{floor_rgb[1]} << 8) |
                      floor_rgb[2]);
}

TEST(SemanticMsgConversions, VoxelsPerClassCountsArgmaxLabels) {
  SemanticBlockStore store;
  store[BlockIndex(0, 0, 0)] = MakeBlock(BlockIndex(0, 0, 0), {1, 2, 3}, {2, 2, 5});
  store[BlockIndex(0, 1, 0)] = MakeBlock(BlockIndex(0, 1, 0), {1}, {5});
  const auto counts = VoxelsPerClass(store);
  EXPECT_EQ(counts[2], 2u);
  EXPECT_EQ(counts[5], 2u);
  EXPECT_EQ(counts[0], 0u);
}

}  // namespace
}  // namespace asu::semantic
