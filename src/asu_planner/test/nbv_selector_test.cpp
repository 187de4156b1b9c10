#include "asu_planner/nbv_selector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace asu::planner {
namespace {

// An open, fully known floor over [x0, x1) x [y0, y1) (5 cm cells), free everywhere.
SafetyMap OpenFloor(double x0, double y0, double x1, double y1) {
  ObstacleGrid g;
  g.geometry.resolution_m = 0.05;
  g.geometry.min_ix = static_cast<int>(std::floor(x0 / 0.05));
  g.geometry.min_iy = static_cast<int>(std::floor(y0 / 0.05));
  g.geometry.width = static_cast<int>(std::lround((x1 - x0) / 0.05));
  g.geometry.height = static_cast<int>(std::lround((y1 - y0) / 0.05));
  g.cells.assign(static_cast<std::size_t>(g.geometry.width) * g.geometry.height,
                 kCellFree);
  return SafetyMap(g, SafetyConfig());
}

// A strip along x in [-1, 9) with the robot at (0.2, 0.2). Two identical "objects" (one cell
// worth 10 nats, semantics only) 4 m apart, at 2 m and 6 m from the robot; with a 1.5 m camera
// range no view sees both, so the views around each have the same gains (the field is
// translation invariant by whole cells).
struct Strip {
  VsfConfig vsf;
  InfoGrid info;
  SafetyMap safety = OpenFloor(-1.0, -1.0, 9.0, 1.4);
  Eigen::Vector2d robot{0.2, 0.2};
  explicit Strip(MovementForm form) {
    vsf.weights.beta = 0.0;
    vsf.max_range_m = 1.5;
    vsf.movement = form;
    info.setSemantic(CellIndex(11, 1, 5), 10.f);  // (2.3, 0.3, 1.1): 2.1 m ahead
    info.setSemantic(CellIndex(31, 1, 5), 10.f);  // (6.3, 0.3, 1.1): 6.1 m ahead
  }
  ViewScoringField field() const {
    ViewScoringField f(vsf);
    f.recomputeAll(info, safety);
    return f;
  }
  TravelDistanceMap travel() const { return TravelDistanceMap(safety, robot, 0.2); }
};

TEST(NbvSelector, MovementFormDecidesBetweenEqualGainsNearAndFar) {
  NbvConfig config;
  config.min_view_score = 0.01;
  // The two views straight before the objects: the same gain, 2 m and 6 m of travel.
  {
    Strip s(MovementForm::kMultiply);
    const ViewScoringField f = s.field();
    const PositionIndex near{3, 0}, far{13, 0};  // centres (1.4, 0.2) and (5.4, 0.2)
    ASSERT_GT(f.gain(near, 0), 0.0);
    EXPECT_EQ(f.gain(near, 0), f.gain(far, 0));
    EXPECT_GT(f.score(f.gain(near, 0), 1.2), f.score(f.gain(far, 0), 5.2));
  }
  for (MovementForm form : {MovementForm::kMultiply, MovementForm::kDivide}) {
    Strip s(form);
    const ViewScoringField field = s.field();
    const NbvResult r = NbvSelector(config).select(field, s.travel(), s.robot);
    ASSERT_TRUE(r.best) << r.reason;
    EXPECT_NEAR(r.best->gain, 10.0, 1e-6);  // one object in view
    EXPECT_TRUE(r.reason.empty());
    if (form == MovementForm::kMultiply) {
      EXPECT_LT(r.best->x_m, 4.0);  // the near object
      EXPECT_LT(r.best->travel_distance_m, 2.5);
    } else {
      EXPECT_GT(r.best->x_m, 4.0);  // the far one: the printed eq. 7 rewards distance
      EXPECT_GT(r.best->travel_distance_m, 5.0);
    }
    EXPECT_EQ(r.views_considered, field.positions().size() * 36);
    EXPECT_EQ(r.views_unreachable + r.views_blacklisted, 0u);
  }
}

TEST(NbvSelector, BestViewIsTheArgmaxWithDeterministicTies) {
  Strip s(MovementForm::kMultiply);
  const ViewScoringField field = s.field();
  const TravelDistanceMap travel = s.travel();
  NbvConfig config;
  config.min_view_score = 0.01;
  const NbvResult r = NbvSelector(config).select(field, travel, s.robot);
  ASSERT_TRUE(r.best);
  for (const PositionIndex& p : field.positions()) {
    const Eigen::Vector2d c = field.centerOf(p);
    const double d = travel.distanceM(c.x(), c.y());
    for (int b = 0; b < 36; ++b) EXPECT_LE(field.score(field.gain(p, b), d), r.best->score);
  }
  // A second run gives the same view.
  const NbvResult again = NbvSelector(config).select(field, travel, s.robot);
  ASSERT_TRUE(again.best);
  EXPECT_TRUE(again.best->position == r.best->position);
  EXPECT_EQ(again.best->bin, r.best->bin);
  EXPECT_NEAR(r.best->azimuth_rad, field.azimuthOfBin(r.best->bin), 1e-12);
}

TEST(NbvSelector, BlacklistRemovesNearbyViews) {
  Strip s(MovementForm::kMultiply);
  const ViewScoringField field = s.field();
  const TravelDistanceMap travel = s.travel();
  NbvConfig config;
  config.min_view_score = 0.01;
  config.blacklist_radius_m = 3.0;  // covers every view of one object
  NbvSelector selector(config);
  const NbvResult first = selector.select(field, travel, s.robot);
  ASSERT_TRUE(first.best);
  const Eigen::Vector2d target(first.best->x_m, first.best->y_m);
  selector.blacklist(target);
  const NbvResult second = selector.select(field, travel, s.robot);
  ASSERT_TRUE(second.best) << second.reason;
  EXPECT_GT((Eigen::Vector2d(second.best->x_m, second.best->y_m) - target).norm(), 3.0);
  EXPECT_GT(second.best->x_m, 4.0);  // the far object is all that is left
  EXPECT_GT(second.views_blacklisted, 0u);
  // Both objects blacklisted: what remains sees nothing.
  selector.blacklist(Eigen::Vector2d(second.best->x_m, second.best->y_m));
  const NbvResult none = selector.select(field, travel, s.robot);
  EXPECT_FALSE(none.best);
  EXPECT_NE(none.reason.find("min_view_score"), std::string::npos) << none.reason;
  selector.clearBlacklist();
  EXPECT_TRUE(selector.select(field, travel, s.robot).best);
}

// A corridor x in [-1, 9), y in [-1, 1.4) with walls (its border cells) whose 2-D map is known
// free up to x = 7 m and unknown beyond: the frontier cells lie along x = 6.975 m.
SafetyMap Corridor() {
  ObstacleGrid g = OpenFloor(-1.0, -1.0, 9.0, 1.4).grid();
  const int w = g.geometry.width, h = g.geometry.height;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::int8_t& c = g.cells[static_cast<std::size_t>(y) * w + x];
      if (x == 0 || y == 0 || x == w - 1 || y == h - 1) {
        c = kCellOccupied;
      } else if ((g.geometry.min_ix + x) * 0.05 >= 7.0 - 1e-9) {
        c = kCellUnknown;
      }
    }
  }
  return SafetyMap(g, SafetyConfig());
}

TEST(NbvSelector, NearestFrontierGoesToTheNearestFrontierOfThe2dMap) {
  Strip s(MovementForm::kMultiply);
  // Frontier voxels of the 3-D map next to the robot (the floor below the camera's field of view,
  // say): no camera there clears them, and they are no frontier of the 2-D map.
  s.info.setGeometry(CellIndex(6, 1, 5), 20, 0, 50, 0.f);
  s.safety = Corridor();
  const ViewScoringField field = s.field();
  const TravelDistanceMap travel = s.travel();
  NbvConfig config;
  config.strategy = NbvStrategy::kNearestFrontier;
  NbvSelector selector(config);
  const NbvResult r = selector.select(field, travel, s.robot, &s.safety);
  ASSERT_TRUE(r.best) << r.reason;
  // The nearest position within frontier_reach_m (2.5 m) of the frontier, looking at it.
  EXPECT_NEAR(r.best->x_m, 4.6, 1e-9);
  EXPECT_NEAR(r.best->y_m, 0.2, 1e-9);
  EXPECT_EQ(r.best->bin, 0);
  EXPECT_NEAR(r.best->travel_distance_m, 4.4, 1e-6);
  EXPECT_TRUE(r.reason.empty());
  // Without the 2-D map there is no frontier to go to.
  const NbvResult no_map = selector.select(field, travel, s.robot);
  EXPECT_FALSE(no_map.best);
  EXPECT_NE(no_map.reason.find("2-D map"), std::string::npos) << no_map.reason;

  // Reached: the frontier cells it saw do not count again; the corridor's corners are left,
  // seen from closer.
  selector.excludeView(r.best->position, r.best->bin);
  const NbvResult corners = selector.select(field, travel, s.robot, &s.safety);
  ASSERT_TRUE(corners.best) << corners.reason;
  EXPECT_GT(corners.best->x_m, r.best->x_m);
  EXPECT_GT(corners.best->travel_distance_m, r.best->travel_distance_m);
  // Reached too: every frontier cell has been seen; the frontier is explored.
  selector.excludeView(corners.best->position, corners.best->bin);
  const NbvResult done = selector.select(field, travel, s.robot, &s.safety);
  EXPECT_FALSE(done.best);
  EXPECT_NE(done.reason.find("min_frontier_cells 10"), std::string::npos) << done.reason;
  EXPECT_NE(done.reason.find("46 on the 2-D map, 46 of them seen from reached views"),
            std::string::npos)
      << done.reason;
}

TEST(NbvSelector, NearestFrontierCountsOnlyFrontierCellsInSight) {
  Strip s(MovementForm::kMultiply);
  // A wall across the corridor at x = 5 m: the frontier behind it is 2 m from the views before
  // it, out of their sight, and the robot cannot get past.
  ObstacleGrid g = Corridor().grid();
  const int w = g.geometry.width, wall_x = 100 - g.geometry.min_ix;
  for (int y = 0; y < g.geometry.height; ++y) {
    g.cells[static_cast<std::size_t>(y) * w + wall_x] = kCellOccupied;
  }
  s.safety = SafetyMap(g, SafetyConfig());
  const ViewScoringField field = s.field();
  NbvConfig config;
  config.strategy = NbvStrategy::kNearestFrontier;
  const NbvResult r = NbvSelector(config).select(field, s.travel(), s.robot, &s.safety);
  EXPECT_FALSE(r.best) << r.best->x_m;
  EXPECT_GT(r.views_unreachable, 0u);
  EXPECT_NE(r.reason.find("min_frontier_cells"), std::string::npos) << r.reason;
}

TEST(NbvSelector, ExcludedViewsAreNotChosenAgain) {
  Strip s(MovementForm::kMultiply);
  const ViewScoringField f = s.field();
  NbvConfig config;
  config.min_view_score = 0.01;
  NbvSelector selector(config);
  const NbvResult first = selector.select(f, s.travel(), s.robot);
  ASSERT_TRUE(first.best);
  selector.excludeView(first.best->position, first.best->bin);
  selector.excludeView(first.best->position, first.best->bin);  // once is enough
  EXPECT_EQ(selector.numExcludedViews(), 1u);
  const NbvResult second = selector.select(f, s.travel(), s.robot);
  ASSERT_TRUE(second.best);
  EXPECT_FALSE(second.best->position == first.best->position && second.best->bin == first.best->bin);
  EXPECT_LE(second.best->score, first.best->score);
}

TEST(NbvSelector, PerPositionGivesEachConsideredPositionAtItsBestViewNotTaken) {
  Strip s(MovementForm::kMultiply);
  const ViewScoringField f = s.field();
  const TravelDistanceMap travel = s.travel();
  NbvConfig config;
  config.min_view_score = 0.01;
  NbvSelector selector(config);
  const NbvResult first = selector.select(f, travel, s.robot);
  ASSERT_TRUE(first.best);
  selector.excludeView(first.best->position, first.best->bin);
  std::vector<ViewCandidate> per_position;
  const NbvResult r = selector.select(f, travel, s.robot, nullptr, &per_position);
  ASSERT_TRUE(r.best);
  EXPECT_EQ(per_position.size(), f.positions().size());
  double best_score = 0.0;
  for (const ViewCandidate& c : per_position) {
    for (int b = 0; b < 36; ++b) {
      if (selector.isExcluded(c.position, b)) {
        EXPECT_NE(b, c.bin);
        continue;
      }
      EXPECT_LE(f.gain(c.position, b), c.gain);
    }
    EXPECT_DOUBLE_EQ(c.gain, f.gain(c.position, c.bin));
    EXPECT_DOUBLE_EQ(c.score, f.score(c.gain, travel.distanceM(c.x_m, c.y_m)));
    best_score = std::max(best_score, c.score);
  }
  EXPECT_DOUBLE_EQ(best_score, r.best->score);  // the greedy NBV is among them
  // Without the output: the same selection.
  const NbvResult plain = selector.select(f, travel, s.robot);
  EXPECT_TRUE(plain.best->position == r.best->position);
  EXPECT_EQ(plain.best->bin, r.best->bin);
}

// The largest gain over the views the robot can reach that have not been taken.
double BestReachableGain(const ViewScoringField& field, const TravelDistanceMap& travel,
                         const NbvSelector& selector) {
  double best = 0.0;
  for (const PositionIndex& p : field.positions()) {
    const Eigen::Vector2d c = field.centerOf(p);
    if (!std::isfinite(travel.distanceM(c.x(), c.y()))) continue;
    for (int b = 0; b < field.config().azimuth_bins; ++b) {
      if (!selector.isExcluded(p, b)) best = std::max(best, field.gain(p, b));
    }
  }
  return best;
}

TEST(NbvSelector, MaxGainIsTheBestReachableGainWhateverTheStrategy) {
  Strip s(MovementForm::kMultiply);
  s.info.setSemantic(CellIndex(31, 1, 5), 30.f);  // the far object is worth more now
  s.safety = Corridor();
  const ViewScoringField field = s.field();
  const TravelDistanceMap travel = s.travel();
  for (NbvStrategy strategy : {NbvStrategy::kField, NbvStrategy::kNearestFrontier}) {
    NbvConfig config;
    config.strategy = strategy;
    config.min_view_score = 0.01;
    NbvSelector selector(config);
    const NbvResult r = selector.select(field, travel, s.robot, &s.safety);
    ASSERT_TRUE(r.best) << r.reason;
    EXPECT_NEAR(r.max_gain, 30.0, 1e-6);
    EXPECT_DOUBLE_EQ(r.max_gain, BestReachableGain(field, travel, selector));
    // Taken views no longer count.
    for (const PositionIndex& p : field.positions()) {
      for (int b = 0; b < 36; ++b) {
        if (field.gain(p, b) > 20.0) selector.excludeView(p, b);
      }
    }
    const NbvResult later = selector.select(field, travel, s.robot, &s.safety);
    EXPECT_DOUBLE_EQ(later.max_gain, BestReachableGain(field, travel, selector));
    EXPECT_LT(later.max_gain, 20.0 + 1e-9);
    EXPECT_GT(later.max_gain, 0.0);
  }
}

TEST(NbvSelector, ReasonsWhenThereIsNoView) {
  Strip s(MovementForm::kMultiply);
  NbvSelector selector{NbvConfig()};
  const NbvResult empty = selector.select(ViewScoringField(s.vsf), s.travel(), s.robot);
  EXPECT_FALSE(empty.best);
  EXPECT_EQ(empty.reason, "no safe view");
  const ViewScoringField field = s.field();
  const NbvResult unreachable = selector.select(field, TravelDistanceMap(), s.robot);
  EXPECT_FALSE(unreachable.best);
  EXPECT_EQ(unreachable.reason, "no reachable view");
  EXPECT_EQ(unreachable.views_unreachable, field.positions().size() * 36);
  // Default min_view_score 1 with views worth 10 * L: reachable and good.
  EXPECT_TRUE(selector.select(field, s.travel(), s.robot).best);
  NbvConfig picky;
  picky.min_view_score = 100.0;
  const NbvResult low = NbvSelector(picky).select(field, s.travel(), s.robot);
  EXPECT_FALSE(low.best);
  EXPECT_NE(low.reason.find("no view with score >= min_view_score 100 (best "), std::string::npos)
      << low.reason;
  NbvConfig far_only;
  far_only.min_goal_distance_m = 100.0;
  const NbvResult close = NbvSelector(far_only).select(field, s.travel(), s.robot);
  EXPECT_FALSE(close.best);
  EXPECT_NE(close.reason.find("min_goal_distance_m"), std::string::npos) << close.reason;
}

TEST(NbvConfig, ValidateNamesTheField) {
  EXPECT_TRUE(NbvConfig().validate().ok());
  NbvConfig c;
  c.blacklist_radius_m = -1.0;
  EXPECT_NE(c.validate().message().find("blacklist_radius_m"), std::string::npos);
  c = NbvConfig();
  c.min_view_score = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(c.validate().message().find("min_view_score"), std::string::npos);
  c = NbvConfig();
  c.min_frontier_cells = 0;
  EXPECT_NE(c.validate().message().find("min_frontier_cells"), std::string::npos);
  c = NbvConfig();
  c.frontier_reach_m = 0.0;
  EXPECT_NE(c.validate().message().find("frontier_reach_m"), std::string::npos);
}

}  // namespace
}  // namespace asu::planner
