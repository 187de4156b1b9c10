#include "asu_planner/lattice_planner.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "asu_core/transform.h"
#include "asu_planner/travel_distance.h"
#include "block_maps.h"
#include "lattice_reference.h"

namespace asu::planner {
namespace {

using test_maps::BlockGrid;
using test_maps::BlockSafety;
using test_maps::Centre;
using test_maps::kCell;
using test_maps::Reference;
constexpr double kInf = std::numeric_limits<double>::infinity();

double PatternScore(double x, double y, int bin) {
  const int cx = static_cast<int>(std::floor(x / kCell)),
            cy = static_cast<int>(std::floor(y / kCell));
  return static_cast<double>((cx * 7 + cy * 3 + bin * 5) % 11);  // 0..10
}

const std::vector<std::string> kSmallMap = {
    "......",  // y = 4
    "..#...", "..#.#.", "....#.",
    "......",  // y = 0
};

struct SmallCase {
  int bins;
  double omega;
  double kappa;
  CameraMode camera;
  double score_max;
};

TEST(LatticePlannerTest, FindsTheOptimumOfTheLattice) {
  const SafetyMap map(BlockGrid(kSmallMap), BlockSafety());
  const Eigen::Vector2d start(0.13, 0.05), goal = Centre(5, 4);
  const double start_az = 0.3, goal_az = -2.0;
  const std::vector<SmallCase> cases = {
      {8, 2.5, 0.5, CameraMode::kPan, 10.0},
      {36, 0.6981, 0.9, CameraMode::kPan, 10.0},
      {12, 1.0, 0.0, CameraMode::kPan, 10.0},
      {8, 2.5, 0.5, CameraMode::kFixedForward, 10.0},
      {36, 0.6981, 0.9, CameraMode::kFixedForward, 10.0},
      {8, 2.5, 0.9, CameraMode::kPan, 0.0},
      {8, 2.5, 0.9, CameraMode::kPan, 4.0},  // scores above the max are capped at eta
  };
  for (const SmallCase& sc : cases) {
    LatticeConfig c;
    c.azimuth_bins = sc.bins;
    c.max_camera_rate_radps = sc.omega;
    c.field_weight = sc.kappa;
    c.camera_mode = sc.camera;
    const LatticePlanner planner(c);
    LatticePlan plan;
    const Status s =
        planner.plan(map, PatternScore, sc.score_max, start, start_az, goal, goal_az, &plan);
    ASSERT_TRUE(s.ok()) << s.message();
    const Reference ref(c, map, PatternScore, sc.score_max, start);
    const double optimum = ref.optimum(ref.nodeOf(start.x(), start.y(), start_az),
                                       ref.nodeOf(goal.x(), goal.y(), goal_az));
    ASSERT_TRUE(std::isfinite(optimum));
    const std::string what = "bins " + std::to_string(sc.bins) + " kappa " +
                             std::to_string(sc.kappa) + " " + CameraModeName(sc.camera);
    EXPECT_NEAR(plan.cost, optimum, 1e-9 * optimum) << what;
    // The poses are a real path of the graph with the reported cost.
    EXPECT_NEAR(ref.pathCost(plan), plan.cost, 1e-9 * optimum) << what;
    EXPECT_GT(plan.expansions, 0u);
  }
}

// Every consecutive pose pair: the camera turns no faster than it may, and a lattice translation
// is never slowed by its turn (it stays within max_bins_per_move).
void ExpectRotationLimit(const LatticeConfig& c, const LatticePlan& plan) {
  for (std::size_t i = 1; i < plan.poses.size(); ++i) {
    const auto& a = plan.poses[i - 1];
    const auto& b = plan.poses[i];
    const double dt = b.time_s - a.time_s;
    const double turn = std::abs(WrapAngle(b.azimuth_rad - a.azimuth_rad));
    const double dist = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
    EXPECT_LE(turn, c.max_camera_rate_radps * dt + 1e-9) << i;
    EXPECT_GE(dt, dist / c.max_linear_speed_mps - 1e-9) << i;
    if (i >= 2 && dist > 1e-9) {
      EXPECT_NEAR(dt, dist / c.max_linear_speed_mps, 1e-9) << i;
      EXPECT_LE(dist, kCell * std::sqrt(2.0) + 1e-9) << i;
    }
  }
}

TEST(LatticePlannerTest, RespectsTheRotationLimit) {
  const SafetyMap map(BlockGrid({
                          "..............",
                          "..............",
                          ".....##.......",
                          ".....##.......",
                          "..............",
                          "..............",
                      }),
                      BlockSafety());
  for (PathMode path : {PathMode::kFieldGuided, PathMode::kDijkstra}) {
    for (CameraMode camera : {CameraMode::kPan, CameraMode::kFixedForward}) {
      LatticeConfig c;
      c.path_mode = path;
      c.camera_mode = camera;
      LatticePlan plan;
      // Half a turn to make from a start off the cell centre and off the bin centre.
      const Status s = LatticePlanner(c).plan(map, PatternScore, 10.0, {0.15, 0.52}, 0.07,
                                              Centre(13, 2), M_PI, &plan);
      ASSERT_TRUE(s.ok()) << s.message();
      ExpectRotationLimit(c, plan);
      EXPECT_NEAR(plan.poses.back().time_s, plan.duration_s, 1e-12);
      EXPECT_NEAR(std::abs(WrapAngle(plan.poses.back().azimuth_rad - M_PI)), 0.0, 1e-9);
    }
  }
}

TEST(LatticePlannerTest, EveryModeReachesTheGoalView) {
  const SafetyMap map(BlockGrid({
                          "........",
                          "........",
                          "###.####",
                          "........",
                          "........",
                      }),
                      BlockSafety());
  const Eigen::Vector2d start(0.11, 0.09), goal(1.45, 0.93);  // goal in block (7, 4)
  const double goal_az = M_PI / 2;
  for (PathMode path : {PathMode::kFieldGuided, PathMode::kDijkstra}) {
    for (CameraMode camera : {CameraMode::kPan, CameraMode::kFixedForward}) {
      LatticeConfig c;
      c.path_mode = path;
      c.camera_mode = camera;
      LatticePlan plan;
      const Status s =
          LatticePlanner(c).plan(map, PatternScore, 10.0, start, -1.0, goal, goal_az, &plan);
      const std::string what = std::string(PathModeName(path)) + "/" + CameraModeName(camera);
      ASSERT_TRUE(s.ok()) << what << ": " << s.message();
      ASSERT_GE(plan.poses.size(), 2u);
      EXPECT_EQ(plan.poses[0].x_m, start.x());
      EXPECT_EQ(plan.poses[0].y_m, start.y());
      EXPECT_DOUBLE_EQ(plan.poses[0].azimuth_rad, -1.0);
      EXPECT_NEAR(plan.poses.back().x_m, Centre(7, 4).x(), 1e-12) << what;
      EXPECT_NEAR(plan.poses.back().y_m, Centre(7, 4).y(), 1e-12) << what;
      EXPECT_NEAR(plan.poses.back().azimuth_rad, goal_az, 1e-9) << what;
      EXPECT_GT(plan.length_m, (goal - start).norm());
      double length = 0.0;
      for (std::size_t i = 1; i < plan.poses.size(); ++i) {
        const auto& a = plan.poses[i - 1];
        const auto& b = plan.poses[i];
        length += std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
        EXPECT_TRUE(map.isTraversable(b.x_m, b.y_m)) << what << " pose " << i;
        // Lattice moves join neighbouring cells (the first leaves the robot's exact position).
        const double step_limit = i == 1 ? 1.5 * kCell : kCell;
        EXPECT_LE(std::abs(b.x_m - a.x_m), step_limit + 1e-9);
        EXPECT_LE(std::abs(b.y_m - a.y_m), step_limit + 1e-9);
        const double dist = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
        if (camera == CameraMode::kFixedForward && dist > 1e-9 && i >= 2) {
          // The camera looks along the motion: the azimuth does not change while translating
          // and is the direction of motion (A*: within half a bin of it).
          const double heading = std::atan2(b.y_m - a.y_m, b.x_m - a.x_m);
          EXPECT_NEAR(WrapAngle(b.azimuth_rad - a.azimuth_rad), 0.0, 1e-9) << what << " " << i;
          const double tolerance = path == PathMode::kDijkstra ? 1e-9 : M_PI / 36 + 1e-9;
          EXPECT_LE(std::abs(WrapAngle(b.azimuth_rad - heading)), tolerance) << what << " " << i;
        }
      }
      EXPECT_NEAR(length, plan.length_m, 1e-9);
      ExpectRotationLimit(c, plan);
      // Through the doorway at x = 3.
      bool through_door = false;
      for (const auto& p : plan.poses) {
        through_door |=
            std::abs(p.x_m - Centre(3, 2).x()) < 1e-9 && std::abs(p.y_m - Centre(3, 2).y()) < 1e-9;
      }
      EXPECT_TRUE(through_door) << what;
    }
  }
}

TEST(LatticePlannerTest, DijkstraTakesTheShortestPathAndTurnsAsFastAsAllowed) {
  const SafetyMap map(BlockGrid({"..........", "..........", ".........."}), BlockSafety());
  LatticeConfig c;
  c.path_mode = PathMode::kDijkstra;
  LatticePlan plan;
  ASSERT_TRUE(LatticePlanner(c)
                  .plan(map, nullptr, 0.0, Centre(0, 1), 0.0, Centre(9, 1), M_PI / 2, &plan)
                  .ok());
  EXPECT_NEAR(plan.length_m, 9 * kCell, 1e-9);
  EXPECT_NEAR(plan.cost, 9 * kCell, 1e-9);
  // 40 deg/s over 0.667 s per cell: 26.7 deg per move, 90 deg after 4 moves (the 4th partial).
  const double per_move = c.max_camera_rate_radps * kCell / c.max_linear_speed_mps;
  ASSERT_EQ(plan.poses.size(), 10u);
  for (int i = 1; i <= 9; ++i) {
    EXPECT_NEAR(plan.poses[i].azimuth_rad, std::min(M_PI / 2, i * per_move), 1e-9) << i;
    EXPECT_NEAR(plan.poses[i].y_m, Centre(0, 1).y(), 1e-12);
  }
  EXPECT_NEAR(plan.duration_s, 9 * kCell / c.max_linear_speed_mps, 1e-9);
}

TEST(LatticePlannerTest, AvoidsHighObstacleCostWhenACheaperDetourExists) {
  const SafetyMap map(BlockGrid({
                          "....................",  // y = 8
                          "....................", "....................", ".........##.........",
                          ".........##.........",  // y = 4
                          ".........##.........", "....................", "....................",
                          "....................",  // y = 0
                      }),
                      BlockSafety());
  LatticeConfig c;
  c.field_weight = 0.0;  // only time and f_o
  const auto no_score = [](double, double, int) { return 0.0; };
  LatticePlan guided, shortest;
  ASSERT_TRUE(LatticePlanner(c)
                  .plan(map, no_score, 0.0, Centre(1, 4), 0.0, Centre(18, 4), 0.0, &guided)
                  .ok());
  c.path_mode = PathMode::kDijkstra;
  ASSERT_TRUE(LatticePlanner(c)
                  .plan(map, no_score, 0.0, Centre(1, 4), 0.0, Centre(18, 4), 0.0, &shortest)
                  .ok());
  const auto min_clearance = [&](const LatticePlan& p) {
    double m = kInf;
    for (const auto& q : p.poses) m = std::min(m, map.obstacleDistanceM(q.x_m, q.y_m));
    return m;
  };
  EXPECT_LE(min_clearance(shortest), 0.15 + 1e-6);  // hugs the pillar (one row away)
  EXPECT_GT(min_clearance(guided), min_clearance(shortest) + 0.15);
  EXPECT_GT(guided.length_m, shortest.length_m);  // a detour
  // And the detour really is cheaper under the field cost (both keep azimuth bin 0).
  c.path_mode = PathMode::kFieldGuided;
  const Reference ref(c, map, no_score, 0.0, Centre(1, 4));
  EXPECT_NEAR(ref.pathCost(guided), guided.cost, 1e-6);
  EXPECT_LT(guided.cost, ref.pathCost(shortest));
}

TEST(LatticePlannerTest, FollowsHighFieldCellsWhenKappaIsPositive) {
  const SafetyMap map(BlockGrid(std::vector<std::string>(9, "....................")),
                      BlockSafety());
  // F is at its maximum along row y = 6 (all azimuths), zero elsewhere.
  const auto band = [](double, double y, int) {
    return std::abs(y - Centre(0, 6).y()) < 0.05 ? 100.0 : 0.0;
  };
  const auto on_row = [](const LatticePlan& p, int row) {
    int n = 0;
    for (const auto& q : p.poses) n += std::abs(q.y_m - Centre(0, row).y()) < 1e-9;
    return n;
  };
  LatticeConfig c;
  c.field_weight = 0.9;
  LatticePlan plan;
  ASSERT_TRUE(
      LatticePlanner(c).plan(map, band, 100.0, Centre(1, 2), 0.0, Centre(18, 2), 0.0, &plan).ok());
  EXPECT_GE(on_row(plan, 6), 5);
  c.field_weight = 0.0;
  ASSERT_TRUE(
      LatticePlanner(c).plan(map, band, 100.0, Centre(1, 2), 0.0, Centre(18, 2), 0.0, &plan).ok());
  EXPECT_EQ(on_row(plan, 6), 0);
  EXPECT_EQ(on_row(plan, 2), static_cast<int>(plan.poses.size()));  // the straight line
  EXPECT_NEAR(plan.length_m, 17 * kCell, 1e-9);
}

TEST(LatticePlannerTest, BadInputsGiveAnErrorStatus) {
  const SafetyMap map(BlockGrid({
                          "......#...",
                          "......#.#.",
                          "......#...",
                          "......####",
                          "..........",
                      }),
                      BlockSafety());
  const Eigen::Vector2d start = Centre(0, 0);
  for (PathMode path : {PathMode::kFieldGuided, PathMode::kDijkstra}) {
    LatticeConfig c;
    c.path_mode = path;
    const LatticePlanner planner(c);
    LatticePlan plan;
    Status s = planner.plan(map, PatternScore, 10.0, {-1.0, 0.1}, 0.0, Centre(5, 0), 0.0, &plan);
    EXPECT_NE(s.message().find("start (-1.00, 0.10) is outside the map"), std::string::npos)
        << s.message();
    s = planner.plan(map, PatternScore, 10.0, start, 0.0, {5.0, 0.1}, 0.0, &plan);
    EXPECT_NE(s.message().find("outside the map"), std::string::npos) << s.message();
    s = planner.plan(map, PatternScore, 10.0, start, 0.0, Centre(6, 4), 0.0, &plan);
    EXPECT_NE(s.message().find("goal (1.30, 0.90) is not traversable"), std::string::npos)
        << s.message();
    // (7, 2) is free but walled in.
    s = planner.plan(map, PatternScore, 10.0, start, 0.0, Centre(7, 2), 0.0, &plan);
    EXPECT_NE(s.message().find("no path from (0.10, 0.10) to (1.50, 0.50)"), std::string::npos)
        << s.message();
    EXPECT_TRUE(plan.poses.empty());
    s = planner.plan(map, PatternScore, 10.0, start, std::nan(""), Centre(5, 0), 0.0, &plan);
    EXPECT_FALSE(s.ok());
    s = planner.plan(SafetyMap(), PatternScore, 10.0, start, 0.0, Centre(5, 0), 0.0, &plan);
    EXPECT_NE(s.message().find("empty"), std::string::npos);
  }
  LatticeConfig c;
  c.max_expansions = 10;
  LatticePlan plan;
  const Status s =
      LatticePlanner(c).plan(map, PatternScore, 10.0, start, 0.0, Centre(9, 0), 0.0, &plan);
  EXPECT_EQ(s.message(), "A* gave up after 10 expansions");
  EXPECT_EQ(plan.expansions, 10u);
  c = LatticeConfig();
  const Status no_fn =
      LatticePlanner(c).plan(map, nullptr, 0.0, start, 0.0, Centre(5, 0), 0.0, &plan);
  EXPECT_FALSE(no_fn.ok());
}

TEST(LatticePlannerTest, StartInAnObstacleMayLeaveAndStartAtGoalTurnsInPlace) {
  const SafetyMap map(BlockGrid({"......", "..#...", "......"}), BlockSafety());
  LatticeConfig c;
  LatticePlan plan;
  Status s =
      LatticePlanner(c).plan(map, PatternScore, 10.0, Centre(2, 1), 0.0, Centre(5, 1), 0.0, &plan);
  EXPECT_TRUE(s.ok()) << s.message();
  // Same cell, flat field: only turns (a quarter turn of 9 bins, 2.25 s at 40 deg/s); (5, 2)
  // is the cell furthest from the obstacle, so leaving it could not lower the rate either.
  const auto flat = [](double, double, int) { return 0.0; };
  s = LatticePlanner(c).plan(map, flat, 0.0, Centre(5, 2), 0.0, Centre(5, 2), M_PI / 2, &plan);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_NEAR(plan.length_m, 0.0, 1e-12);
  EXPECT_NEAR(plan.duration_s, (M_PI / 2) / c.max_camera_rate_radps, 1e-9);
  EXPECT_NEAR(plan.poses.back().azimuth_rad, M_PI / 2, 1e-9);
  // Already there: start and goal pose.
  s = LatticePlanner(c).plan(map, flat, 0.0, Centre(5, 2), 0.0, Centre(5, 2), 0.0, &plan);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(plan.poses.size(), 2u);
  EXPECT_NEAR(plan.duration_s, 0.0, 1e-12);
}

TEST(LatticePlannerTest, ModeNamesRoundTrip) {
  for (PathMode m : {PathMode::kFieldGuided, PathMode::kDijkstra}) {
    PathMode back;
    ASSERT_TRUE(PathModeFromName(PathModeName(m), &back));
    EXPECT_EQ(back, m);
  }
  for (CameraMode m : {CameraMode::kPan, CameraMode::kFixedForward}) {
    CameraMode back;
    ASSERT_TRUE(CameraModeFromName(CameraModeName(m), &back));
    EXPECT_EQ(back, m);
  }
  PathMode p;
  EXPECT_FALSE(PathModeFromName("astar", &p));
  LatticeConfig c;
  EXPECT_TRUE(c.validate().ok());
  c.field_weight = 1.0;
  EXPECT_NE(c.validate().message().find("field_weight"), std::string::npos);
  c = LatticeConfig();
  c.azimuth_bins = 2;
  EXPECT_NE(c.validate().message().find("azimuth_bins"), std::string::npos);
}

// A 15 m x 10 m house of 5 cm cells with the default safety (0.25 m path clearance, 0.1 m known
// radius): six rooms, 1 m doorways, furniture. Times are printed, not asserted.
ObstacleGrid House() {
  ObstacleGrid grid;
  grid.geometry.resolution_m = test_maps::kRes;
  grid.geometry.width = 300;
  grid.geometry.height = 200;
  grid.cells.assign(300 * 200, kCellFree);
  const auto occupy = [&](int x0, int y0, int x1, int y1) {
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) grid.cells[y * 300 + x] = kCellOccupied;
    }
  };
  occupy(0, 0, 300, 2);
  occupy(0, 198, 300, 200);
  occupy(0, 0, 2, 200);
  occupy(298, 0, 300, 200);
  for (int wx : {100, 200}) {  // interior walls along y with doorways
    occupy(wx, 0, wx + 2, 40);
    occupy(wx, 60, wx + 2, 140);
    occupy(wx, 160, wx + 2, 200);
  }
  occupy(0, 99, 40, 101);  // the wall along x with doorways
  occupy(60, 99, 140, 101);
  occupy(160, 99, 240, 101);
  occupy(260, 99, 300, 101);
  occupy(30, 30, 60, 50);  // furniture
  occupy(140, 130, 170, 150);
  occupy(240, 20, 270, 60);
  return grid;
}

TEST(LatticePlannerTest, HousePlansAreFastEnoughAndDeterministic) {
  const SafetyMap map(House(), SafetyConfig());
  // Dense: high scores everywhere (a weak heuristic's worst case). Sparse: a few good views with
  // a Gaussian fall-off in position and azimuth, as a real field looks.
  const ViewScoreFn dense = [](double x, double y, int bin) {
    return 50.0 * (1.0 + std::sin(1.3 * x + 0.4 * bin) * std::cos(0.7 * y));
  };
  const ViewScoreFn sparse = [](double x, double y, int bin) {
    const double views[3][3] = {{4.0, 7.0, 9.0}, {9.0, 2.5, 27.0}, {12.5, 8.0, 18.0}};
    double f = 0.0;
    for (const auto& v : views) {
      const int db = std::abs(bin - static_cast<int>(v[2])) % 36;
      const double dbin = std::min(db, 36 - db);
      f += 100.0 *
           std::exp(-(std::pow(x - v[0], 2) + std::pow(y - v[1], 2)) / 2.0 - dbin * dbin / 8.0);
    }
    return f;
  };
  for (PathMode path : {PathMode::kFieldGuided, PathMode::kDijkstra}) {
    for (CameraMode camera : {CameraMode::kPan, CameraMode::kFixedForward}) {
      for (const bool is_sparse : {false, true}) {
        const ViewScoreFn& score = is_sparse ? sparse : dense;
        LatticeConfig c;
        c.path_mode = path;
        c.camera_mode = camera;
        LatticePlan a, b;
        const Status s =
            LatticePlanner(c).plan(map, score, 100.0, {0.7, 0.7}, 0.0, {14.3, 9.3}, M_PI, &a);
        ASSERT_TRUE(s.ok()) << s.message();
        ASSERT_TRUE(
            LatticePlanner(c).plan(map, score, 100.0, {0.7, 0.7}, 0.0, {14.3, 9.3}, M_PI, &b).ok());
        ASSERT_EQ(a.poses.size(), b.poses.size());
        for (std::size_t i = 0; i < a.poses.size(); ++i) {
          EXPECT_EQ(a.poses[i].x_m, b.poses[i].x_m);
          EXPECT_EQ(a.poses[i].y_m, b.poses[i].y_m);
          EXPECT_EQ(a.poses[i].azimuth_rad, b.poses[i].azimuth_rad);
        }
        EXPECT_GT(a.length_m, std::hypot(13.6, 8.6));
        ExpectRotationLimit(c, a);
        std::cout << "[ house    ] " << PathModeName(path) << "/" << CameraModeName(camera)
                  << (is_sparse ? " sparse" : " dense") << ": " << a.plan_ms << " ms, "
                  << a.expansions << " expansions, " << a.length_m << " m, " << a.duration_s
                  << " s\n";
      }
    }
  }
}

}  // namespace
}  // namespace asu::planner
