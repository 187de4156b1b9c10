#include "asu_planner/travel_distance.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "block_maps.h"

namespace asu::planner {
namespace {

using test_maps::BlockGrid;
using test_maps::BlockSafety;
using test_maps::Centre;
using test_maps::kCell;
const double kDiag = std::sqrt(2.0) * kCell;

const std::vector<std::string> kCorridor = {
    // x: 0123456789
    "..........",  // y = 4 (the only way past the wall at x = 4)
    "....#.....", "....#.....", "....#.....",
    "....#.....",  // y = 0
};

TEST(LatticeGridTest, CoversTheMapAlignedToTheOrigin) {
  const SafetyMap map(BlockGrid({"...", "..."}, -2, 3), BlockSafety());
  const LatticeGrid lattice = LatticeGrid::Covering(map.geometry(), kCell);
  EXPECT_EQ(lattice.min_cx, -2);
  EXPECT_EQ(lattice.min_cy, 3);
  EXPECT_GE(lattice.width, 3);
  EXPECT_LE(lattice.width, 4);  // at most one extra column for the far edge
  int cell;
  ASSERT_TRUE(lattice.cellOf(-0.39, 0.61, &cell));
  EXPECT_EQ(cell, 0);
  const Eigen::Vector2d c = lattice.centreOf(cell);
  EXPECT_NEAR(c.x(), -0.3, 1e-12);
  EXPECT_NEAR(c.y(), 0.7, 1e-12);
  EXPECT_FALSE(lattice.cellOf(-0.41, 0.7, &cell));
  EXPECT_FALSE(lattice.cellOf(std::nan(""), 0.7, &cell));
}

TEST(LatticeGridTest, ViewCentresOnBoundariesGoToTheUpperCell) {
  const SafetyMap map(BlockGrid({"..........", ".........."}), BlockSafety());
  const LatticeGrid lattice = LatticeGrid::Covering(map.geometry(), kCell);
  // VSF centres (j + 0.5) 0.4 m: 0.6 / 0.2 = 2.9999999999999996 in doubles, 0.2 / 0.2 = 1.
  for (int j = 0; j < 4; ++j) {
    const double x = (j + 0.5) * 0.4;
    int cell;
    ASSERT_TRUE(lattice.cellOf(x, 0.1, &cell));
    EXPECT_EQ(cell, 2 * j + 1) << x;
  }
}

TEST(TravelDistanceTest, CorridorEqualsTheHandComputedLength) {
  const SafetyMap map(BlockGrid(kCorridor), BlockSafety());
  const TravelDistanceMap travel(map, Centre(0, 0), kCell);
  ASSERT_TRUE(travel.startValid());
  EXPECT_DOUBLE_EQ(travel.distanceM(Centre(0, 0).x(), Centre(0, 0).y()), 0.0);
  EXPECT_NEAR(travel.distanceM(Centre(3, 0).x(), Centre(3, 0).y()), 3 * kCell, 1e-6);
  EXPECT_NEAR(travel.distanceM(Centre(3, 3).x(), Centre(3, 3).y()), 3 * kDiag, 1e-6);
  // Through the gap (4, 4): 4 diagonals up to it, then 4 diagonals and 1 step down to (9, 0).
  EXPECT_NEAR(travel.distanceM(Centre(4, 4).x(), Centre(4, 4).y()), 4 * kDiag, 1e-6);
  EXPECT_NEAR(travel.distanceM(Centre(9, 0).x(), Centre(9, 0).y()), 8 * kDiag + kCell, 1e-5);
  // (4, 4) -> (5, 0): one diagonal and three steps.
  EXPECT_NEAR(travel.distanceM(Centre(5, 0).x(), Centre(5, 0).y()), 5 * kDiag + 3 * kCell, 1e-5);
  // Any point of a cell reads the cell's distance.
  EXPECT_NEAR(travel.distanceM(1.81, 0.01), 8 * kDiag + kCell, 1e-5);
  // The wall is not reachable; outside the map neither.
  EXPECT_FALSE(travel.reachable(Centre(4, 0).x(), Centre(4, 0).y()));
  EXPECT_TRUE(std::isinf(travel.distanceM(Centre(4, 2).x(), Centre(4, 2).y())));
  EXPECT_FALSE(travel.reachable(-1.0, 0.1));
  EXPECT_FALSE(travel.reachable(5.0, 0.1));
}

TEST(TravelDistanceTest, StartInsideAnObstacleMayLeave) {
  const SafetyMap map(BlockGrid(kCorridor), BlockSafety());
  const TravelDistanceMap travel(map, Centre(4, 0), kCell);
  ASSERT_TRUE(travel.startValid());
  EXPECT_DOUBLE_EQ(travel.distanceM(Centre(4, 0).x(), Centre(4, 0).y()), 0.0);
  EXPECT_NEAR(travel.distanceM(Centre(3, 0).x(), Centre(3, 0).y()), kCell, 1e-6);
  EXPECT_NEAR(travel.distanceM(Centre(5, 1).x(), Centre(5, 1).y()), kDiag, 1e-6);
  EXPECT_NEAR(travel.distanceM(Centre(9, 0).x(), Centre(9, 0).y()), 5 * kCell, 1e-6);
  // Its wall neighbours stay blocked.
  EXPECT_FALSE(travel.reachable(Centre(4, 1).x(), Centre(4, 1).y()));
}

TEST(TravelDistanceTest, EnclosedRegionsAndUnknownAreUnreachable) {
  const SafetyMap map(BlockGrid({
                          "..#####",
                          "..#...#",
                          "..#####",
                          "??.....",
                      }),
                      BlockSafety());
  const TravelDistanceMap travel(map, Centre(0, 3), kCell);
  EXPECT_TRUE(travel.reachable(Centre(1, 1).x(), Centre(1, 1).y()));
  EXPECT_FALSE(travel.reachable(Centre(4, 2).x(), Centre(4, 2).y()));  // inside the box
  EXPECT_FALSE(travel.reachable(Centre(0, 0).x(), Centre(0, 0).y()));  // unknown
  // The free bottom right is reached only past the box's corner, (1, 1) -> (2, 0) diagonally
  // between the wall and the unknown: moves check their two end cells only (the header's
  // Lipschitz argument; with the real clearance a corner leaves at least clearance - 0.14 m).
  EXPECT_NEAR(travel.distanceM(Centre(3, 0).x(), Centre(3, 0).y()), 2 * kCell + 2 * kDiag, 1e-6);
}

TEST(TravelDistanceTest, StartOutsideMakesEverythingUnreachable) {
  const SafetyMap map(BlockGrid(kCorridor), BlockSafety());
  const TravelDistanceMap travel(map, Eigen::Vector2d(-3.0, 0.1), kCell);
  EXPECT_FALSE(travel.startValid());
  EXPECT_FALSE(travel.reachable(Centre(0, 0).x(), Centre(0, 0).y()));
  const TravelDistanceMap nan_start(map, Eigen::Vector2d(std::nan(""), 0.1), kCell);
  EXPECT_FALSE(nan_start.startValid());
  const TravelDistanceMap empty(SafetyMap(), Eigen::Vector2d(0.1, 0.1), kCell);
  EXPECT_FALSE(empty.startValid());
  EXPECT_FALSE(empty.reachable(0.1, 0.1));
  const TravelDistanceMap unset;
  EXPECT_FALSE(unset.reachable(0.1, 0.1));
}

TEST(TravelDistanceTest, NegativeOriginAndDeterminism) {
  const SafetyMap map(BlockGrid(kCorridor, -5, -3), BlockSafety());
  const Eigen::Vector2d start = Centre(-5, -3);
  const TravelDistanceMap a(map, start, kCell), b(map, start, kCell);
  EXPECT_NEAR(a.distanceM(Centre(4, -3).x(), Centre(4, -3).y()), 8 * kDiag + kCell, 1e-5);
  for (int by = -3; by < 2; ++by) {
    for (int bx = -5; bx < 5; ++bx) {
      const Eigen::Vector2d p = Centre(bx, by);
      const double da = a.distanceM(p.x(), p.y()), db = b.distanceM(p.x(), p.y());
      EXPECT_TRUE(da == db || (std::isinf(da) && std::isinf(db)));
    }
  }
}

TEST(LatticeDijkstraTest, ParentsTraceTheShortestPathAndGoalStopsEarly) {
  const SafetyMap map(BlockGrid(kCorridor), BlockSafety());
  const LatticeGrid lattice = LatticeGrid::Covering(map.geometry(), kCell);
  const auto traversable = TraversableCells(map, lattice);
  int start, goal;
  ASSERT_TRUE(lattice.cellOf(0.1, 0.1, &start));
  ASSERT_TRUE(lattice.cellOf(1.9, 0.1, &goal));
  std::vector<double> distance;
  std::vector<int> parent;
  std::size_t settled_to_goal = 0, settled_all = 0;
  LatticeDijkstra(lattice, traversable, start, goal, &distance, &parent, &settled_to_goal);
  LatticeDijkstra(lattice, traversable, start, -1, &distance, &parent, &settled_all);
  EXPECT_LE(settled_to_goal, settled_all);
  EXPECT_EQ(settled_all, 46u);  // 50 blocks minus the 4 of the wall
  double length = 0.0;
  int steps = 0;
  for (int c = goal; parent[c] >= 0; c = parent[c], ++steps) {
    const Eigen::Vector2d a = lattice.centreOf(c), b = lattice.centreOf(parent[c]);
    length += (a - b).norm();
    EXPECT_TRUE(traversable[parent[c]] || parent[c] == start);
  }
  EXPECT_NEAR(length, 8 * kDiag + kCell, 1e-9);
  EXPECT_EQ(steps, 9);
}

}  // namespace
}  // namespace asu::planner
