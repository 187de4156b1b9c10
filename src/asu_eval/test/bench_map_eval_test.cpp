// Scoring a semantic map against targets, and the ground-truth objects as observed.
#include "asu_eval/bench_map_eval.h"

#include <gtest/gtest.h>

#include "asu_semantic/semantic_input.h"
#include "shipped_model.h"

namespace asu::semantic {
namespace {

using test::LoadShippedModel;

// Two blocks with a floor plane at z = 0.1 m (voxel z = 2) observed; ground truth: the floor
// voxels of x < 8 (block 0 only), class floor.
struct Fixture {
  fusion::TsdfVolume volume{fusion::TsdfConfig()};
  sim::GroundTruthGrid gt;
  Fixture() {
    for (int bx = 0; bx < 2; ++bx) {
      fusion::TsdfBlock* b = volume.allocateBlock(BlockIndex(bx, 0, 0));
      for (int i = 0; i < kBlockVoxels; ++i) {
        const int z = i / 64;
        b->tsdf_m[i] = static_cast<float>((z - 2) * 0.05);
        b->weight[i] = std::abs(z - 2) <= 2 ? 1.0f : 0.0f;
      }
    }
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) gt.voxels.push_back({VoxelIndex(x, y, 2), 2, 0});
  }
};

TEST(BenchMapEval, ConfusionUsesTheMapsLabelsAndCountsUnlabelledTargets) {
  Fixture f;
  const GroundTruthLookup lookup(f.gt);
  SemanticMap map(LoadShippedModel(), SemanticMapConfig());
  ConfusionMatrix empty_cm;
  std::vector<ObservedTarget> targets;
  MapConfusionStats st = AddMapConfusion(f.volume, map, lookup, &empty_cm, &targets);
  // 64 floor voxels with ground truth, and the 8 voxels of x = 8 next to them (neighbour rule).
  EXPECT_EQ(st.target_voxels, 72u);
  EXPECT_EQ(st.unlabelled_targets, 72u);
  EXPECT_EQ(empty_cm.count(2, 0), 72u);  // no map yet: predicted unlabeled
  ASSERT_EQ(targets.size(), 72u);
  for (const ObservedTarget& t : targets) {
    EXPECT_EQ(t.index.z(), 2);
    EXPECT_LE(t.index.x(), 8);
    EXPECT_EQ(t.class_id, 2);
  }

  map.markAll(f.volume);
  ASSERT_TRUE(map.update(f.volume, nullptr).ok());
  ConfusionMatrix cm;
  st = AddMapConfusion(f.volume, map, lookup, &cm);
  EXPECT_EQ(st.unlabelled_targets, 0u);
  EXPECT_EQ(cm.total(), 72u);
  // The predictions are the map's labels, whatever this model says.
  const auto labels = MapLabels(map, kBlockSizeVoxels);
  EXPECT_EQ(labels.size(), map.numSurfaceVoxels());
  ConfusionMatrix expected;
  for (const ObservedTarget& t : targets) expected.add(2, labels.at(t.index));
  for (ClassId p = 0; p < kNumClasses; ++p) EXPECT_EQ(cm.count(2, p), expected.count(2, p));
  const std::vector<LabeledVoxel> voxels = MapLabeledVoxels(map, kBlockSizeVoxels);
  ASSERT_EQ(voxels.size(), map.numSurfaceVoxels());
  for (const LabeledVoxel& v : voxels) {
    EXPECT_EQ(v.class_id, labels.at(v.index));
    EXPECT_GT(v.confidence, 0.0f);
    EXPECT_LE(v.confidence, 1.0f);
  }
}

bool SameCounts(const ConfusionMatrix& a, const ConfusionMatrix& b) {
  for (ClassId t = 0; t < kNumClasses; ++t)
    for (ClassId p = 0; p < kNumClasses; ++p)
      if (a.count(t, p) != b.count(t, p)) return false;
  return a.total() == b.total();
}

TEST(BenchMapEval, IncrementalConfusionFollowsTheMap) {
  Fixture f;
  const GroundTruthLookup lookup(f.gt);
  // Start with block 0 only; block 1 arrives, then loses its observations.
  fusion::TsdfVolume volume{fusion::TsdfConfig()};
  *volume.allocateBlock(BlockIndex(0, 0, 0)) = *f.volume.findBlock(BlockIndex(0, 0, 0));
  SemanticMap map(LoadShippedModel(), SemanticMapConfig());
  IncrementalMapConfusion scored;
  std::vector<BlockIndex> updated;
  auto step = [&](const std::vector<BlockIndex>& changed) {
    map.markChanged(changed);
    ASSERT_TRUE(map.update(volume, nullptr, &updated).ok());
    scored.refresh(volume, map, lookup, updated);
    ConfusionMatrix whole;
    const MapConfusionStats st = AddMapConfusion(volume, map, lookup, &whole);
    EXPECT_TRUE(SameCounts(scored.confusion(), whole));
    EXPECT_EQ(scored.targetVoxels(), st.target_voxels);
  };
  step({BlockIndex(0, 0, 0)});
  EXPECT_EQ(scored.targetVoxels(), 64u);
  *volume.allocateBlock(BlockIndex(1, 0, 0)) = *f.volume.findBlock(BlockIndex(1, 0, 0));
  step({BlockIndex(1, 0, 0)});
  EXPECT_EQ(scored.targetVoxels(), 72u);
  fusion::TsdfBlock* b1 = volume.findBlock(BlockIndex(1, 0, 0));
  std::fill(b1->weight.begin(), b1->weight.end(), 0.0f);
  step({BlockIndex(1, 0, 0)});
  EXPECT_EQ(scored.targetVoxels(), 64u);
}

TEST(BenchMapEval, ObservedObjectsKeepObjectClassesWithEnoughObservedVoxels) {
  std::vector<ObservedTarget> targets;
  for (int i = 0; i < 50; ++i) targets.push_back({VoxelIndex(i % 10, i / 10, 3), 6, 7});  // chair
  for (int i = 0; i < 10; ++i) targets.push_back({VoxelIndex(20 + i, 0, 0), 6, 8});       // too few
  for (int i = 0; i < 80; ++i) targets.push_back({VoxelIndex(i, 30, 0), 1, 1});           // wall
  for (int i = 0; i < 80; ++i) targets.push_back({VoxelIndex(i, 40, 0), 6, 0});  // no instance
  ObjectEvalConfig config;
  config.min_gt_voxels = 40;
  const std::vector<GroundTruthObject> objects = ObservedGroundTruthObjects(targets, 0.05, config);
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].instance_id, 7);
  EXPECT_EQ(objects[0].class_id, 6);
  EXPECT_EQ(objects[0].num_voxels, 50);
  EXPECT_TRUE(objects[0].box_map_m.min().isApprox(Eigen::Vector3d(0, 0, 0.15)));
  EXPECT_TRUE(objects[0].box_map_m.max().isApprox(Eigen::Vector3d(0.5, 0.25, 0.2)));
}

}  // namespace
}  // namespace asu::semantic
