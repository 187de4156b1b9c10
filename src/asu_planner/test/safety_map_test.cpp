#include "asu_planner/safety_map.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace asu::planner {
namespace {

constexpr double kRes = 0.05;

ObstacleGrid FilledGrid(int min_ix, int min_iy, int width, int height,
                                   std::int8_t value) {
  ObstacleGrid grid;
  grid.geometry.resolution_m = kRes;
  grid.geometry.min_ix = min_ix;
  grid.geometry.min_iy = min_iy;
  grid.geometry.width = width;
  grid.geometry.height = height;
  grid.cells.assign(static_cast<std::size_t>(width) * height, value);
  return grid;
}

void Set(ObstacleGrid* grid, int x, int y, std::int8_t value) {
  grid->cells[static_cast<std::size_t>(y) * grid->geometry.width + x] = value;
}

// Centre of local cell (x, y).
double Cx(const ObstacleGrid& g, int x) { return (g.geometry.min_ix + x + 0.5) * kRes; }
double Cy(const ObstacleGrid& g, int y) { return (g.geometry.min_iy + y + 0.5) * kRes; }

TEST(SafetyConfigTest, ValidateNamesTheField) {
  EXPECT_TRUE(SafetyConfig().validate().ok());
  SafetyConfig c;
  c.obstacle_sigma_m = 0.0;
  EXPECT_NE(c.validate().message().find("obstacle_sigma_m"), std::string::npos);
  c = SafetyConfig();
  c.robot_radius_m = -1.0;
  EXPECT_NE(c.validate().message().find("robot_radius_m"), std::string::npos);
  c = SafetyConfig();
  c.known_radius_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(c.validate().message().find("known_radius_m"), std::string::npos);
  c = SafetyConfig();
  c.path_margin_m = -0.1;
  EXPECT_NE(c.validate().message().find("path_margin_m"), std::string::npos);
}

TEST(SafetyMapTest, EmptyMapAnswersConservatively) {
  const SafetyMap map;
  EXPECT_TRUE(map.empty());
  EXPECT_FALSE(map.isKnownFree(0.0, 0.0));
  EXPECT_FALSE(map.isTraversable(0.0, 0.0));
  EXPECT_EQ(map.cellAt(0.0, 0.0), kCellUnknown);
  EXPECT_DOUBLE_EQ(map.obstacleCost(0.0, 0.0), 1.0);
}

TEST(SafetyMapTest, ObstacleCostIsTheGaussianOfTheDistance) {
  // One obstacle at local (20, 10) of a 40 x 20 free grid with a negative origin.
  auto grid = FilledGrid(-20, -10, 40, 20, kCellFree);
  Set(&grid, 20, 10, kCellOccupied);
  SafetyConfig config;
  config.obstacle_sigma_m = 0.25;
  const SafetyMap map(grid, config);
  const double sigma2 = 2.0 * 0.25 * 0.25;
  // On the obstacle: d = 0, f_o = 1.
  EXPECT_DOUBLE_EQ(map.obstacleCost(Cx(grid, 20), Cy(grid, 10)), 1.0);
  EXPECT_EQ(map.cellAt(Cx(grid, 20), Cy(grid, 10)), kCellOccupied);
  // 3 cells east: d = 0.15 m; 3 east + 4 north: d = 0.25 m.
  EXPECT_NEAR(map.obstacleDistanceM(Cx(grid, 23), Cy(grid, 10)), 0.15, 1e-6);
  EXPECT_NEAR(map.obstacleCost(Cx(grid, 23), Cy(grid, 10)), std::exp(-0.15 * 0.15 / sigma2), 1e-6);
  EXPECT_NEAR(map.obstacleDistanceM(Cx(grid, 23), Cy(grid, 14)), 0.25, 1e-6);
  EXPECT_NEAR(map.obstacleCost(Cx(grid, 23), Cy(grid, 14)), std::exp(-0.0625 / sigma2), 1e-6);
  // Outside the grid: distance NaN, cost 1 (nothing known there is safe).
  EXPECT_TRUE(std::isnan(map.obstacleDistanceM(5.0, 5.0)));
  EXPECT_DOUBLE_EQ(map.obstacleCost(5.0, 5.0), 1.0);
  EXPECT_EQ(map.cellAt(5.0, 5.0), kCellUnknown);
}

TEST(SafetyMapTest, NoObstacleMeansInfiniteDistanceAndZeroCost) {
  const SafetyMap map(FilledGrid(0, 0, 20, 20, kCellFree), SafetyConfig());
  EXPECT_TRUE(std::isinf(map.obstacleDistanceM(0.5, 0.5)));
  EXPECT_DOUBLE_EQ(map.obstacleCost(0.5, 0.5), 0.0);
  EXPECT_TRUE(map.isTraversable(0.5, 0.5));
  EXPECT_TRUE(map.isSafeView(0.5, 0.5));
}

TEST(SafetyMapTest, KnownFreeNeedsEveryCellWithinTheRadiusKnown) {
  // 30 x 30 free, one unknown cell at (10, 10); known_radius 0.1 m = 2 cells (a disc).
  auto grid = FilledGrid(0, 0, 30, 30, kCellFree);
  Set(&grid, 10, 10, kCellUnknown);
  SafetyConfig config;
  config.known_radius_m = 0.1;
  const SafetyMap map(grid, config);
  const auto known_free = [&](int x, int y) { return map.isKnownFree(Cx(grid, x), Cy(grid, y)); };
  EXPECT_FALSE(known_free(10, 10));  // unknown itself
  EXPECT_FALSE(known_free(12, 10));  // 2 cells: on the radius counts as within
  EXPECT_TRUE(known_free(13, 10));   // 3 cells
  EXPECT_FALSE(known_free(11, 11));  // 1.41 cells
  EXPECT_TRUE(known_free(12, 11));   // 2.24 cells: outside the disc (a box test would say no)
  EXPECT_TRUE(known_free(12, 12));   // 2.83 cells
  // Beyond the grid is unknown: column 1 is 2 cells from column -1, column 2 is 3.
  EXPECT_FALSE(known_free(1, 20));
  EXPECT_TRUE(known_free(2, 20));
  EXPECT_FALSE(known_free(28, 20));
  EXPECT_TRUE(known_free(27, 20));
  // Occupied cells are never free.
  Set(&grid, 20, 20, kCellOccupied);
  const SafetyMap map2(grid, config);
  EXPECT_FALSE(map2.isKnownFree(Cx(grid, 20), Cy(grid, 20)));
  EXPECT_TRUE(map2.isKnownFree(Cx(grid, 21), Cy(grid, 20)));
}

TEST(SafetyMapTest, ZeroKnownRadiusOnlyNeedsTheCellFree) {
  auto grid = FilledGrid(0, 0, 10, 10, kCellFree);
  Set(&grid, 5, 5, kCellUnknown);
  SafetyConfig config;
  config.known_radius_m = 0.0;
  const SafetyMap map(grid, config);
  EXPECT_FALSE(map.isKnownFree(Cx(grid, 5), Cy(grid, 5)));
  EXPECT_TRUE(map.isKnownFree(Cx(grid, 6), Cy(grid, 5)));
  EXPECT_TRUE(map.isKnownFree(Cx(grid, 0), Cy(grid, 0)));
}

// Brute force over a cluttered map: no traversable cell nearer than radius + margin to an
// obstacle, no view nearer than the view clearance, and no cell rejected that meets both.
TEST(SafetyMapTest, MarginsHoldEverywhere) {
  auto grid = FilledGrid(-7, 3, 60, 50, kCellFree);
  for (int y = 0; y < 50; ++y) {
    for (int x = 0; x < 60; ++x) {
      const unsigned h = static_cast<unsigned>(x * 73856093u ^ y * 19349669u) % 97u;
      if (h == 0) Set(&grid, x, y, kCellOccupied);
      if (h == 1) Set(&grid, x, y, kCellUnknown);
    }
  }
  for (int x = 10; x < 30; ++x) Set(&grid, x, 25, kCellOccupied);  // a wall
  const SafetyConfig config;  // 0.35 view clearance, 0.2 + 0.05 path, 0.1 known radius
  const SafetyMap map(grid, config);
  int traversable = 0, views = 0;
  for (int y = 0; y < 50; ++y) {
    for (int x = 0; x < 60; ++x) {
      double nearest_obstacle = std::numeric_limits<double>::infinity();
      bool unknown_near = false;
      for (int oy = 0; oy < 50; ++oy) {
        for (int ox = 0; ox < 60; ++ox) {
          const double d = kRes * std::hypot(ox - x, oy - y);
          const std::int8_t c = grid.cells[oy * 60 + ox];
          if (c == kCellOccupied) nearest_obstacle = std::min(nearest_obstacle, d);
          if (c == kCellUnknown && d <= config.known_radius_m + 1e-9) unknown_near = true;
        }
      }
      // Cells within the known radius of the border see the unknown outside.
      const double border_m = kRes * (std::min({x, y, 59 - x, 49 - y}) + 1);
      if (border_m <= config.known_radius_m + 1e-9) unknown_near = true;
      const bool known_free = grid.cells[y * 60 + x] == kCellFree && !unknown_near;
      const double px = Cx(grid, x), py = Cy(grid, y);
      ASSERT_EQ(map.isKnownFree(px, py), known_free) << x << " " << y;
      const bool t = map.isTraversable(px, py), v = map.isSafeView(px, py);
      if (t) {
        ++traversable;
        EXPECT_GE(nearest_obstacle, 0.25 - 1e-6);
      }
      if (v) {
        ++views;
        EXPECT_GE(nearest_obstacle, 0.35 - 1e-6);
      }
      EXPECT_EQ(t, known_free && nearest_obstacle >= 0.25 - 1e-6) << x << " " << y;
      EXPECT_EQ(v, known_free && nearest_obstacle >= 0.35 - 1e-6) << x << " " << y;
      EXPECT_NEAR(map.obstacleDistanceM(px, py), nearest_obstacle, 1e-5);
    }
  }
  // The map is neither all blocked nor all open.
  EXPECT_GT(traversable, 100);
  EXPECT_LT(traversable, 3000);
  EXPECT_GT(views, 10);
  EXPECT_LT(views, traversable);
}

TEST(SafetyMapTest, ExactClearanceCountsAsSafe) {
  // An obstacle 7 cells (0.35 m) away: the float field may round 0.35 down; >= still holds.
  auto grid = FilledGrid(0, 0, 30, 30, kCellFree);
  Set(&grid, 5, 15, kCellOccupied);
  const SafetyMap map(grid, SafetyConfig());
  EXPECT_TRUE(map.isSafeView(Cx(grid, 12), Cy(grid, 15)));
  EXPECT_FALSE(map.isSafeView(Cx(grid, 11), Cy(grid, 15)));
  EXPECT_TRUE(map.isTraversable(Cx(grid, 10), Cy(grid, 15)));  // 5 cells = 0.25 m
  EXPECT_FALSE(map.isTraversable(Cx(grid, 9), Cy(grid, 15)));
}

}  // namespace
}  // namespace asu::planner
