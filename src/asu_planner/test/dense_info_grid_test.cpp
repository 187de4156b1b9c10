#include "asu_planner/dense_info_grid.h"

#include <gtest/gtest.h>

#include <cmath>

namespace asu::planner {
namespace {

constexpr double kQ = DenseInfoGrid::kInfoQuantaPerNat;

TEST(DenseInfoGrid, CopiesTheBoxWithUnknownDefaults) {
  InfoGrid grid;
  grid.setGeometry(CellIndex(1, 2, 3), 64, 10, 2, 1.0f);  // opaque (10 >= 8)
  grid.setSemantic(CellIndex(1, 2, 3), 2.0f);
  grid.setGeometry(CellIndex(50, 0, 0), 64, 64, 0, 0.f);  // outside the box: ignored
  const InfoWeights w;                                    // alpha 1, beta 0.3
  DenseInfoGrid d(grid, CellIndex(-2, -2, 0), CellIndex(4, 5, 6), w, 8);
  EXPECT_EQ(d.size(), 7u * 8u * 7u);
  EXPECT_TRUE(d.contains(CellIndex(-2, 5, 6)));
  EXPECT_FALSE(d.contains(CellIndex(-3, 0, 0)));
  EXPECT_FALSE(d.contains(CellIndex(0, 6, 0)));
  EXPECT_EQ(d.linear(CellIndex(-2, -2, 0)), 0);
  EXPECT_EQ(d.linear(CellIndex(-1, -1, 1)), 1 + 7 + 7 * 8);
  EXPECT_EQ(d.offset(Eigen::Vector3i(1, -1, 2)), 1 - 7 + 2 * 56);
  const std::int64_t i = d.linear(CellIndex(1, 2, 3));
  // 2.0 + 0.3 * 1.0 = 2.3 nats, in 2^-24 nats.
  EXPECT_EQ(d.info(i), std::llround(2.3 * kQ));
  EXPECT_EQ(d.frontier(i), 2);
  EXPECT_TRUE(d.opaque(i));
  const std::int64_t u = d.linear(CellIndex(0, 0, 0));
  EXPECT_EQ(d.info(u), std::llround(0.3 * 64 * 0.0512 * kQ));
  EXPECT_FALSE(d.opaque(u));
}

TEST(DenseInfoGrid, RefreshReturnsTheDifference) {
  InfoGrid grid;
  const InfoWeights w;
  DenseInfoGrid d(grid, CellIndex(0, 0, 0), CellIndex(3, 3, 3), w, 8);
  const CellIndex c(1, 1, 1);
  grid.setGeometry(c, 64, 8, 3, 0.5f);
  DenseInfoGrid::Difference diff = d.refresh(grid, c);
  EXPECT_TRUE(diff.opacity);
  EXPECT_EQ(diff.frontier, 3);
  EXPECT_EQ(diff.info, std::llround(0.15 * kQ) - std::llround(0.98304 * kQ));
  diff = d.refresh(grid, c);  // nothing new
  EXPECT_FALSE(diff.any());
  grid.setGeometry(c, 64, 7, 3, 0.5f);  // one occupied voxel fewer: transparent again
  diff = d.refresh(grid, c);
  EXPECT_TRUE(diff.opacity);
  EXPECT_EQ(diff.info, 0);
  EXPECT_FALSE(d.opaque(d.linear(c)));
}

TEST(DenseInfoGrid, StampsKeepTheOpaqueFlag) {
  InfoGrid grid;
  grid.setGeometry(CellIndex(0, 0, 0), 64, 64, 0, 0.f);
  DenseInfoGrid d(grid, CellIndex(0, 0, 0), CellIndex(1, 0, 0), InfoWeights(), 8);
  const std::uint32_t s1 = d.nextStamp(), s2 = d.nextStamp();
  EXPECT_NE(s1, s2);
  std::uint32_t* state = d.stateData();
  state[0] = (state[0] & DenseInfoGrid::kOpaque) | s2;
  EXPECT_TRUE(d.opaque(0));
  EXPECT_EQ(state[0] & DenseInfoGrid::kStampMask, s2);
  EXPECT_FALSE(d.opaque(1));
}

}  // namespace
}  // namespace asu::planner
