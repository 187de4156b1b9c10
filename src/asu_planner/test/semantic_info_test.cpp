#include "asu_planner/semantic_info.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace asu::planner {
namespace {

TEST(SemanticInformation, EntropyInNats) {
  const float uniform[4] = {0.25f, 0.25f, 0.25f, 0.25f};
  const float one_hot[3] = {0.f, 1.f, 0.f};
  EXPECT_NEAR(DistributionEntropyNats(uniform, 4), std::log(4.0), 1e-7);
  EXPECT_DOUBLE_EQ(DistributionEntropyNats(one_hot, 3), 0.0);
}

// Paper eq. 6, case by case.
TEST(SemanticInformation, EquationSixCases) {
  const float prev[3] = {0.5f, 0.3f, 0.2f};   // H = 1.029653
  const float surer[3] = {0.8f, 0.1f, 0.1f};  // H = 0.639032, same label 0
  // Label kept, entropy fell: H(prev) - H(new).
  EXPECT_NEAR(SemanticInformationNats(prev, surer, 3), 0.390621, 1e-5);
  // Label kept, entropy grew: clamped to 0 (no information gained).
  EXPECT_DOUBLE_EQ(SemanticInformationNats(surer, prev, 3), 0.0);
  // Label changed, confidence increased (0.6 -> 0.9): H(new) = -(0.1 ln 0.1 + 0.9 ln 0.9).
  const float was_a[2] = {0.6f, 0.4f}, now_b[2] = {0.1f, 0.9f};
  EXPECT_NEAR(SemanticInformationNats(was_a, now_b, 2), 0.325083, 1e-5);
  // Label changed, confidence decreased (0.9 -> 0.6): nothing.
  const float sure_a[2] = {0.9f, 0.1f}, unsure_b[2] = {0.4f, 0.6f};
  EXPECT_DOUBLE_EQ(SemanticInformationNats(sure_a, unsure_b, 2), 0.0);
  // First labelling: H(new).
  EXPECT_NEAR(SemanticInformationNats(nullptr, prev, 3), 1.029653, 1e-5);
}

// A test block: voxels (local linear index) with a one-class-per-call distribution helper.
struct BlockData {
  BlockIndex index;
  std::vector<std::uint16_t> voxels;
  std::vector<float> prob, prev;
  std::vector<std::uint8_t> has_prev;
  void add(int lx, int ly, int lz, std::vector<float> p, std::vector<float> q = {}) {
    voxels.push_back(static_cast<std::uint16_t>(lx + 8 * (ly + 8 * lz)));
    prob.insert(prob.end(), p.begin(), p.end());
    has_prev.push_back(!q.empty());
    if (q.empty()) q.assign(p.size(), 0.f);
    prev.insert(prev.end(), q.begin(), q.end());
  }
  SemanticBlockView view(int classes) const {
    SemanticBlockView v;
    v.index = index;
    v.num_classes = classes;
    v.num_voxels = voxels.size();
    v.voxels = voxels.data();
    v.prob = prob.data();
    v.prev_prob = prev.data();
    v.has_prev = has_prev.data();
    return v;
  }
};

float SemanticOf(const InfoGrid& grid, const CellIndex& c) {
  const InfoCell* cell = grid.find(c);
  return cell ? cell->semantic_info_nats : 0.f;
}

TEST(SemanticInfoLayer, AddReplaceRemoveSums) {
  InfoGrid grid;  // 4-voxel cells: an 8^3 block spans 2 x 2 x 2 cells
  SemanticInfoLayer layer(&grid);
  BlockData b;
  b.index = BlockIndex(0, 0, 0);
  b.add(0, 0, 0, {0.25f, 0.25f, 0.25f, 0.25f});                  // ln 4, cell (0, 0, 0)
  b.add(1, 1, 0, {0.5f, 0.5f, 0.f, 0.f});                        // ln 2, cell (0, 0, 0)
  b.add(5, 0, 0, {0.5f, 0.5f, 0.f, 0.f});                        // ln 2, cell (1, 0, 0)
  b.add(5, 0, 6, {1.f, 0.f, 0.f, 0.f}, {0.5f, 0.5f, 0.f, 0.f});  // kept label: ln 2, cell (1, 0, 1)
  layer.setBlock(b.view(4));
  const double ln2 = std::log(2.0), ln4 = std::log(4.0);
  EXPECT_NEAR(SemanticOf(grid, CellIndex(0, 0, 0)), ln4 + ln2, 1e-6);
  EXPECT_NEAR(SemanticOf(grid, CellIndex(1, 0, 0)), ln2, 1e-6);
  EXPECT_NEAR(SemanticOf(grid, CellIndex(1, 0, 1)), ln2, 1e-6);
  EXPECT_NEAR(layer.totalNats(), ln4 + 3 * ln2, 1e-6);
  EXPECT_EQ(layer.numVoxels(), 4u);

  // A second block at negative indices: local x 7 of block -1 is voxel -1, cell -1.
  BlockData n;
  n.index = BlockIndex(-1, 0, 0);
  n.add(7, 0, 0, {0.5f, 0.5f, 0.f, 0.f});
  layer.setBlock(n.view(4));
  EXPECT_NEAR(SemanticOf(grid, CellIndex(-1, 0, 0)), ln2, 1e-6);

  // Replacing block 0 with one voxel: the old cells' contributions are gone.
  BlockData r;
  r.index = BlockIndex(0, 0, 0);
  r.add(5, 0, 0, {0.25f, 0.25f, 0.25f, 0.25f});
  layer.setBlock(r.view(4));
  EXPECT_EQ(grid.find(CellIndex(0, 0, 0)), nullptr);
  EXPECT_EQ(grid.find(CellIndex(1, 0, 1)), nullptr);
  EXPECT_NEAR(SemanticOf(grid, CellIndex(1, 0, 0)), ln4, 1e-6);
  EXPECT_NEAR(layer.totalNats(), ln4 + ln2, 1e-6);
  EXPECT_EQ(layer.numVoxels(), 2u);

  layer.removeBlock(BlockIndex(0, 0, 0));
  layer.removeBlock(BlockIndex(5, 5, 5));  // unknown: nothing
  EXPECT_EQ(grid.find(CellIndex(1, 0, 0)), nullptr);
  EXPECT_NEAR(layer.totalNats(), ln2, 1e-6);
  layer.clear();
  EXPECT_TRUE(grid.cells().empty());
  EXPECT_EQ(layer.totalNats(), 0.0);
  EXPECT_EQ(layer.numVoxels(), 0u);
}

// Cells of 3 voxels straddle the 8-voxel blocks: cell 2 (voxels 6..8) takes from two blocks.
TEST(SemanticInfoLayer, CellsSpanningTwoBlocksSumBoth) {
  InfoGrid grid(3, 0.05);
  SemanticInfoLayer layer(&grid);
  BlockData a, b;
  a.index = BlockIndex(0, 0, 0);
  a.add(7, 0, 0, {0.5f, 0.5f});  // voxel 7
  b.index = BlockIndex(1, 0, 0);
  b.add(0, 0, 0, {0.25f, 0.25f, 0.25f, 0.25f});  // voxel 8 (4 classes in this block's view)
  layer.setBlock(a.view(2));
  layer.setBlock(b.view(4));
  EXPECT_NEAR(SemanticOf(grid, CellIndex(2, 0, 0)), std::log(2.0) + std::log(4.0), 1e-6);
  layer.removeBlock(BlockIndex(0, 0, 0));
  EXPECT_NEAR(SemanticOf(grid, CellIndex(2, 0, 0)), std::log(4.0), 1e-6);
}

// However blocks were added, replaced and removed, the grid holds exactly (float for float) what
// a fresh layer given only the final blocks writes.
TEST(SemanticInfoLayer, UpdatesAreExactAgainstAFreshLayer) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.01f, 1.f);
  auto random_block = [&](const BlockIndex& index) {
    BlockData d;
    d.index = index;
    for (int i = 0; i < 40; ++i) {
      std::vector<float> p(5), q(5);
      float sp = 0.f, sq = 0.f;
      for (int s = 0; s < 5; ++s) sp += p[s] = u(rng), sq += q[s] = u(rng);
      for (int s = 0; s < 5; ++s) p[s] /= sp, q[s] /= sq;
      if (rng() % 2) q.clear();
      d.add(rng() % 8, rng() % 8, rng() % 8, p, q);
    }
    return d;
  };
  InfoGrid grid;
  SemanticInfoLayer layer(&grid);
  std::vector<BlockData> final_blocks(6);
  std::vector<bool> present(6, false);
  for (int step = 0; step < 60; ++step) {
    const int k = rng() % 6;
    const BlockIndex index(k % 3 - 1, k / 3, 0);
    if (rng() % 4 == 0) {
      layer.removeBlock(index);
      present[k] = false;
    } else {
      final_blocks[k] = random_block(index);
      layer.setBlock(final_blocks[k].view(5));
      present[k] = true;
    }
  }
  InfoGrid fresh_grid;
  SemanticInfoLayer fresh(&fresh_grid);
  for (int k = 0; k < 6; ++k) {
    if (present[k]) fresh.setBlock(final_blocks[k].view(5));
  }
  ASSERT_EQ(grid.cells().size(), fresh_grid.cells().size());
  for (const auto& [c, cell] : fresh_grid.cells()) {
    ASSERT_NE(grid.find(c), nullptr);
    EXPECT_EQ(grid.find(c)->semantic_info_nats, cell.semantic_info_nats);
  }
  EXPECT_EQ(layer.totalNats(), fresh.totalNats());
  EXPECT_EQ(layer.numVoxels(), fresh.numVoxels());
}

}  // namespace
}  // namespace asu::planner
