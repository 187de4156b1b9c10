#include "asu_occupancy/coarse_info_layer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <tuple>

#include "asu_occupancy/occupancy_entropy.h"
#include "asu_occupancy/occupancy_map.h"
#include "asu_occupancy/octree_keys.h"
#include "synthetic_scene.h"

namespace asu::occupancy {
namespace {

using Cell = CoarseInfoLayer::Cell;
using Cells = std::map<std::tuple<int, int, int>, Cell>;

std::tuple<int, int, int> Tuple(const Eigen::Vector3i& c) { return {c.x(), c.y(), c.z()}; }

Cells Sorted(const CoarseInfoLayer::CellMap& cells) {
  Cells out;
  for (const auto& [index, cell] : cells) out[Tuple(index)] = cell;
  return out;
}

// The layer by its definition, from scratch: every known voxel of the mirror, its class, its
// frontier flag, its expected gain rounded to the entropy quantum.
Cells BruteForce(const OccupancyMap& map) {
  const int n = map.config().info_cell_voxels;
  const octomap::OcTree& tree = map.tree();
  std::map<std::tuple<int, int, int>, std::int64_t> quanta;
  Cells out;
  for (const auto& [block_key, block] : map.mirror().blocks()) {
    for (int i = 0; i < LogOddsMirror::kBlockVoxels; ++i) {
      const float l = block->log_odds[i];
      if (std::isnan(l)) continue;
      const VoxelIndex v = VoxelIndexOfKey(LogOddsMirror::KeyOf(block_key, i));
      const auto c = Tuple(BlockIndexOf(v, n));
      Cell& cell = out[c];
      ++cell.known;
      cell.occupied += l >= 0.0f;
      cell.frontier += map.isFrontier(v);
      quanta[c] += std::llround(ExpectedGainNats(l, tree.getProbHitLog(), tree.getProbMissLog(),
                                                 tree.getClampingThresMinLog(),
                                                 tree.getClampingThresMaxLog()) /
                                kEntropyQuantumNats);
    }
  }
  for (auto& [c, cell] : out) {
    cell.geometry_info_nats = static_cast<float>(quanta[c] * kEntropyQuantumNats);
  }
  return out;
}

// The cells that differ between two states of the layer, sorted by (x, y, z).
std::vector<std::tuple<int, int, int>> Differing(const Cells& a, const Cells& b) {
  std::vector<std::tuple<int, int, int>> out;
  for (const auto& [c, cell] : a) {
    const auto it = b.find(c);
    if (it == b.end() || it->second != cell) out.push_back(c);
  }
  for (const auto& [c, cell] : b) {
    if (!a.count(c)) out.push_back(c);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::tuple<int, int, int>> Tuples(const std::vector<Eigen::Vector3i>& cells) {
  std::vector<std::tuple<int, int, int>> out;
  for (const Eigen::Vector3i& c : cells) out.push_back(Tuple(c));
  return out;
}

// Checks the layer against the brute force and its change record against the states' difference.
void ExpectConsistent(OccupancyMap* map, Cells* previous, const std::string& where) {
  const Cells now = Sorted(map->infoLayer().cells());
  const Cells full = BruteForce(*map);
  ASSERT_EQ(now.size(), full.size()) << where;
  for (const auto& [c, cell] : full) {
    const auto it = now.find(c);
    ASSERT_NE(it, now.end()) << where;
    ASSERT_EQ(it->second.known, cell.known) << where;
    ASSERT_EQ(it->second.occupied, cell.occupied) << where;
    ASSERT_EQ(it->second.frontier, cell.frontier) << where;
    ASSERT_EQ(it->second.geometry_info_nats, cell.geometry_info_nats) << where;
  }
  EXPECT_EQ(Tuples(map->takeChangedInfoCells()), Differing(*previous, now)) << where;
  EXPECT_TRUE(map->takeChangedInfoCells().empty());
  *previous = now;
}

std::vector<VoxelIndex> Cube(const VoxelIndex& lo, const VoxelIndex& hi) {
  std::vector<VoxelIndex> out;
  for (int z = lo.z(); z <= hi.z(); ++z) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      for (int x = lo.x(); x <= hi.x(); ++x) out.emplace_back(x, y, z);
    }
  }
  return out;
}

TEST(CoarseInfoLayer, ConfigNamesTheCellSize) {
  OccupancyConfig c;
  EXPECT_EQ(c.info_cell_voxels, 4);
  c.info_cell_voxels = 0;
  EXPECT_EQ(c.validate().message().rfind("info_cell_voxels", 0), 0u);
  c.info_cell_voxels = 9;
  EXPECT_EQ(c.validate().message().rfind("info_cell_voxels", 0), 0u);
  c.info_cell_voxels = 8;
  EXPECT_TRUE(c.validate().ok());
}

TEST(CoarseInfoLayer, CellsOfKeysUseFloorDivision) {
  const CoarseInfoLayer layer{OccupancyConfig()};
  octomap::OcTreeKey k;
  ASSERT_TRUE(KeyOfVoxelIndex(VoxelIndex(-1, 3, 4), &k));
  EXPECT_EQ(layer.cellOfKey(k), Eigen::Vector3i(-1, 0, 1));
  ASSERT_TRUE(KeyOfVoxelIndex(VoxelIndex(-4, -5, 7), &k));
  EXPECT_EQ(layer.cellOfKey(k), Eigen::Vector3i(-1, -2, 1));
  ASSERT_TRUE(KeyOfVoxelIndex(VoxelIndex(-32768, 32767, 0), &k));
  EXPECT_EQ(layer.cellOfKey(k), Eigen::Vector3i(-8192, 8191, 0));
}

TEST(CoarseInfoLayer, HandMadeCells) {
  OccupancyMap map{OccupancyConfig()};
  const double miss_gain = 0.0349354;  // one miss (occupancy_entropy_test)
  // 5 x 4 x 4 free voxels, centres z 0.225 to 0.375 m (frontier band [0.1, 2.0]): cell (0, 0, 1)
  // holds x 0..3, cell (1, 0, 1) the slice x = 4. Not frontier: x 1..3, y 1..2, z 5..6.
  map.integrateVoxels({}, Cube(VoxelIndex(0, 0, 4), VoxelIndex(4, 3, 7)));
  ASSERT_EQ(map.infoLayer().cells().size(), 2u);
  const Cell* a = map.infoLayer().find(Eigen::Vector3i(0, 0, 1));
  const Cell* b = map.infoLayer().find(Eigen::Vector3i(1, 0, 1));
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->known, 64);
  EXPECT_EQ(a->occupied, 0);
  EXPECT_EQ(a->frontier, 64 - 3 * 2 * 2);
  EXPECT_NEAR(a->geometry_info_nats, 64 * miss_gain, 1e-5);
  EXPECT_EQ(b->known, 16);
  EXPECT_EQ(b->frontier, 16);
  EXPECT_NEAR(b->geometry_info_nats, 16 * miss_gain, 1e-5);
  EXPECT_EQ(Tuples(map.takeChangedInfoCells()),
            (std::vector<std::tuple<int, int, int>>{{0, 0, 1}, {1, 0, 1}}));

  // A free voxel at x = -1 (cell (-1, 0, 1)) takes the last unknown neighbour of (0, 1, 5), in
  // the next cell: that cell's frontier count drops although none of its voxels changed.
  map.integrateVoxels({}, {VoxelIndex(-1, 1, 5)});
  EXPECT_EQ(a->frontier, 64 - 12 - 1);
  EXPECT_EQ(a->known, 64);
  const Cell* c = map.infoLayer().find(Eigen::Vector3i(-1, 0, 1));
  ASSERT_TRUE(c);
  EXPECT_EQ(c->known, 1);
  EXPECT_EQ(c->frontier, 1);
  EXPECT_EQ(Tuples(map.takeChangedInfoCells()),
            (std::vector<std::tuple<int, int, int>>{{-1, 0, 1}, {0, 0, 1}}));

  // A hit on a free voxel: occupied, no longer a frontier; its gain is that of L = miss + hit.
  const float l = octomap::logodds(0.4) + octomap::logodds(0.7);
  map.integrateVoxels({VoxelIndex(4, 0, 4)}, {});
  EXPECT_EQ(b->known, 16);
  EXPECT_EQ(b->occupied, 1);
  EXPECT_EQ(b->frontier, 15);
  const double g =
      ExpectedGainNats(l, map.tree().getProbHitLog(), map.tree().getProbMissLog(),
                       map.tree().getClampingThresMinLog(), map.tree().getClampingThresMaxLog());
  EXPECT_NEAR(b->geometry_info_nats, 15 * miss_gain + g, 1e-5);
  // Five more misses: the cell's free voxels reach the lower clamp and gain nothing.
  const std::vector<VoxelIndex> cell_a = Cube(VoxelIndex(0, 0, 4), VoxelIndex(3, 3, 7));
  for (int i = 0; i < 5; ++i) map.integrateVoxels({}, cell_a);
  EXPECT_EQ(a->geometry_info_nats, 0.0f);
  EXPECT_EQ(a->known, 64);
}

TEST(CoarseInfoLayer, IncrementalEqualsBruteForceOverFrames) {
  const std::vector<test::Box> scene = {
      {Eigen::Vector3d(-2.5, -2.0, 0.0), Eigen::Vector3d(2.5, 2.0, 2.6)},
      {Eigen::Vector3d(0.3, -0.4, 0.0), Eigen::Vector3d(1.0, 0.5, 0.7)}};
  OccupancyMap map{OccupancyConfig()};
  Cells previous;
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.0f, 0.03f);
  for (int i = 0; i < 8; ++i) {
    const double a = 0.45 * i;
    const Isometry3d T = test::LookAt(Eigen::Vector3d(-0.8 + 0.1 * i, 0.2, 1.0),
                                      Eigen::Vector3d(std::cos(a), std::sin(a), 0.4));
    test::OwnedFrame f = test::RenderBoxes(test::SmallCamera(), T, scene);
    for (float& d : f.depth_m) d += noise(rng);  // values go up and down, classes flip
    ASSERT_TRUE(map.insertFrame(f.view(), T).ok());
    ExpectConsistent(&map, &previous, "frame " + std::to_string(i));
  }
  EXPECT_GT(previous.size(), 1000u);
  std::size_t frontier = 0;
  for (const auto& [c, cell] : previous) frontier += cell.frontier;
  EXPECT_EQ(frontier, map.numFrontier());
}

// Random hits and misses, a few per step, filling a small box across the frontier band's lower
// edge (z index 2), for cell sizes that do and do not divide the mirror's 8^3 blocks. Sparse
// steps in a dense box make cells whose only change is a frontier flag, through a neighbour
// that became known in the next cell.
TEST(CoarseInfoLayer, IncrementalEqualsBruteForceForEveryCellSize) {
  for (int n : {1, 3, 4, 8}) {
    OccupancyConfig config;
    config.info_cell_voxels = n;
    OccupancyMap map(config);
    Cells previous;
    std::mt19937 rng(11 + n);
    std::uniform_int_distribution<int> xy(-6, 5), z(-1, 6), hit_count(0, 2), free_count(0, 6);
    for (int step = 0; step < 300; ++step) {
      std::vector<VoxelIndex> hits, free;
      for (int i = hit_count(rng); i > 0; --i) hits.emplace_back(xy(rng), xy(rng), z(rng));
      for (int i = free_count(rng); i > 0; --i) free.emplace_back(xy(rng), xy(rng), z(rng));
      map.integrateVoxels(hits, free);
      ExpectConsistent(&map, &previous, "n " + std::to_string(n) + " step " + std::to_string(step));
    }
    EXPECT_GE(previous.size(), 8u) << n;  // 2 x 2 x 2 cells for n = 8
  }
}

}  // namespace
}  // namespace asu::occupancy
