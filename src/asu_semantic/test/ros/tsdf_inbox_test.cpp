// The TSDF input of the semantic node: checks, collection between updates, the mirror.
#include "asu_semantic/ros/tsdf_inbox.h"

#include <gtest/gtest.h>

#include <cmath>

namespace asu::semantic {
namespace {

asu_msgs::TsdfBlock BlockMsg(int x, int y, int z, float tsdf_m, int s = 8) {
  asu_msgs::TsdfBlock b;
  b.index = {x, y, z};
  b.tsdf_m.assign(s * s * s, tsdf_m);
  b.weight.assign(s * s * s, 1.0f);
  b.rgb.assign(3 * s * s * s, 100);
  return b;
}

asu_msgs::TsdfBlocks BlocksMsg(std::vector<asu_msgs::TsdfBlock> blocks, bool full_volume = false,
                               double voxel_size_m = 0.05, int block_size = 8) {
  asu_msgs::TsdfBlocks m;
  m.header.frame_id = "map";
  m.voxel_size_m = voxel_size_m;
  m.block_size_voxels = static_cast<std::uint16_t>(block_size);
  m.truncation_distance_m = 3 * voxel_size_m;
  m.full_volume = full_volume;
  m.blocks = std::move(blocks);
  return m;
}

bool Contains(const Status& s, const std::string& word) {
  return s.message().find(word) != std::string::npos;
}

TEST(TsdfInbox, GeometryFromMessage) {
  fusion::TsdfConfig g;
  ASSERT_TRUE(TsdfGeometryFromMsg(BlocksMsg({}), &g).ok());
  EXPECT_DOUBLE_EQ(g.voxel_size_m, 0.05);
  EXPECT_EQ(g.block_size_voxels, 8);
  EXPECT_DOUBLE_EQ(g.truncation_distance_m, 0.15);
  const Status wrong_block = TsdfGeometryFromMsg(BlocksMsg({}, false, 0.05, 16), &g);
  ASSERT_FALSE(wrong_block.ok());
  EXPECT_TRUE(Contains(wrong_block, "16^3")) << wrong_block.message();
  EXPECT_TRUE(Contains(wrong_block, "8^3")) << wrong_block.message();
  const Status zero_voxel = TsdfGeometryFromMsg(BlocksMsg({}, false, 0.0), &g);
  ASSERT_FALSE(zero_voxel.ok());
  EXPECT_TRUE(Contains(zero_voxel, "voxel_size_m")) << zero_voxel.message();
  EXPECT_EQ(g.block_size_voxels, 8);  // untouched by the failures
}

TEST(TsdfInbox, BadBlocksAreErrorsNamingTheBlock) {
  fusion::TsdfBlock block(BlockIndex(9, 9, 9), 8);
  asu_msgs::TsdfBlock m = BlockMsg(1, 2, 3, 0.01f);
  ASSERT_TRUE(TsdfBlockFromMsg(m, 8, &block).ok());
  EXPECT_EQ(block.index, BlockIndex(1, 2, 3));
  EXPECT_FLOAT_EQ(block.tsdf_m[5], 0.01f);

  m.weight.pop_back();
  Status s = TsdfBlockFromMsg(m, 8, &block);
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(Contains(s, "(1, 2, 3)")) << s.message();
  EXPECT_TRUE(Contains(s, "512/511/1536")) << s.message();
  m = BlockMsg(1, 2, 3, 0.01f);
  m.rgb.pop_back();
  EXPECT_FALSE(TsdfBlockFromMsg(m, 8, &block).ok());
  m = BlockMsg(1, 2, 3, 0.01f);
  m.tsdf_m[17] = NAN;
  s = TsdfBlockFromMsg(m, 8, &block);
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(Contains(s, "non-finite value at voxel 17")) << s.message();
  m = BlockMsg(1, 2, 3, 0.01f);
  m.weight[3] = INFINITY;
  EXPECT_FALSE(TsdfBlockFromMsg(m, 8, &block).ok());
  m = BlockMsg(0, kMaxAbsBlockIndex + 1, 0, 0.01f);
  s = TsdfBlockFromMsg(m, 8, &block);
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(Contains(s, "index beyond")) << s.message();
  EXPECT_EQ(block.index, BlockIndex(1, 2, 3));  // untouched by the failures
}

TEST(TsdfInbox, CollectsTheNewestVersionOfEachBlock) {
  TsdfInbox inbox;
  EXPECT_TRUE(inbox.empty());
  asu_msgs::TsdfBlocks first = BlocksMsg({BlockMsg(0, 0, 0, 0.01f), BlockMsg(1, 0, 0, 0.02f)});
  first.integration_count = 4;
  first.header.stamp = ros::Time(1.0);
  ASSERT_TRUE(inbox.add(first, ros::WallTime(100.0)).ok());
  asu_msgs::TsdfBlocks second = BlocksMsg({BlockMsg(1, 0, 0, 0.03f), BlockMsg(0, 2, 0, 0.04f)});
  second.integration_count = 6;  // a gap: frame 5 was not sent; it is only counted
  second.header.stamp = ros::Time(2.0);
  ASSERT_TRUE(inbox.add(second, ros::WallTime(101.0)).ok());
  EXPECT_FALSE(inbox.empty());

  TsdfBatch batch = inbox.take();
  EXPECT_TRUE(inbox.empty());
  EXPECT_TRUE(batch.reset);  // the first message ever defines the volume
  EXPECT_EQ(batch.messages, 2u);
  EXPECT_EQ(batch.newest_integration_count, 6u);
  EXPECT_EQ(batch.newest_stamp, ros::Time(2.0));
  EXPECT_EQ(batch.oldest_arrival, ros::WallTime(100.0));
  ASSERT_EQ(batch.blocks.size(), 3u);
  EXPECT_FLOAT_EQ(batch.blocks.at(BlockIndex(1, 0, 0)).tsdf_m[0], 0.03f);

  ASSERT_TRUE(inbox.add(BlocksMsg({BlockMsg(5, 5, 5, 0.0f)}), ros::WallTime(102.0)).ok());
  batch = inbox.take();
  EXPECT_FALSE(batch.reset);
  EXPECT_EQ(batch.blocks.size(), 1u);
  EXPECT_EQ(inbox.counts().messages, 3u);
  EXPECT_EQ(inbox.counts().rejected_messages, 0u);
}

TEST(TsdfInbox, AnotherGeometryNeedsAFullVolume) {
  TsdfInbox inbox;
  ASSERT_TRUE(inbox.add(BlocksMsg({BlockMsg(0, 0, 0, 0.01f)}), ros::WallTime(1.0)).ok());
  const Status s =
      inbox.add(BlocksMsg({BlockMsg(0, 0, 0, 0.01f)}, false, 0.02), ros::WallTime(2.0));
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(Contains(s, "voxel 0.02 m")) << s.message();
  EXPECT_TRUE(Contains(s, "voxel 0.05 m")) << s.message();
  EXPECT_EQ(inbox.counts().rejected_messages, 1u);
  const Status b =
      inbox.add(BlocksMsg({BlockMsg(0, 0, 0, 0.01f, 4)}, true, 0.05, 4), ros::WallTime(2.0));
  EXPECT_FALSE(b.ok());  // not even a full volume may bring blocks the network cannot label
  EXPECT_EQ(inbox.counts().rejected_messages, 2u);

  ASSERT_TRUE(
      inbox.add(BlocksMsg({BlockMsg(3, 0, 0, 0.01f)}, true, 0.02), ros::WallTime(3.0)).ok());
  TsdfBatch batch = inbox.take();
  EXPECT_TRUE(batch.reset);
  EXPECT_DOUBLE_EQ(batch.geometry.voxel_size_m, 0.02);
  ASSERT_EQ(batch.blocks.size(), 1u);  // the staged 0.05 m block is gone with its volume
  EXPECT_EQ(batch.blocks.begin()->first, BlockIndex(3, 0, 0));
  EXPECT_EQ(batch.messages, 2u);
  // The new geometry is the reference from now on.
  EXPECT_TRUE(
      inbox.add(BlocksMsg({BlockMsg(3, 0, 0, 0.01f)}, false, 0.02), ros::WallTime(4.0)).ok());
}

TEST(TsdfInbox, BadBlocksAreSkippedAndTheRestIsUsed) {
  TsdfInbox inbox;
  asu_msgs::TsdfBlock nan_block = BlockMsg(1, 0, 0, 0.0f);
  nan_block.tsdf_m[0] = NAN;
  asu_msgs::TsdfBlock short_block = BlockMsg(2, 0, 0, 0.0f);
  short_block.tsdf_m.resize(100);
  std::string error;
  ASSERT_TRUE(inbox
                  .add(BlocksMsg({BlockMsg(0, 0, 0, 0.0f), nan_block, short_block}),
                       ros::WallTime(1.0), &error)
                  .ok());
  EXPECT_NE(error.find("(1, 0, 0)"), std::string::npos) << error;
  EXPECT_EQ(inbox.counts().rejected_blocks, 2u);
  const TsdfBatch batch = inbox.take();
  ASSERT_EQ(batch.blocks.size(), 1u);
  EXPECT_EQ(batch.blocks.begin()->first, BlockIndex(0, 0, 0));
}

TEST(TsdfInbox, ApplyFillsTheMirrorAndMarksTheMap) {
  SemanticMap map(nullptr, SemanticMapConfig());  // marking never touches the model
  std::unique_ptr<fusion::TsdfVolume> mirror;
  TsdfInbox inbox;
  EXPECT_FALSE(ApplyTsdfBatch(inbox.take(), &mirror, &map));  // nothing yet
  EXPECT_EQ(mirror, nullptr);

  ASSERT_TRUE(
      inbox.add(BlocksMsg({BlockMsg(0, 0, 0, 0.01f), BlockMsg(4, 0, 0, 0.01f)}), ros::WallTime(1.0))
          .ok());
  bool geometry_changed = false;
  EXPECT_TRUE(ApplyTsdfBatch(inbox.take(), &mirror, &map, &geometry_changed));
  EXPECT_TRUE(geometry_changed);
  ASSERT_NE(mirror, nullptr);
  EXPECT_EQ(mirror->numBlocks(), 2u);
  EXPECT_DOUBLE_EQ(mirror->config().truncation_distance_m, 0.15);
  EXPECT_EQ(map.numDirty(), 2u);  // markAll: the volume's blocks

  ASSERT_TRUE(inbox.add(BlocksMsg({BlockMsg(0, 0, 0, 0.02f)}), ros::WallTime(2.0)).ok());
  EXPECT_FALSE(ApplyTsdfBatch(inbox.take(), &mirror, &map, &geometry_changed));
  EXPECT_FALSE(geometry_changed);
  EXPECT_FLOAT_EQ(mirror->findBlock(BlockIndex(0, 0, 0))->tsdf_m[0], 0.02f);
  EXPECT_EQ(map.numDirty(), 2u + 26u);  // markChanged: the block and its 26 neighbours

  // A full volume of the same geometry replaces the mirror's content.
  ASSERT_TRUE(inbox.add(BlocksMsg({BlockMsg(7, 7, 7, 0.0f)}, true), ros::WallTime(3.0)).ok());
  EXPECT_TRUE(ApplyTsdfBatch(inbox.take(), &mirror, &map, &geometry_changed));
  EXPECT_FALSE(geometry_changed);
  EXPECT_EQ(mirror->numBlocks(), 1u);
  EXPECT_NE(mirror->findBlock(BlockIndex(7, 7, 7)), nullptr);
  EXPECT_EQ(map.numDirty(), 1u);  // cleared, then markAll

  ASSERT_TRUE(inbox.add(BlocksMsg({BlockMsg(1, 1, 1, 0.0f)}, true, 0.02), ros::WallTime(4.0)).ok());
  EXPECT_TRUE(ApplyTsdfBatch(inbox.take(), &mirror, &map, &geometry_changed));
  EXPECT_TRUE(geometry_changed);
  EXPECT_DOUBLE_EQ(mirror->config().voxel_size_m, 0.02);
}

}  // namespace
}  // namespace asu::semantic
