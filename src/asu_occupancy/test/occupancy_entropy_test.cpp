#include "asu_occupancy/occupancy_entropy.h"

#include <gtest/gtest.h>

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
    DepthFrame f = test::RenderBoxes(test::SmallCamera(), T, scene);
    for (float& d : f.depth_m) d += noise(rng);  // noisy surfaces: values go up and down
    ASSERT_TRUE(map.insertFrame(f, T).ok());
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
