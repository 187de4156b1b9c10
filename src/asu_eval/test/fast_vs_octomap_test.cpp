// The fast inserter against OctoMap's own insertPointCloud on the same frames.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "asu_eval/map_comparison.h"
#include "asu_occupancy/occupancy_map.h"
#include "asu_occupancy/octree_batch_update.h"
#include "asu_occupancy/octree_keys.h"
#include "asu_eval/reference_insertion.h"
#include "synthetic_scene.h"

namespace asu::occupancy {
namespace {

struct View {
  Eigen::Vector3d eye, target;
};

// Inserts the same rendered frames into both maps and returns their agreement.
MapAgreement InsertBoth(const std::vector<test::Box>& scene, const std::vector<View>& views,
                        const OccupancyConfig& config, OccupancyMap* fast,
                        octomap::OcTree* reference, double max_depth_m = 10.0) {
  for (const View& v : views) {
    const Isometry3d T = test::LookAt(v.eye, v.target);
    // Half a Kinect's resolution: a 5 cm voxel spans some 40 pixels at 2 m, the regime the fast
    // inserter's one ray per end voxel is made for.
    const test::OwnedFrame owned =
        test::RenderBoxes(test::SmallCamera(320, 240), T, scene, max_depth_m);
    const DepthFrame frame = owned.view();
    EXPECT_TRUE(fast->insertFrame(frame, T).ok());
    EXPECT_TRUE(InsertFrameWithOctomap(frame, T, config, reference).ok());
  }
  return CompareMaps(fast->tree(), *reference);
}

std::vector<View> Orbit(const Eigen::Vector3d& centre, double radius, double height, int n) {
  std::vector<View> views;
  for (int i = 0; i < n; ++i) {
    const double a = 0.37 + 0.21 * i;
    views.push_back({centre + Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), height),
                     centre + Eigen::Vector3d(0.013 * i, -0.007 * i, 0.0)});
  }
  return views;
}

TEST(FastVsOctomap, PlaneAgrees) {
  const std::vector<test::Box> floor = {
      {Eigen::Vector3d(-10.0, -10.0, -0.1), Eigen::Vector3d(10.0, 10.0, 0.012)}};
  OccupancyConfig config;
  OccupancyMap fast(config);
  auto reference = MakeOcTree(config);
  const MapAgreement m = InsertBoth(floor, Orbit(Eigen::Vector3d(0.1, 0.2, 0.0), 2.0, 1.2, 8),
                                    config, &fast, reference.get());
  EXPECT_GT(m.compared, 50000u);
  EXPECT_GE(m.fraction(), 0.99) << "only fast " << m.known_only_in_a << ", only OctoMap "
                                << m.known_only_in_b << ", class " << m.occupied_vs_free;
}

TEST(FastVsOctomap, BoxInRoomAgrees) {
  const std::vector<test::Box> scene = {
      {Eigen::Vector3d(-3.0, -3.0, 0.0), Eigen::Vector3d(3.0, 3.0, 2.6)},
      {Eigen::Vector3d(-0.4, -0.3, 0.0), Eigen::Vector3d(0.5, 0.6, 0.9)}};
  OccupancyConfig config;
  OccupancyMap fast(config);
  auto reference = MakeOcTree(config);
  const MapAgreement m = InsertBoth(scene, Orbit(Eigen::Vector3d(0.05, 0.05, 0.0), 2.2, 1.1, 10),
                                    config, &fast, reference.get());
  EXPECT_GT(m.compared, 100000u);
  EXPECT_GE(m.fraction(), 0.99) << "only fast " << m.known_only_in_a << ", only OctoMap "
                                << m.known_only_in_b << ", class " << m.occupied_vs_free;
}

// With every pixel casting its ray the free sets are OctoMap's, so every voxel value is the same.
TEST(FastVsOctomap, ExactModeGivesTheSameValues) {
  // Surfaces off the voxel borders (see frame_ray_caster_test.cpp).
  const std::vector<test::Box> scene = {
      {Eigen::Vector3d(-3.013, -2.987, 0.012), Eigen::Vector3d(3.019, 3.007, 2.613)},
      {Eigen::Vector3d(-0.413, -0.311, 0.012), Eigen::Vector3d(0.507, 0.611, 0.907)}};
  OccupancyConfig config;
  config.free_ray_mode = FreeRayMode::kEveryPixel;
  // Depths beyond 3 m come out NaN and clear 2 m: the spelled-out reference path.
  config.nan_clear_range_m = 2.0;
  OccupancyMap fast(config);
  auto reference = MakeOcTree(config);
  const MapAgreement m = InsertBoth(scene, Orbit(Eigen::Vector3d(0.05, 0.05, 0.0), 2.2, 1.1, 6),
                                    config, &fast, reference.get(), 3.0);
  EXPECT_EQ(m.fraction(), 1.0);
  EXPECT_EQ(MaxLogOddsDifference(fast.tree(), *reference), 0.0);
}

// The mirror holds exactly the tree's leaf values.
TEST(FastVsOctomap, MirrorEqualsTree) {
  const std::vector<test::Box> scene = {
      {Eigen::Vector3d(-3.0, -3.0, 0.0), Eigen::Vector3d(3.0, 3.0, 2.6)}};
  OccupancyMap map{OccupancyConfig()};
  for (const View& v : Orbit(Eigen::Vector3d::Zero(), 1.5, 1.0, 6)) {
    const Isometry3d T = test::LookAt(v.eye, v.target);
    ASSERT_TRUE(map.insertFrame(test::RenderBoxes(test::SmallCamera(), T, scene).view(), T).ok());
  }
  std::size_t known = 0;
  for (const auto& [block_key, block] : map.mirror().blocks()) {
    for (int i = 0; i < LogOddsMirror::kBlockVoxels; ++i) {
      const float l = block->log_odds[i];
      const octomap::OcTreeNode* n = map.tree().search(LogOddsMirror::KeyOf(block_key, i));
      if (std::isnan(l)) {
        EXPECT_EQ(n, nullptr);
        continue;
      }
      ++known;
      ASSERT_NE(n, nullptr);
      EXPECT_EQ(n->getLogOdds(), l);
    }
  }
  EXPECT_EQ(known, map.numFree() + map.numOccupied());
  EXPECT_EQ(known, map.entropy().known_voxels);
}

// One pass over sorted updates gives what updateNode per key gives, inner nodes included.
TEST(BatchUpdate, MatchesUpdateNodeIncludingInnerNodes) {
  octomap::OcTree batch(0.05), plain(0.05);
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coord(32768 - 40, 32768 + 40);
  std::bernoulli_distribution hit(0.3);
  std::vector<KeyUpdate> updates, scratch;
  for (int frame = 0; frame < 30; ++frame) {
    std::set<std::uint64_t> seen;
    updates.clear();
    for (int n = 0; n < 3000; ++n) {
      // Clustered keys so that nodes fill up, clamp and get pruned.
      const octomap::OcTreeKey k(coord(rng) / 4 * 4 + frame % 4, coord(rng) / 4 * 4, coord(rng));
      if (!seen.insert(MortonOfKey(k)).second) continue;
      const float delta = hit(rng) ? batch.getProbHitLog() : batch.getProbMissLog();
      updates.push_back({MortonOfKey(k), delta});
      plain.updateNode(k, delta, false);
    }
    SortByMorton(&updates, &scratch);
    for (std::size_t i = 1; i < updates.size(); ++i) {
      ASSERT_LT(updates[i - 1].morton, updates[i].morton);
    }
    ApplySortedUpdates(updates, &batch);
  }
  EXPECT_EQ(MaxLogOddsDifference(batch, plain), 0.0);
  // Every node of one tree (inner ones too) has the value of the same node in the other.
  std::size_t inner = 0;
  for (const auto* t : {&batch, &plain}) {
    const octomap::OcTree& other = t == &batch ? plain : batch;
    EXPECT_EQ(t->getRoot()->getLogOdds(), other.getRoot()->getLogOdds());
    for (auto it = t->begin_tree(), end = t->end_tree(); it != end; ++it) {
      if (it.getDepth() == 0) continue;  // search(key, 0) means the full depth, not the root
      const octomap::OcTreeNode* n = other.search(it.getKey(), it.getDepth());
      ASSERT_NE(n, nullptr);
      EXPECT_EQ(n->getLogOdds(), it->getLogOdds()) << "depth " << it.getDepth();
      inner += !it.isLeaf();
    }
  }
  EXPECT_GT(inner, 1000u);
  EXPECT_EQ(batch.size(), plain.size());
  EXPECT_EQ(batch.getNumLeafNodes(), plain.getNumLeafNodes());
}

}  // namespace
}  // namespace asu::occupancy
