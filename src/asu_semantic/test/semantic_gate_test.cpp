// The semantic map's change gate (SemanticMapConfig::relabel_min_input_change): which TSDF changes
// re-label a block's neighbourhood, measured against the block's input when it last did.
#include <gtest/gtest.h>

#include <cmath>

#include "asu_semantic/semantic_map.h"
#include "shipped_model.h"

namespace asu::semantic {
namespace {

using test::LoadShippedModel;

// One block holding a horizontal surface (a floor at z = 0.12 m inside the block), observed,
// in grey; the rest of the volume is empty.
struct FloorBlock {
  FloorBlock() {
    fusion::TsdfBlock* b = volume.allocateBlock(index);
    const double voxel_m = volume.config().voxel_size_m;
    for (int v = 0; v < 512; ++v) {
      const int z = v / 64;
      b->tsdf_m[v] = static_cast<float>(std::clamp((z + 0.5) * voxel_m - 0.12, -0.15, 0.15));
      b->weight[v] = 5.0f;
      b->rgb[3 * v] = b->rgb[3 * v + 1] = b->rgb[3 * v + 2] = 128;
    }
  }
  fusion::TsdfBlock& block() { return *volume.findBlock(index); }
  BlockIndex index{0, 0, 0};
  fusion::TsdfVolume volume{fusion::TsdfConfig()};
};

SemanticMapConfig Gated(double threshold) {
  SemanticMapConfig c;
  c.relabel_min_input_change = threshold;
  return c;
}

TEST(SemanticGate, ConfigRejectsImpossibleThresholds) {
  EXPECT_TRUE(Gated(0.0).validate().ok());
  EXPECT_TRUE(Gated(0.2).validate().ok());
  for (double bad : {-0.01, 1.0, 2.0, static_cast<double>(NAN)}) {
    const Status s = Gated(bad).validate();
    EXPECT_FALSE(s.ok()) << bad;
    EXPECT_NE(s.message().find("relabel_min_input_change"), std::string::npos) << s.message();
  }
}

TEST(SemanticGate, OffMarksEveryChange) {
  FloorBlock f;
  SemanticMap map(nullptr, Gated(0.0));  // marking never touches the model
  map.markChanged(f.volume, {f.index});
  EXPECT_EQ(map.numDirty(), 27u);
}

TEST(SemanticGate, SmallChangesWaitUntilTheyAddUp) {
  FloorBlock f;
  const double trunc_m = f.volume.config().truncation_distance_m;
  SemanticMap map(LoadShippedModel(), Gated(0.1));
  map.markChanged(f.volume, {f.index});  // first seen: no reference yet
  EXPECT_EQ(map.numDirty(), 27u);
  SemanticUpdateStats stats;
  ASSERT_TRUE(map.update(f.volume, &stats).ok());
  ASSERT_EQ(stats.blocks_recomputed, 1u);
  ASSERT_EQ(map.numDirty(), 0u);
  const std::vector<float> labelled = map.findBlock(f.index)->prob;

  // Three nudges of 0.04 x truncation on every voxel: the first two stay within 0.1 of the
  // reference, the third is 0.12 from it (the reference is the input at the last re-labelling,
  // not the previous frame's).
  for (int k = 1; k <= 3; ++k) {
    for (float& d : f.block().tsdf_m) d += static_cast<float>(0.04 * trunc_m);
    map.markChanged(f.volume, {f.index});
    if (k < 3) {
      EXPECT_EQ(map.numDirty(), 0u) << k;
    } else {
      EXPECT_EQ(map.numDirty(), 27u);
    }
  }
  ASSERT_TRUE(map.update(f.volume, &stats).ok());
  EXPECT_EQ(stats.changes_gated, 2u);
  EXPECT_EQ(stats.blocks_recomputed, 1u);
  EXPECT_NE(map.findBlock(f.index)->prob, labelled);

  // Colour: 20 / 255 < 0.1 is gated, 30 more (50 / 255 from the reference) is not.
  for (std::uint8_t& c : f.block().rgb) c = 148;
  map.markChanged(f.volume, {f.index});
  EXPECT_EQ(map.numDirty(), 0u);
  for (std::uint8_t& c : f.block().rgb) c = 178;
  map.markChanged(f.volume, {f.index});
  EXPECT_EQ(map.numDirty(), 27u);
  ASSERT_TRUE(map.update(f.volume, &stats).ok());
}

TEST(SemanticGate, ObservedFlagsNaNAndRemovalAlwaysCount) {
  FloorBlock f;
  SemanticMap map(LoadShippedModel(), Gated(0.5));
  map.markChanged(f.volume, {f.index});
  ASSERT_TRUE(map.update(f.volume, nullptr).ok());
  // A voxel becomes unobserved (its value unchanged): counts whatever the threshold.
  f.block().weight[100] = 0.0f;
  map.markChanged(f.volume, {f.index});
  EXPECT_EQ(map.numDirty(), 27u);
  ASSERT_TRUE(map.update(f.volume, nullptr).ok());
  // ... and observed again.
  f.block().weight[100] = 1.0f;
  map.markChanged(f.volume, {f.index});
  EXPECT_EQ(map.numDirty(), 27u);
  ASSERT_TRUE(map.update(f.volume, nullptr).ok());
  // A non-finite value is passed on to update(), which skips and counts the block.
  f.block().tsdf_m[7] = NAN;
  map.markChanged(f.volume, {f.index});
  EXPECT_EQ(map.numDirty(), 27u);
  SemanticUpdateStats stats;
  ASSERT_TRUE(map.update(f.volume, &stats).ok());
  EXPECT_EQ(stats.nan_blocks_skipped, 1u);
  ASSERT_NE(map.findBlock(f.index), nullptr);  // kept as it was
  // A removed block re-labels its neighbourhood (here: the block leaves the map).
  ASSERT_TRUE(f.volume.removeBlock(f.index));
  map.markChanged(f.volume, {f.index});
  EXPECT_EQ(map.numDirty(), 27u);
  ASSERT_TRUE(map.update(f.volume, nullptr).ok());
  EXPECT_EQ(map.findBlock(f.index), nullptr);
}

TEST(SemanticGate, MarkAllAndClearResetTheReference) {
  FloorBlock f;
  SemanticMap map(LoadShippedModel(), Gated(0.1));
  map.markAll(f.volume);  // the reference is the volume now
  ASSERT_TRUE(map.update(f.volume, nullptr).ok());
  map.markChanged(f.volume, {f.index});  // nothing changed since markAll
  EXPECT_EQ(map.numDirty(), 0u);
  map.clear();  // no reference left: the next change counts
  map.markChanged(f.volume, {f.index});
  EXPECT_EQ(map.numDirty(), 27u);
}

}  // namespace
}  // namespace asu::semantic
