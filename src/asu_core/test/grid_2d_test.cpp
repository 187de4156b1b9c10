// The plain 2-D grid types: cell lookup, the exact distance transform and the distance field.
#include "asu_core/grid_2d.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "asu_core/distance_transform.h"

namespace asu {
namespace {

TEST(GridGeometry, IndexOfCoversHalfOpenCells) {
  GridGeometry g;
  g.resolution_m = 0.25;  // exact in binary: the cell borders are exact too
  g.min_ix = -2;
  g.min_iy = 3;
  g.width = 4;
  g.height = 2;
  EXPECT_DOUBLE_EQ(g.originXM(), -0.5);
  EXPECT_DOUBLE_EQ(g.originYM(), 0.75);
  std::size_t i = 99;
  ASSERT_TRUE(g.indexOf(-0.5, 0.75, &i));
  EXPECT_EQ(i, 0u);
  ASSERT_TRUE(g.indexOf(0.3, 1.1, &i));  // column 3, row 1
  EXPECT_EQ(i, 7u);
  EXPECT_FALSE(g.indexOf(0.5, 0.8, &i));  // x at the end of the last column
  EXPECT_FALSE(g.indexOf(-0.51, 0.8, &i));
  EXPECT_FALSE(g.indexOf(0.0, 1.25, &i));  // y at the end of the last row
  EXPECT_FALSE(g.indexOf(NAN, 0.8, &i));
}

TEST(DistanceField, MetresFromTheOccupiedCellsOnly) {
  ObstacleGrid grid;
  grid.geometry.resolution_m = 0.05;
  grid.geometry.width = 5;
  grid.geometry.height = 1;
  grid.cells = {kCellOccupied, kCellUnknown, kCellFree, kCellFree, kCellFree};
  const DistanceField field = DistanceFieldOf(grid);
  ASSERT_EQ(field.distance_m.size(), 5u);
  EXPECT_FLOAT_EQ(field.distance_m[0], 0.0f);
  EXPECT_FLOAT_EQ(field.distance_m[1], 0.05f);  // unknown is not an obstacle
  EXPECT_FLOAT_EQ(field.distance_m[4], 0.2f);
  EXPECT_FLOAT_EQ(field.distanceAtM(0.16, 0.01), 0.15f);
  EXPECT_TRUE(std::isnan(field.distanceAtM(0.3, 0.01)));
  grid.cells.assign(5, kCellFree);
  EXPECT_TRUE(std::isinf(DistanceFieldOf(grid).distance_m[2]));
}

TEST(DistanceTransform, ExactOnASmallGrid) {
  const int w = 23, h = 17;
  std::mt19937 rng(3);
  std::bernoulli_distribution obstacle(0.04);
  std::vector<std::uint8_t> grid(w * h);
  for (auto& c : grid) c = obstacle(rng);
  grid[5 * w + 7] = 1;
  const std::vector<float> d = EuclideanDistanceTransform(w, h, grid);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double best = INFINITY;
      for (int oy = 0; oy < h; ++oy) {
        for (int ox = 0; ox < w; ++ox) {
          if (grid[oy * w + ox]) best = std::min(best, std::hypot(x - ox, y - oy));
        }
      }
      ASSERT_NEAR(d[y * w + x], best, 1e-5) << x << "," << y;
    }
  }
}

TEST(DistanceTransform, NoObstacleIsInfinite) {
  const std::vector<float> d = EuclideanDistanceTransform(4, 3, std::vector<std::uint8_t>(12, 0));
  for (float v : d) EXPECT_TRUE(std::isinf(v));
  const std::vector<float> one = EuclideanDistanceTransform(1, 1, {1});
  EXPECT_EQ(one[0], 0.0f);
}

}  // namespace
}  // namespace asu
