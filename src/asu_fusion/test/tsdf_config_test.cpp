#include "asu_fusion/tsdf_config.h"

#include <gtest/gtest.h>

#include <set>

#include "asu_fusion/block_key_set.h"

namespace asu::fusion {
namespace {

TEST(TsdfConfig, DefaultsAreValidAndScaleWithVoxelSize) {
  EXPECT_TRUE(TsdfConfig().validate().ok());
  const TsdfConfig fine = TsdfConfig::ForVoxelSize(0.02);
  EXPECT_TRUE(fine.validate().ok());
  EXPECT_DOUBLE_EQ(fine.truncation_distance_m, 0.06);
  EXPECT_EQ(fine.voxelsPerBlock(), 512);
  EXPECT_DOUBLE_EQ(fine.blockSizeM(), 0.16);
}

TEST(TsdfConfig, ErrorsNameTheField) {
  auto message = [](auto mutate) {
    TsdfConfig c;
    mutate(&c);
    const Status s = c.validate();
    return s.ok() ? std::string("ok") : s.message();
  };
  EXPECT_NE(message([](TsdfConfig* c) { c->voxel_size_m = 0.0; }).find("voxel_size_m"),
            std::string::npos);
  EXPECT_NE(message([](TsdfConfig* c) { c->block_size_voxels = 1; }).find("block_size_voxels"),
            std::string::npos);
  EXPECT_NE(
      message([](TsdfConfig* c) { c->truncation_distance_m = 0.01; }).find("truncation_distance_m"),
      std::string::npos);
  EXPECT_NE(message([](TsdfConfig* c) { c->max_weight = 0.5; }).find("max_weight"),
            std::string::npos);
  EXPECT_NE(message([](TsdfConfig* c) { c->min_depth_m = -1; }).find("min_depth_m"),
            std::string::npos);
  EXPECT_NE(message([](TsdfConfig* c) { c->max_depth_m = 0.4; }).find("max_depth_m"),
            std::string::npos);
  EXPECT_NE(message([](TsdfConfig* c) { c->max_blocks = 0; }).find("max_blocks"),
            std::string::npos);
}

TEST(BlockKeySet, PacksIndicesAndDeduplicates) {
  const BlockIndex extremes[] = {BlockIndex(0, 0, 0), BlockIndex(-1, 2, -3),
                                 BlockIndex(kMaxBlockCoordinate, -kMaxBlockCoordinate - 1, 7)};
  for (const BlockIndex& b : extremes) EXPECT_EQ(UnpackBlockIndex(PackBlockIndex(b)), b);
  BlockKeySet set;
  for (int round = 0; round < 3; ++round) {
    // Clearing must empty the table for the next round (it erases only what was inserted).
    set.clear();
    std::set<std::uint64_t> reference;
    for (int i = 0; i < 20000; ++i) {
      const BlockIndex b(i % 37 - 18, (i / 37) % 41 - 20, (i * 7 + round) % 11 - 5);
      const std::uint64_t key = PackBlockIndex(b);
      EXPECT_EQ(set.insert(key), reference.insert(key).second);
    }
    EXPECT_EQ(set.size(), reference.size());
    EXPECT_EQ(std::set<std::uint64_t>(set.keys().begin(), set.keys().end()), reference);
    EXPECT_FALSE(set.contains(PackBlockIndex(BlockIndex(100, 0, 0))));
  }
}

}  // namespace
}  // namespace asu::fusion
