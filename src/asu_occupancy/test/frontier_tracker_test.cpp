#include "asu_occupancy/frontier_tracker.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "asu_occupancy/occupancy_map.h"
#include "asu_occupancy/octree_keys.h"

namespace asu::occupancy {
namespace {

std::vector<VoxelIndex> Cube(const VoxelIndex& lo, const VoxelIndex& hi) {
  std::vector<VoxelIndex> out;
  for (int z = lo.z(); z <= hi.z(); ++z) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      for (int x = lo.x(); x <= hi.x(); ++x) out.emplace_back(x, y, z);
    }
  }
  return out;
}

// Frontiers by definition, from scratch.
std::set<std::uint64_t> BruteForceFrontiers(const OccupancyMap& map) {
  const OccupancyConfig& c = map.config();
  std::set<std::uint64_t> out;
  for (const auto& [block_key, block] : map.mirror().blocks()) {
    for (int i = 0; i < LogOddsMirror::kBlockVoxels; ++i) {
      const octomap::OcTreeKey k = LogOddsMirror::KeyOf(block_key, i);
      const VoxelIndex v = VoxelIndexOfKey(k);
      const double z = VoxelCenter(v, c.voxel_size_m).z();
      if (z < c.frontier_min_z_m || z > c.frontier_max_z_m) continue;
      if (map.classOf(v) != VoxelClass::kFree) continue;
      bool unknown_neighbour = false;
      for (int a = 0; a < 3; ++a) {
        for (int d = -1; d <= 1; d += 2) {
          VoxelIndex n = v;
          n[a] += d;
          unknown_neighbour |= map.classOf(n) == VoxelClass::kUnknown;
        }
      }
      if (unknown_neighbour) out.insert(MortonOfKey(k));
    }
  }
  return out;
}

TEST(Frontiers, FreeCubeHasItsShellAsFrontier) {
  OccupancyMap map{OccupancyConfig()};
  // 5^3 free voxels, centres z from 0.525 to 0.725 m: inside the default band [0.1, 2.0].
  map.integrateVoxels({}, Cube(VoxelIndex(0, 0, 10), VoxelIndex(4, 4, 14)));
  EXPECT_EQ(map.numFrontier(), 5u * 5 * 5 - 3u * 3 * 3);
  EXPECT_TRUE(map.isFrontier(VoxelIndex(0, 2, 12)));
  EXPECT_FALSE(map.isFrontier(VoxelIndex(2, 2, 12)));  // all neighbours known
  EXPECT_EQ(map.frontierVoxels().size(), map.numFrontier());

  // Walls on the four sides (occupied): only the top and bottom faces keep unknown neighbours.
  std::vector<VoxelIndex> walls;
  for (const VoxelIndex& v : Cube(VoxelIndex(-1, -1, 10), VoxelIndex(5, 5, 14))) {
    if (v.x() == -1 || v.x() == 5 || v.y() == -1 || v.y() == 5) walls.push_back(v);
  }
  map.integrateVoxels(walls, {});
  EXPECT_EQ(map.numFrontier(), 2u * 25);
  // Known space above and below: no frontier left.
  map.integrateVoxels(Cube(VoxelIndex(0, 0, 15), VoxelIndex(4, 4, 15)),
                      Cube(VoxelIndex(0, 0, 9), VoxelIndex(4, 4, 9)));
  EXPECT_EQ(map.numFrontier(), 5u * 5);  // the new free layer z = 9 faces unknown z = 8
  EXPECT_TRUE(map.isFrontier(VoxelIndex(2, 2, 9)));
  EXPECT_FALSE(map.isFrontier(VoxelIndex(2, 2, 10)));
}

TEST(Frontiers, OnlyInsideTheZBand) {
  OccupancyConfig config;
  config.frontier_min_z_m = 0.1;
  config.frontier_max_z_m = 0.3;  // voxel centres 0.125 .. 0.275: z indices 2..5
  OccupancyMap map(config);
  map.integrateVoxels({}, Cube(VoxelIndex(0, 0, 0), VoxelIndex(0, 0, 9)));  // a free column
  for (int z = 0; z < 10; ++z) {
    EXPECT_EQ(map.isFrontier(VoxelIndex(0, 0, z)), z >= 2 && z <= 5) << z;
  }
  EXPECT_EQ(map.numFrontier(), 4u);
}

TEST(Frontiers, OccupiedVoxelsAreNeverFrontiers) {
  OccupancyMap map{OccupancyConfig()};
  map.integrateVoxels({VoxelIndex(0, 0, 10)}, {});
  EXPECT_EQ(map.numFrontier(), 0u);
  // Three misses (+0.85 - 3 * 0.41 < 0) turn it free: it becomes a frontier (all neighbours
  // unknown).
  for (int i = 0; i < 3; ++i) map.integrateVoxels({}, {VoxelIndex(0, 0, 10)});
  EXPECT_EQ(map.classOf(VoxelIndex(0, 0, 10)), VoxelClass::kFree);
  EXPECT_EQ(map.numFrontier(), 1u);
}

TEST(Frontiers, IncrementalEqualsBruteForce) {
  OccupancyMap map{OccupancyConfig()};
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> xy(-12, 12), z(0, 45);
  std::bernoulli_distribution hit(0.25);
  for (int frame = 0; frame < 40; ++frame) {
    std::vector<VoxelIndex> hits, free;
    for (int n = 0; n < 600; ++n) {
      const VoxelIndex v(xy(rng), xy(rng), z(rng));
      (hit(rng) ? hits : free).push_back(v);
    }
    map.integrateVoxels(hits, free);
    const std::set<std::uint64_t> expected = BruteForceFrontiers(map);
    ASSERT_EQ(map.numFrontier(), expected.size()) << "frame " << frame;
    std::set<std::uint64_t> got;
    for (const VoxelIndex& v : map.frontierVoxels()) {
      octomap::OcTreeKey k;
      ASSERT_TRUE(KeyOfVoxelIndex(v, &k));
      got.insert(MortonOfKey(k));
    }
    ASSERT_EQ(got, expected) << "frame " << frame;
  }
}

}  // namespace
}  // namespace asu::occupancy
