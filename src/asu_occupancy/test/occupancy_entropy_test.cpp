#include "asu_occupancy/occupancy_entropy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "asu_occupancy/occupancy_map.h"
#include "synthetic_scene.h"

namespace asu::occupancy {
namespace {

double LogOdds(double p) { return std::log(p / (1.0 - p)); }

TEST(Entropy, MatchesTheFormula) {
  EXPECT_NEAR(OccupancyProbability(LogOdds(0.7)), 0.7, 1e-7);
  EXPECT_NEAR(BinaryEntropyNats(LogOdds(0.7)), 0.6108643, 1e-6);  // one hit
  EXPECT_NEAR(BinaryEntropyNats(LogOdds(0.4)), 0.6730117, 1e-6);  // one miss
  EXPECT_NEAR(BinaryEntropyNats(LogOdds(0.971)), 0.1312, 1e-4);   // clamped occupied
  EXPECT_NEAR(BinaryEntropyNats(LogOdds(0.1192)), 0.3653, 1e-4);  // clamped free
  EXPECT_NEAR(BinaryEntropyNats(0.0f), std::log(2.0), 1e-12);
  EXPECT_NEAR(BinaryEntropyNats(std::nanf("")), std::log(2.0), 1e-12);  // unknown
  EXPECT_EQ(OccupancyProbability(std::nanf("")), 0.5);
  for (float l : {-3.0f, -0.5f, 0.1f, 2.5f, 30.0f}) {
    const double p = 1.0 / (1.0 + std::exp(-double(l)));
    const double h = -p * std::log(p) - (1 - p) * std::log(1 - p);
    EXPECT_NEAR(BinaryEntropyNats(l), h, 1e-9) << l;
    EXPECT_NEAR(BinaryEntropyNats(-l), h, 1e-9) << l;
  }
}

TEST(Entropy, PerVoxelAfterHitsAndMisses) {
  OccupancyMap map{OccupancyConfig()};
  map.integrateVoxels({VoxelIndex(1, 2, 3)}, {VoxelIndex(4, 5, 6)});
  EXPECT_NEAR(map.occupancyProbability(VoxelIndex(1, 2, 3)), 0.7, 1e-6);
  EXPECT_NEAR(map.entropyNats(VoxelIndex(1, 2, 3)), 0.6109, 1e-4);
  EXPECT_NEAR(map.occupancyProbability(VoxelIndex(4, 5, 6)), 0.4, 1e-6);
  EXPECT_NEAR(map.entropyNats(VoxelIndex(4, 5, 6)), 0.6730, 1e-4);
  EXPECT_NEAR(map.entropyNats(VoxelIndex(9, 9, 9)), std::log(2.0), 1e-12);
  EXPECT_NEAR(map.entropy().totalNats(), 0.6109 + 0.6730, 1e-4);
  EXPECT_NEAR(map.entropy().meanNats(), (0.6109 + 0.6730) / 2, 1e-4);
  // Two hits: L = 1.69, p = 0.845.
  map.integrateVoxels({VoxelIndex(1, 2, 3)}, {});
  EXPECT_NEAR(map.occupancyProbability(VoxelIndex(1, 2, 3)), 0.7 * 0.7 / (0.7 * 0.7 + 0.09), 1e-6);
  // Clamped after five misses: p = 0.1192.
  for (int i = 0; i < 5; ++i) map.integrateVoxels({}, {VoxelIndex(4, 5, 6)});
  EXPECT_NEAR(map.occupancyProbability(VoxelIndex(4, 5, 6)), 0.1192, 1e-4);
}

// Hand-computed (H(L) - p H(L_hit) - (1 - p) H(L_miss) with the float clamps) for 0.7 / 0.4,
// clamping 0.1192 / 0.971 (L in [-2.000028, 3.511031]).
TEST(ExpectedGain, MatchesHandComputedValues) {
  const OccupancyConfig config;
  const float hit = octomap::logodds(0.7), miss = octomap::logodds(0.4);
  const float lo = octomap::logodds(0.1192), hi = octomap::logodds(0.971);
  const auto gain = [&](float l) { return ExpectedGainNats(l, hit, miss, lo, hi); };
  // Unknown: H(0) - (H(0.847) + H(-0.405)) / 2 = 0.693147 - (0.610864 + 0.673012) / 2.
  EXPECT_NEAR(gain(std::nanf("")), 0.0512092, 1e-6);
  EXPECT_EQ(gain(std::nanf("")), gain(0.0f));
  EXPECT_EQ(UnknownVoxelGainNats(config), gain(0.0f));
  // At a clamp one more observation can only move the voxel towards p = 0.5 (or not at all).
  EXPECT_EQ(gain(lo), 0.0);
  EXPECT_EQ(gain(hi), 0.0);
  // Repeated misses: one, two, three, four misses, then the lower clamp. Not monotone: the
  // hit branch's entropy falls faster than H(L) between two and four misses.
  const double after_misses[] = {0.0349354, 0.0318704, 0.0375036, 0.0398844, 0.0};
  float l = 0.0f;
  for (double expected : after_misses) {
    l = std::max(lo, l + miss);
    EXPECT_NEAR(gain(l), expected, 1e-6) << l;
    EXPECT_LT(gain(l), gain(0.0f)) << l;  // a seen-free voxel tells less than an unknown one
  }
  EXPECT_EQ(l, lo);
  // Repeated hits: 0.108, 0.130, 0.103, 0.0105, then the upper clamp.
  const double after_hits[] = {0.1079619, 0.1298871, 0.1033604, 0.0105190, 0.0};
  l = 0.0f;
  for (double expected : after_hits) {
    l = std::min(hi, l + hit);
    EXPECT_NEAR(gain(l), expected, 1e-6) << l;
  }
  EXPECT_EQ(l, hi);
  // Another sensor model: 0.9 / 0.2, H(0) - (H(2.197) + H(-1.386)) / 2.
  OccupancyConfig sharp;
  sharp.prob_hit = 0.9;
  sharp.prob_miss = 0.2;
  EXPECT_NEAR(UnknownVoxelGainNats(sharp), 0.2804045, 1e-6);
}

TEST(Entropy, IncrementalTotalEqualsFullTraversal) {
  const std::vector<test::Box> scene = {
      {Eigen::Vector3d(-2.5, -2.0, 0.0), Eigen::Vector3d(2.5, 2.0, 2.6)},
      {Eigen::Vector3d(0.3, -0.4, 0.0), Eigen::Vector3d(1.0, 0.5, 0.7)}};
  OccupancyMap map{OccupancyConfig()};
  std::mt19937 rng(9);
  std::normal_distribution<float> noise(0.0f, 0.03f);
  for (int i = 0; i < 12; ++i) {
    const double a = 0.3 * i;
    const Isometry3d T = test::LookAt(Eigen::Vector3d(-1.0 + 0.1 * i, 0.2, 1.1),
                                      Eigen::Vector3d(std::cos(a), std::sin(a), 0.5));
    test::OwnedFrame f = test::RenderBoxes(test::SmallCamera(), T, scene);
    for (float& d : f.depth_m) d += noise(rng);  // noisy surfaces: values go up and down
    ASSERT_TRUE(map.insertFrame(f.view(), T).ok());
    const EntropyTotals full = EntropyByTraversal(map.tree());
    ASSERT_EQ(map.entropy().known_voxels, full.known_voxels);
    ASSERT_EQ(map.entropy().total_quanta, full.total_quanta) << "frame " << i;
  }
  const EntropyTotals full = EntropyByTraversal(map.tree());
  EXPECT_GT(full.known_voxels, 50000u);
  // The pruned tree counts voxels like the mirror does.
  EXPECT_LT(map.tree().getNumLeafNodes(), full.known_voxels);
  double direct = 0.0;
  for (auto it = map.tree().begin_leafs(); it != map.tree().end_leafs(); ++it) {
    direct += BinaryEntropyNats(it->getLogOdds()) * std::pow(8.0, 16 - int(it.getDepth()));
  }
  EXPECT_NEAR(map.entropy().totalNats(), direct, 1e-6 * direct);
  EXPECT_EQ(map.numFree() + map.numOccupied(), full.known_voxels);
}

}  // namespace
}  // namespace asu::occupancy
