#include "asu_planner/view_clusters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "asu_planner/tour_planner.h"

namespace asu::planner {
namespace {

// Two rooms on a 9.6 m x 4.8 m floor (5 cm cells, walls 10 cm thick all round), split by a wall
// at x in [4.0, 4.1) with a doorway at y in [3.2, 4.4). The 2.4 m regions: x in [2.4, 4.8) holds
// both sides of the wall; of its two rows the lower (y < 2.4) has no doorway, the upper has it.
SafetyMap TwoRooms() {
  ObstacleGrid g;
  g.geometry.resolution_m = 0.05;
  g.geometry.width = 192;
  g.geometry.height = 96;
  g.cells.assign(192 * 96, kCellFree);
  for (int y = 0; y < 96; ++y) {
    for (int x = 0; x < 192; ++x) {
      const bool border = x < 2 || y < 2 || x >= 190 || y >= 94;
      const bool wall = x >= 80 && x < 82 && !(y >= 64 && y < 88);
      if (border || wall) g.cells[y * 192 + x] = kCellOccupied;
    }
  }
  return SafetyMap(g, SafetyConfig());
}

struct World {
  SafetyMap safety = TwoRooms();
  InfoGrid info;
  ViewScoringField field{VsfConfig()};
  World() { field.recomputeAll(info, safety); }
  // Candidates at every safe position with gain(centre), score = gain (travel ignored).
  std::vector<ViewCandidate> candidates(const std::function<double(double, double)>& gain) const {
    std::vector<ViewCandidate> out;
    for (const PositionIndex& p : field.positions()) {
      ViewCandidate c;
      c.position = p;
      const Eigen::Vector2d xy = field.centerOf(p);
      c.x_m = xy.x();
      c.y_m = xy.y();
      c.gain = gain(xy.x(), xy.y());
      c.score = c.gain;
      out.push_back(c);
    }
    return out;
  }
};

TEST(TourConfig, ValidateNamesTheField) {
  TourConfig c;
  EXPECT_TRUE(c.validate().ok());
  c.gain_fraction = 1.5;
  EXPECT_NE(c.validate().message().find("gain_fraction"), std::string::npos);
  c = TourConfig();
  c.region_m = 0.0;
  EXPECT_NE(c.validate().message().find("region_m"), std::string::npos);
  c = TourConfig();
  c.max_clusters = 0;
  EXPECT_NE(c.validate().message().find("max_clusters"), std::string::npos);
}

TEST(ViewClusters, HighGainViewsGroupedByRegionAndSplitByWalls) {
  const World w;
  // Views next to the wall on both sides (x 3.4 and 4.6) over the whole height: worth 100;
  // everything else 10 (below half of the best: left out).
  const auto candidates = w.candidates([](double x, double) {
    return std::abs(x - 3.4) < 0.01 || std::abs(x - 4.6) < 0.01 ? 100.0 : 10.0;
  });
  TourConfig config;
  const std::vector<ViewCluster> clusters = ClusterViews(candidates, w.field, config, 1.0);
  // Region (1, 0): split by the wall into two clusters; region (1, 1): joined by the doorway.
  ASSERT_EQ(clusters.size(), 3u);
  EXPECT_EQ(clusters[0].region_x, 1);
  EXPECT_EQ(clusters[0].region_y, 0);
  EXPECT_EQ(clusters[1].region_y, 0);
  EXPECT_EQ(clusters[2].region_y, 1);
  for (const ViewCandidate& m : clusters[0].members) EXPECT_LT(m.x_m, 4.0);
  for (const ViewCandidate& m : clusters[1].members) EXPECT_GT(m.x_m, 4.0);
  bool left = false, right = false;
  for (const ViewCandidate& m : clusters[2].members) {
    left |= m.x_m < 4.0;
    right |= m.x_m > 4.0;
    EXPECT_GE(m.y_m, 2.4);
  }
  EXPECT_TRUE(left && right);
  std::size_t members = 0;
  for (const ViewCluster& c : clusters) {
    members += c.members.size();
    EXPECT_DOUBLE_EQ(c.best.gain, 100.0);
    EXPECT_DOUBLE_EQ(c.total_gain, 100.0 * c.members.size());
  }
  EXPECT_EQ(members, 2u * 10u);  // y 0.6 .. 4.2 on each side (the doorway's x 3.8, 4.2: not kept)
}

TEST(ViewClusters, RepresentativeIsTheBestGainAndTheTargetTheBestScore) {
  const World w;
  // One region's views (x < 2.4, y < 2.4): the gain rises with x, the score with y.
  auto candidates = w.candidates([](double x, double y) { return x < 2.4 && y < 2.4 ? 50 + x : 0; });
  for (ViewCandidate& c : candidates) c.score = c.gain > 0 ? 10.0 + c.y_m : 0.0;
  const std::vector<ViewCluster> clusters = ClusterViews(candidates, w.field, TourConfig(), 1.0);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_NEAR(clusters[0].best.x_m, 2.2, 1e-9);
  EXPECT_NEAR(clusters[0].best.y_m, 0.6, 1e-9);  // ties in gain: the first in (y, x)
  const ViewCandidate& target = BestScoringMember(clusters[0]);
  EXPECT_NEAR(target.y_m, 2.2, 1e-9);
  EXPECT_NEAR(target.x_m, 0.6, 1e-9);  // ties in score: the first in (y, x)
}

TEST(ViewClusters, FractionScoreAndCountLimits) {
  const World w;
  // Gain = x: every region but the first two columns' has views above 0.5 x 9.0.
  const auto candidates = w.candidates([](double x, double) { return x; });
  TourConfig config;
  const std::vector<ViewCluster> all = ClusterViews(candidates, w.field, config, 1.0);
  for (const ViewCluster& c : all) {
    for (const ViewCandidate& m : c.members) EXPECT_GE(m.gain, 0.5 * 9.0 - 1e-9);
  }
  config.gain_fraction = 0.0;
  const std::vector<ViewCluster> more = ClusterViews(candidates, w.field, config, 1.0);
  EXPECT_GT(more.size(), all.size());
  // A score floor: min_score 5 leaves out views with x < 5.
  for (const ViewCluster& c : ClusterViews(candidates, w.field, config, 5.0)) {
    for (const ViewCandidate& m : c.members) EXPECT_GE(m.score, 5.0);
  }
  config.max_clusters = 2;
  const std::vector<ViewCluster> two = ClusterViews(candidates, w.field, config, 1.0);
  ASSERT_EQ(two.size(), 2u);
  for (const ViewCluster& c : two) EXPECT_GE(c.best.x_m, 7.2);  // the two regions of x >= 7.2
  // No candidate with gain: no cluster.
  EXPECT_TRUE(ClusterViews(w.candidates([](double, double) { return 0.0; }), w.field, config, 0.0)
                  .empty());
  EXPECT_TRUE(ClusterViews({}, w.field, config, 0.0).empty());
}

TEST(ViewClusters, Deterministic) {
  const World w;
  const auto candidates = w.candidates([](double x, double y) { return std::sin(x * 3) + std::cos(y * 2) + 2; });
  const auto a = ClusterViews(candidates, w.field, TourConfig(), 0.0);
  const auto b = ClusterViews(candidates, w.field, TourConfig(), 0.0);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].key(), b[i].key());
    EXPECT_TRUE(a[i].best.position == b[i].best.position);
    EXPECT_EQ(a[i].members.size(), b[i].members.size());
  }
}

TEST(TourPlanner, TravelCostsGoThroughTheDoorAndTheTourFinishesOneSideFirst) {
  const World w;
  // Four clusters: two in the left room, two in the right one, all in the lower half (one per
  // region and side of the wall), worth the same.
  const auto candidates = w.candidates([](double x, double y) {
    const bool spot = y < 1.0 && y > 0.5 &&
                      (std::abs(x - 1.0) < 0.01 || std::abs(x - 3.4) < 0.01 ||
                       std::abs(x - 4.6) < 0.01 || std::abs(x - 7.0) < 0.01);
    return spot ? 100.0 : 0.0;
  });
  const std::vector<ViewCluster> clusters = ClusterViews(candidates, w.field, TourConfig(), 1.0);
  ASSERT_EQ(clusters.size(), 4u);
  const Eigen::Vector2d robot(0.6, 2.0);
  const TravelDistanceMap travel(w.safety, robot, 0.2);
  TourPlanner planner{TourConfig()};
  const TourPlan plan = planner.plan(clusters, w.safety, 1, travel);
  ASSERT_EQ(plan.order.size(), 4u);
  EXPECT_EQ(plan.unreachable_arcs, 0);
  EXPECT_EQ(plan.dijkstra_runs, 4u);
  EXPECT_FALSE(plan.warm_started);
  // x 3.4 -> 4.6 is 1.2 m straight, through the doorway (y 3.2 .. 4.4) more than 5 m.
  const TourCostMatrix& m = planner.costs();
  int left = -1, right = -1;
  for (int i = 0; i < 4; ++i) {
    if (std::abs(clusters[i].best.x_m - 3.4) < 0.01) left = i + 1;
    if (std::abs(clusters[i].best.x_m - 4.6) < 0.01) right = i + 1;
  }
  ASSERT_GT(left, 0);
  ASSERT_GT(right, 0);
  EXPECT_GT(m.at(left, right), 5.0);
  EXPECT_NEAR(m.at(left, right), m.at(right, left), 1e-6);
  EXPECT_NEAR(m.at(0, left), travel.distanceM(3.4, clusters[left - 1].best.y_m), 1e-6);
  // The left room first (x 1.0 then 3.4), then the right one (4.6, then 7.0).
  std::vector<double> xs;
  for (int i : plan.order) xs.push_back(clusters[i].best.x_m);
  EXPECT_NEAR(xs[0], 1.0, 0.01);
  EXPECT_NEAR(xs[1], 3.4, 0.01);
  EXPECT_NEAR(xs[2], 4.6, 0.01);
  EXPECT_NEAR(xs[3], 7.0, 0.01);
  EXPECT_NEAR(plan.length_m, OpenTourCost(m, {plan.order[0] + 1, plan.order[1] + 1,
                                              plan.order[2] + 1, plan.order[3] + 1}).length,
              1e-9);

  // The same 2-D map again: the rows come from the cache, the tour is warm-started and the same.
  const TourPlan again = planner.plan(clusters, w.safety, 1, travel);
  EXPECT_EQ(again.dijkstra_runs, 0u);
  EXPECT_TRUE(again.warm_started);
  EXPECT_EQ(again.order, plan.order);
  // A new 2-D map: the rows are computed again.
  EXPECT_EQ(planner.plan(clusters, w.safety, 2, travel).dijkstra_runs, 4u);
  // Without clusters: an empty tour, and no warm start left for the next one.
  EXPECT_TRUE(planner.plan({}, w.safety, 2, travel).order.empty());
  EXPECT_TRUE(planner.previousOrder().empty());
}

TEST(TourPlanner, WarmStartKeepsTheOrderOfKnownRegionsAndInsertsNewOnes) {
  const World w;
  auto spots = [](std::vector<double> xs) {
    return [xs](double x, double y) {
      if (!(y < 1.0 && y > 0.5)) return 0.0;
      for (double s : xs)
        if (std::abs(x - s) < 0.01) return 100.0;
      return 0.0;
    };
  };
  const Eigen::Vector2d robot(0.6, 2.0);
  const TravelDistanceMap travel(w.safety, robot, 0.2);
  TourPlanner planner{TourConfig()};
  const auto three = ClusterViews(w.candidates(spots({1.0, 4.6, 8.6})), w.field, TourConfig(), 1.0);
  const TourPlan first = planner.plan(three, w.safety, 1, travel);
  ASSERT_EQ(first.order.size(), 3u);
  // A cluster of a new region appears between two of them (x 5.8): inserted where it is
  // cheapest, between 4.6 and 8.6, and local search keeps it there.
  const auto four =
      ClusterViews(w.candidates(spots({1.0, 4.6, 5.8, 8.6})), w.field, TourConfig(), 1.0);
  const TourPlan second = planner.plan(four, w.safety, 1, travel);
  EXPECT_TRUE(second.warm_started);
  ASSERT_EQ(second.order.size(), 4u);
  std::vector<double> xs;
  for (int i : second.order) xs.push_back(four[i].best.x_m);
  EXPECT_NEAR(xs[0], 1.0, 0.01);
  EXPECT_NEAR(xs[1], 4.6, 0.01);
  EXPECT_NEAR(xs[2], 5.8, 0.01);
  EXPECT_NEAR(xs[3], 8.6, 0.01);
  EXPECT_EQ(planner.previousOrder().size(), 4u);
}

}  // namespace
}  // namespace asu::planner
