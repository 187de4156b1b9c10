#include "asu_planner/exploration_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace asu::planner {
namespace {

// A 6 m x 6 m room (walls 10 cm thick) whose 2-D map is known free up to x = 5 m (unknown
// beyond); the information grid knows the floor layer of cells and has frontier voxels along
// x = 4.5 m: everything above is unknown.
ObstacleGrid Room() {
  ObstacleGrid g;
  g.geometry.resolution_m = 0.05;
  g.geometry.width = g.geometry.height = 120;
  g.cells.assign(120 * 120, kCellFree);
  for (int y = 0; y < 120; ++y) {
    for (int x = 0; x < 120; ++x) {
      if (x < 2 || y < 2 || x >= 118 || y >= 118) {
        g.cells[y * 120 + x] = kCellOccupied;
      } else if (x >= 100) {
        g.cells[y * 120 + x] = kCellUnknown;
      }
    }
  }
  return g;
}

void FeedRoom(ExplorationPlanner* p, double stamp_s, float geometry_nats = 2.0f) {
  for (int cy = 0; cy < 30; ++cy) {
    for (int cx = 0; cx < 30; ++cx) {
      const std::uint16_t frontier = cx == 22 ? 8 : 0;
      p->setGeometryCell(CellIndex(cx, cy, 0), 64, 16, frontier, geometry_nats);
    }
  }
  p->setObstacleGrid(Room(), stamp_s);
}

// Steps the planner with a unicycle robot for duration_s; returns the largest |v| and |w|.
struct DriveResult {
  double max_v = 0.0, max_w = 0.0;
  bool planned = false;
};
DriveResult Drive(ExplorationPlanner* p, Pose2d* pose, double* pan, double t0, double duration_s) {
  DriveResult r;
  const double dt = 0.1;
  for (double t = t0; t < t0 + duration_s; t += dt) {
    if (std::fmod(t, 1.0) < dt) p->setObstacleGrid(Room(), t);  // the occupancy node's rate
    const PlannerCommand c = p->step(*pose, *pan, t);
    r.planned |= c.new_plan;
    r.max_v = std::max(r.max_v, std::abs(c.linear_mps));
    r.max_w = std::max(r.max_w, std::abs(c.angular_radps));
    pose->yaw_rad += c.angular_radps * dt;
    pose->x_m += c.linear_mps * dt * std::cos(pose->yaw_rad);
    pose->y_m += c.linear_mps * dt * std::sin(pose->yaw_rad);
    const double dpan = WrapAngle(c.pan_rad - *pan);
    *pan = WrapAngle(*pan + std::clamp(dpan, -0.698 * dt, 0.698 * dt));
  }
  return r;
}

TEST(ExplorationPlanner, WaitsWithoutMapsThenScansPlansAndMoves) {
  ExplorationConfig config;
  config.initial_scan_rad = 1.0;
  ExplorationPlanner p(config);
  Pose2d pose{3.0, 3.0, 0.0};
  double pan = 0.0;
  p.step(pose, pan, 0.0);
  EXPECT_EQ(p.state(), PlannerState::kWaiting);
  EXPECT_EQ(p.status().reason, "no obstacle map yet");
  FeedRoom(&p, 0.5);
  p.step(pose, pan, 0.6);
  EXPECT_EQ(p.state(), PlannerState::kInitialScan);
  const DriveResult r = Drive(&p, &pose, &pan, 0.7, 20.0);
  EXPECT_TRUE(r.planned);
  EXPECT_GE(p.status().nbv_targets, 1u);
  EXPECT_LE(r.max_v, config.lattice.max_linear_speed_mps + 1e-9);
  EXPECT_LE(r.max_w, config.follower.max_angular_speed_radps + 1e-9);
  ASSERT_TRUE(p.target());
  EXPECT_TRUE(p.field().isSafe(p.target()->position));
}

TEST(ExplorationPlanner, EveryBaselineRuns) {
  for (Objective o : {Objective::kCombined, Objective::kOccupancyOnly, Objective::kSemanticOnly,
                      Objective::kNearestFrontier}) {
    for (PathMode path : {PathMode::kFieldGuided, PathMode::kDijkstra}) {
      for (CameraMode camera : {CameraMode::kPan, CameraMode::kFixedForward}) {
        ExplorationConfig config;
        config.objective = o;
        config.lattice.path_mode = path;
        config.lattice.camera_mode = camera;
        config.initial_scan_rad = 0.0;
        ExplorationPlanner p(config);
        FeedRoom(&p, 0.0);
        Pose2d pose{3.0, 3.0, 0.0};
        double pan = 0.0;
        const DriveResult r = Drive(&p, &pose, &pan, 0.1, 10.0);
        const std::string what = std::string(ObjectiveName(o)) + "/" + PathModeName(path) + "/" +
                                 CameraModeName(camera);
        EXPECT_TRUE(r.planned) << what << ": " << PlannerStateName(p.state()) << " "
                               << p.status().reason;
        EXPECT_GE(p.plan().poses.size(), 2u) << what;
        if (camera == CameraMode::kFixedForward) {
          EXPECT_NEAR(pan, 0.0, 1e-9) << what;
        }
      }
    }
  }
}

TEST(ExplorationPlanner, StaleMapsStopTheRobotWithAReason) {
  ExplorationConfig config;
  config.initial_scan_rad = 0.0;
  config.map_timeout_s = 2.0;
  ExplorationPlanner p(config);
  FeedRoom(&p, 0.0);
  Pose2d pose{3.0, 3.0, 0.0};
  p.step(pose, 0.0, 0.1);
  const PlannerCommand c = p.step(pose, 0.0, 5.0);  // no new obstacle map for 5 s
  EXPECT_EQ(p.state(), PlannerState::kWaiting);
  EXPECT_NE(p.status().reason.find("stale maps"), std::string::npos) << p.status().reason;
  EXPECT_EQ(c.linear_mps, 0.0);
  EXPECT_EQ(c.angular_radps, 0.0);
}

TEST(ExplorationPlanner, DoneWhenTheRemainingInformationIsBelowTheThreshold) {
  ExplorationConfig config;
  config.initial_scan_rad = 0.0;
  config.stop_information = 150.0;
  ExplorationPlanner p(config);
  // 900 cells x 0.3 x 0.1 nats = 27 nats + 30 x 8 frontier voxels: 267 nats; then without frontiers.
  FeedRoom(&p, 0.0, 0.1f);
  p.step(Pose2d{3.0, 3.0, 0.0}, 0.0, 0.1);
  EXPECT_NE(p.state(), PlannerState::kDone);
  for (int cy = 0; cy < 30; ++cy) p.setGeometryCell(CellIndex(22, cy, 0), 64, 16, 0, 0.1f);
  p.replanNow(Pose2d{3.0, 3.0, 0.0}, 0.0, 0.2);
  EXPECT_EQ(p.state(), PlannerState::kDone);
  EXPECT_NE(p.status().reason.find("below stop_information"), std::string::npos) << p.status().reason;
  EXPECT_TRUE(p.finished());
}

TEST(ExplorationPlanner, DoneWhenTheRemainingInformationStopsFalling) {
  ExplorationConfig config;
  config.initial_scan_rad = 0.0;
  config.stall_window_s = 30.0;
  config.max_plan_age_s = 5.0;  // replans often; the maps never change here
  ExplorationPlanner p(config);
  FeedRoom(&p, 0.0);
  Pose2d pose{3.0, 3.0, 0.0};
  double pan = 0.0;
  Drive(&p, &pose, &pan, 0.1, 25.0);
  EXPECT_FALSE(p.finished()) << p.status().reason;
  Drive(&p, &pose, &pan, 25.1, 30.0);
  EXPECT_EQ(p.state(), PlannerState::kDone);
  EXPECT_NE(p.status().reason.find("out of reach"), std::string::npos) << p.status().reason;
}

TEST(ExplorationPlanner, NotDoneWhileTheKnownVolumeGrows) {
  // A big house: each new room brings as much information as the robot removes, so the total
  // stays flat, but the map grows: the robot is exploring, not stalled.
  ExplorationConfig config;
  config.initial_scan_rad = 0.0;
  config.stall_window_s = 30.0;
  config.max_plan_age_s = 5.0;
  ExplorationPlanner p(config);
  FeedRoom(&p, 0.0);
  Pose2d pose{3.0, 3.0, 0.0};
  double pan = 0.0;
  for (int k = 0; k < 12; ++k) {  // 30 more known cells (+3.3% of the 900) every 5 s
    for (int cy = 0; cy < 30; ++cy) p.setGeometryCell(CellIndex(30 + k, cy, 0), 64, 16, 0, 0.0f);
    Drive(&p, &pose, &pan, 0.1 + 5.0 * k, 5.0);
  }
  EXPECT_FALSE(p.finished()) << p.status().reason;
}

// The room's cells were worth 1000 nats each; then the camera saw them (0.1 nats each, no
// frontier; unknown space is worth nothing here): what is left (27 nats) stays above
// stop_information, every view still scores above min_view_score and the stall rule is off, so
// only the diminishing-gain rule can end the run.
ExplorationPlanner PlannerWhoseRoomWasSeen(double low_gain_fraction, Pose2d* pose, double* pan) {
  ExplorationConfig config;
  config.initial_scan_rad = 0.0;
  config.stall_fraction = 0.0;
  config.stall_window_s = 30.0;
  config.max_plan_age_s = 5.0;
  config.low_gain_fraction = low_gain_fraction;
  config.stop_information = 10.0;
  config.nbv.min_view_score = 0.01;
  config.weights.unknown_voxel_info_nats = 0.0;
  ExplorationPlanner p(config);
  FeedRoom(&p, 0.0, 1000.0f);
  Drive(&p, pose, pan, 0.1, 10.0);
  for (int cy = 0; cy < 30; ++cy) {
    for (int cx = 0; cx < 30; ++cx) p.setGeometryCell(CellIndex(cx, cy, 0), 64, 16, 0, 0.1f);
  }
  return p;
}

TEST(ExplorationPlanner, DoneWhenNoReachableViewIsWorthAShareOfTheBestOne) {
  Pose2d pose{3.0, 3.0, 0.0};
  double pan = 0.0;
  ExplorationPlanner p = PlannerWhoseRoomWasSeen(0.05, &pose, &pan);
  EXPECT_FALSE(p.finished()) << p.status().reason;
  const double peak = p.status().peak_view_gain_nats;
  EXPECT_GT(peak, 0.0);
  Drive(&p, &pose, &pan, 10.1, 20.0);  // less than stall_window_s since the frontier went
  EXPECT_FALSE(p.finished()) << p.status().reason;
  EXPECT_GT(p.status().max_view_gain_nats, 0.0);
  EXPECT_LT(p.status().max_view_gain_nats, 0.05 * peak);
  Drive(&p, &pose, &pan, 30.1, 15.0);
  EXPECT_EQ(p.state(), PlannerState::kDone);
  EXPECT_NE(p.status().reason.find("no reachable view was worth more than 5.0"),
            std::string::npos)
      << p.status().reason;
  EXPECT_EQ(p.status().peak_view_gain_nats, peak);
  EXPECT_GT(p.status().total_information_nats, p.config().stop_information);
}

TEST(ExplorationPlanner, LowGainFractionZeroKeepsExploring) {
  Pose2d pose{3.0, 3.0, 0.0};
  double pan = 0.0;
  ExplorationPlanner p = PlannerWhoseRoomWasSeen(0.0, &pose, &pan);
  Drive(&p, &pose, &pan, 10.1, 60.0);
  EXPECT_FALSE(p.finished()) << p.status().reason;
}

TEST(ExplorationPlanner, NearestFrontierDrivesToTheFrontierUntilNoneIsLeft) {
  // A corridor 12 m x 3 m whose 2-D map is known up to x = 9 m; around the start, frontier voxels
  // of the 3-D map that no view clears (the maps never change here), as the floor and the space
  // above 2 m around every pose the real camera scanned from.
  ObstacleGrid g;
  g.geometry.resolution_m = 0.05;
  g.geometry.width = 240;
  g.geometry.height = 60;
  g.cells.assign(240 * 60, kCellFree);
  for (int y = 0; y < 60; ++y) {
    for (int x = 0; x < 240; ++x) {
      std::int8_t& c = g.cells[y * 240 + x];
      if (x < 2 || y < 2 || x >= 238 || y >= 58) {
        c = kCellOccupied;
      } else if (x >= 180) {
        c = kCellUnknown;
      }
    }
  }
  ExplorationConfig config;
  config.objective = Objective::kNearestFrontier;
  config.initial_scan_rad = 0.0;
  ExplorationPlanner p(config);
  for (int cy = 0; cy < 15; ++cy) {
    for (int cx = 0; cx < 45; ++cx) p.setGeometryCell(CellIndex(cx, cy, 0), 64, 16, 0, 2.0f);
    for (int cx = 3; cx < 13; ++cx) p.setGeometryCell(CellIndex(cx, cy, 5), 64, 0, 8, 0.0f);
  }
  Pose2d pose{1.5, 1.5, 0.0};
  double pan = 0.0, max_x = pose.x_m;
  const double dt = 0.1;
  for (double t = 0.0; t < 200.0 && !p.finished(); t += dt) {
    if (std::fmod(t, 1.0) < dt) p.setObstacleGrid(g, t);
    const PlannerCommand c = p.step(pose, pan, t);
    pose.yaw_rad += c.angular_radps * dt;
    pose.x_m += c.linear_mps * dt * std::cos(pose.yaw_rad);
    pose.y_m += c.linear_mps * dt * std::sin(pose.yaw_rad);
    pan = WrapAngle(pan + std::clamp(WrapAngle(c.pan_rad - pan), -0.698 * dt, 0.698 * dt));
    max_x = std::max(max_x, pose.x_m);
    if (t < 60.0) continue;
    // In the first minute the robot went to the frontier, 2.5 m before it.
    ASSERT_GT(max_x, 6.3) << "nbv reached " << p.status().nbv_reached;
  }
  // It looked at the whole frontier from views near it, then found none left.
  EXPECT_EQ(p.state(), PlannerState::kDone) << p.status().reason;
  EXPECT_NE(p.status().reason.find("frontier cells"), std::string::npos) << p.status().reason;
  EXPECT_GE(p.status().nbv_reached, 2u);
}

TEST(ExplorationPlanner, BoxedInRobotIsStuckOrDoneWithAReasonNeverSpinning) {
  ExplorationConfig config;
  config.initial_scan_rad = 0.0;
  ExplorationPlanner p(config);
  FeedRoom(&p, 0.0);
  // A 2-D map where the robot's surroundings are all obstacles except its own cell.
  ObstacleGrid g = Room();
  for (int y = 40; y < 80; ++y) {
    for (int x = 40; x < 80; ++x) {
      const bool ring = std::hypot(x - 60 + 0.5, y - 60 + 0.5) > 3.0;
      if (ring) g.cells[y * 120 + x] = kCellOccupied;
    }
  }
  p.setObstacleGrid(g, 0.0);
  for (double t = 0.1; t < 5.0 && !p.finished(); t += 0.1) p.step(Pose2d{3.0, 3.0, 0.0}, 0.0, t);
  EXPECT_TRUE(p.finished()) << PlannerStateName(p.state());
  EXPECT_FALSE(p.status().reason.empty());
}

TEST(ExplorationPlanner, TourStrategyTargetsTheBestViewOfTheTourFirstCluster) {
  for (NbvPolicy policy : {NbvPolicy::kGreedy, NbvPolicy::kTour}) {
    ExplorationConfig config;
    config.initial_scan_rad = 0.0;
    config.nbv_strategy = policy;
    ExplorationPlanner p(config);
    FeedRoom(&p, 0.0);
    Pose2d pose{1.0, 1.0, 0.0};
    const PlannerCommand c = p.replanNow(pose, 0.0, 0.1);
    ASSERT_TRUE(c.new_plan) << p.status().reason;
    ASSERT_TRUE(p.target());
    const StageTimes& t = p.status().stages;
    EXPECT_DOUBLE_EQ(t.totalMs(), t.vsf_ms + t.nbv_ms + t.tour_ms + t.astar_ms);
    if (policy == NbvPolicy::kGreedy) {
      EXPECT_TRUE(p.tour().empty());
      EXPECT_EQ(p.status().tour_clusters, 0u);
      EXPECT_EQ(t.tour_ms, 0.0);
      continue;
    }
    ASSERT_FALSE(p.tour().empty());
    EXPECT_EQ(p.status().tour_clusters, p.tour().size());
    EXPECT_GT(p.status().tour_length_m, 0.0);
    EXPECT_EQ(p.status().tour_unreachable_arcs, 0u);
    const ViewCandidate& first = BestScoringMember(p.tour().front());
    EXPECT_TRUE(p.target()->position == first.position);
    EXPECT_EQ(p.target()->bin, first.bin);
    // The frontier lies along x = 4.5 m: the tour's views look at it.
    for (const ViewCluster& cluster : p.tour()) EXPECT_GT(cluster.best.gain, 0.0);
    // Driving on with the tour: targets are reached and the tour is planned again.
    double pan = 0.0;
    const DriveResult r = Drive(&p, &pose, &pan, 0.2, 30.0);
    EXPECT_GE(p.status().nbv_targets, 2u);
    EXPECT_LE(r.max_v, config.lattice.max_linear_speed_mps + 1e-9);
  }
}

TEST(ExplorationConfig, ValidateNamesTheField) {
  ExplorationConfig c;
  EXPECT_TRUE(c.validate().ok());
  c.worthless_fraction = 1.5;
  EXPECT_NE(c.validate().message().find("worthless_fraction"), std::string::npos);
  c = ExplorationConfig();
  c.low_gain_fraction = 1.0;
  EXPECT_NE(c.validate().message().find("low_gain_fraction"), std::string::npos);
  c.low_gain_fraction = -0.1;
  EXPECT_NE(c.validate().message().find("low_gain_fraction"), std::string::npos);
  c = ExplorationConfig();
  c.lattice.azimuth_bins = 12;
  EXPECT_NE(c.validate().message().find("azimuth_bins"), std::string::npos);
  Objective o;
  EXPECT_TRUE(ObjectiveFromName("nearest_frontier", &o));
  EXPECT_EQ(o, Objective::kNearestFrontier);
  EXPECT_FALSE(ObjectiveFromName("curiosity", &o));
  NbvPolicy policy;
  EXPECT_TRUE(NbvPolicyFromName("tour", &policy));
  EXPECT_EQ(policy, NbvPolicy::kTour);
  EXPECT_STREQ(NbvPolicyName(NbvPolicy::kGreedy), "greedy");
  EXPECT_FALSE(NbvPolicyFromName("tsp", &policy));
  c = ExplorationConfig();
  c.tour.gain_fraction = -1.0;
  EXPECT_NE(c.validate().message().find("TourConfig.gain_fraction"), std::string::npos);
}

}  // namespace
}  // namespace asu::planner
