#include "asu_planner/path_follower.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace asu::planner {
namespace {

constexpr double kDt = 0.05;

// A kinematic unicycle with a rate-limited pan joint. blocked(pose) rejects a new position (the
// robot pushes against something: it keeps its position but still turns); frozen ignores every
// command.
struct Sim {
  Pose2d pose;
  double pan_rad = 0.0;
  double pan_rate_radps = 1.5;
  bool frozen = false;
  std::function<bool(const Pose2d&)> blocked;

  void step(const FollowCommand& cmd) {
    if (frozen) return;
    Pose2d next = pose;
    next.x_m += cmd.linear_mps * std::cos(pose.yaw_rad) * kDt;
    next.y_m += cmd.linear_mps * std::sin(pose.yaw_rad) * kDt;
    next.yaw_rad = WrapAngle(pose.yaw_rad + cmd.angular_radps * kDt);
    if (blocked && blocked(next)) {
      next.x_m = pose.x_m;
      next.y_m = pose.y_m;
    }
    pose = next;
    const double step = pan_rate_radps * kDt;
    pan_rad += std::clamp(cmd.pan_rad - pan_rad, -step, step);
  }
};

struct SimRun {
  std::vector<FollowState> states;  // per tick
  std::vector<FollowCommand> commands;
  std::vector<Pose2d> poses;  // before each tick
  double end_s = 0.0;
};

// Runs until a terminal state (reached, recovered, failed) or the time limit; every command
// is checked against the limits.
SimRun Simulate(PathFollower* follower, Sim* sim, double limit_s,
                const std::function<void(const FollowCommand&, const Sim&)>& check = nullptr) {
  SimRun run;
  const FollowerConfig& c = follower->config();
  for (double t = 0.0; t < limit_s; t += kDt) {
    run.poses.push_back(sim->pose);
    const FollowCommand cmd = follower->update(sim->pose, sim->pan_rad, t);
    EXPECT_LE(std::abs(cmd.linear_mps), c.max_linear_speed_mps + 1e-12);
    EXPECT_LE(std::abs(cmd.angular_radps), c.max_angular_speed_radps + 1e-12);
    EXPECT_LE(std::abs(cmd.pan_rad), c.max_pan_rad + 1e-12);
    EXPECT_EQ(cmd.state, follower->state());
    if (check) check(cmd, *sim);
    run.states.push_back(cmd.state);
    run.commands.push_back(cmd);
    run.end_s = t;
    if (cmd.state == FollowState::kReached || cmd.state == FollowState::kRecovered ||
        cmd.state == FollowState::kFailed) {
      break;
    }
    sim->step(cmd);
  }
  return run;
}

// (0, 0) -> (2, 0) -> (2, 1.6) every 0.2 m; azimuth of pose i from az(i).
LatticePlan LPlan(const std::function<double(int)>& az) {
  LatticePlan plan;
  int i = 0;
  for (int k = 0; k <= 10; ++k, ++i) plan.poses.push_back({0.2 * k, 0.0, az(i), 0.0});
  for (int k = 1; k <= 8; ++k, ++i) plan.poses.push_back({2.0, 0.2 * k, az(i), 0.0});
  return plan;
}

bool Contains(const std::vector<FollowState>& v, FollowState s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(PathFollowerTest, FollowsAnLShapedPlanToTheGoal) {
  FollowerConfig c;
  PathFollower follower(c);
  follower.setPlan(LPlan([](int) { return M_PI / 2; }), 0.0);
  EXPECT_EQ(follower.state(), FollowState::kFollowing);
  Sim sim;
  const SimRun run = Simulate(&follower, &sim, 60.0);
  ASSERT_EQ(run.states.back(), FollowState::kReached);
  EXPECT_FALSE(Contains(run.states, FollowState::kStuck));
  EXPECT_LE(std::hypot(sim.pose.x_m - 2.0, sim.pose.y_m - 1.6), c.goal_tolerance_m);
  EXPECT_LE(std::abs(WrapAngle(sim.pose.yaw_rad + sim.pan_rad - M_PI / 2)),
            c.azimuth_tolerance_rad);
  // 3.6 m at 0.3 m/s is 12 s; turning and slowing down cost a few more, not many.
  EXPECT_GT(run.end_s, 12.0);
  EXPECT_LT(run.end_s, 25.0);
  // It stayed near the path: never further than 0.3 m from the L.
  for (const Pose2d& p : run.poses) {
    const double to_first = std::abs(p.y_m) + std::max(0.0, p.x_m - 2.0) + std::max(0.0, -p.x_m);
    const double to_second =
        std::abs(p.x_m - 2.0) + std::max(0.0, -p.y_m) + std::max(0.0, p.y_m - 1.6);
    EXPECT_LT(std::min(to_first, to_second), 0.3) << p.x_m << " " << p.y_m;
  }
  // Reached holds: zero velocity, the camera kept on the goal azimuth.
  const FollowCommand hold = follower.update(sim.pose, sim.pan_rad, run.end_s + 1.0);
  EXPECT_EQ(hold.state, FollowState::kReached);
  EXPECT_EQ(hold.linear_mps, 0.0);
  EXPECT_EQ(hold.angular_radps, 0.0);
  EXPECT_NEAR(hold.pan_rad, WrapAngle(M_PI / 2 - sim.pose.yaw_rad), 1e-12);
}

TEST(PathFollowerTest, PanFollowsThePlanAzimuths) {
  FollowerConfig c;
  c.max_pan_rad = 2.0;
  PathFollower follower(c);
  const auto az = [](int i) { return WrapAngle(0.35 * i); };
  const LatticePlan plan = LPlan(az);
  follower.setPlan(plan, 0.0);
  Sim sim;
  std::size_t last_index = 0;
  int checked = 0;
  std::vector<double> pans;
  const SimRun run = Simulate(&follower, &sim, 60.0, [&](const FollowCommand& cmd, const Sim& s) {
    EXPECT_GE(follower.progressIndex(), last_index);  // progress is monotone
    last_index = follower.progressIndex();
    if (cmd.state != FollowState::kFollowing) return;
    if (std::hypot(s.pose.x_m - 2.0, s.pose.y_m - 1.6) < 0.3) return;  // final turn
    const double expected = std::clamp(
        WrapAngle(plan.poses[follower.progressIndex()].azimuth_rad - s.pose.yaw_rad), -2.0, 2.0);
    EXPECT_NEAR(cmd.pan_rad, expected, 1e-12);
    // The nearest pose really is the nearest (within the plan).
    const auto& p = plan.poses[follower.progressIndex()];
    const double d = std::hypot(p.x_m - s.pose.x_m, p.y_m - s.pose.y_m);
    for (const auto& q : plan.poses) {
      EXPECT_LE(d, std::hypot(q.x_m - s.pose.x_m, q.y_m - s.pose.y_m) + 0.2);
    }
    pans.push_back(cmd.pan_rad);
    ++checked;
  });
  EXPECT_EQ(run.states.back(), FollowState::kReached);
  EXPECT_GT(checked, 100);
  // It ends within the goal tolerance (0.15 m), where the last or the one before is nearest.
  EXPECT_GE(last_index, plan.poses.size() - 2);
  // The target swept through many values (not a constant).
  const auto [lo, hi] = std::minmax_element(pans.begin(), pans.end());
  EXPECT_GT(*hi - *lo, 2.0);
  EXPECT_LE(std::abs(WrapAngle(sim.pose.yaw_rad + sim.pan_rad - az(18))), c.azimuth_tolerance_rad);
}

TEST(PathFollowerTest, FixedForwardKeepsPanZeroAndTurnsTheBase) {
  FollowerConfig c;
  c.camera_mode = CameraMode::kFixedForward;
  PathFollower follower(c);
  follower.setPlan(LPlan([](int) { return M_PI; }), 0.0);  // goal: look back along -x
  Sim sim;
  const SimRun run = Simulate(&follower, &sim, 60.0, [](const FollowCommand& cmd, const Sim&) {
    EXPECT_EQ(cmd.pan_rad, 0.0);
  });
  ASSERT_EQ(run.states.back(), FollowState::kReached);
  EXPECT_EQ(sim.pan_rad, 0.0);
  EXPECT_LE(std::abs(WrapAngle(sim.pose.yaw_rad - M_PI)), c.azimuth_tolerance_rad);
  EXPECT_LE(std::hypot(sim.pose.x_m - 2.0, sim.pose.y_m - 1.6), c.goal_tolerance_m);
}

TEST(PathFollowerTest, FrozenRobotIsStuckThenFailsOnTimeout) {
  FollowerConfig c;
  PathFollower follower(c);
  follower.setPlan(LPlan([](int) { return 0.0; }), 0.0);
  Sim sim;
  sim.frozen = true;
  const SimRun run = Simulate(&follower, &sim, 60.0);
  ASSERT_EQ(run.states.back(), FollowState::kFailed);
  const auto stuck = std::find(run.states.begin(), run.states.end(), FollowState::kStuck);
  ASSERT_NE(stuck, run.states.end());
  EXPECT_EQ(std::count(run.states.begin(), run.states.end(), FollowState::kStuck), 1);
  const double stuck_s = (stuck - run.states.begin()) * kDt;
  EXPECT_NEAR(stuck_s, c.stuck_window_s, 2 * kDt);
  // Following before, recovering (backing off) after, failing after the timeout.
  EXPECT_TRUE(std::all_of(run.states.begin(), stuck,
                          [](FollowState s) { return s == FollowState::kFollowing; }));
  EXPECT_EQ(*(stuck + 1), FollowState::kRecovering);
  EXPECT_LT(run.commands[stuck - run.states.begin() + 1].linear_mps, 0.0);
  EXPECT_NEAR(run.end_s, stuck_s + c.recovery_timeout_s, 2 * kDt);
  EXPECT_EQ(run.commands.back().linear_mps, 0.0);
  EXPECT_EQ(run.commands.back().angular_radps, 0.0);
  // Failed stays failed, with zero commands.
  const FollowCommand after = follower.update(sim.pose, sim.pan_rad, run.end_s + 5.0);
  EXPECT_EQ(after.state, FollowState::kFailed);
  EXPECT_EQ(after.linear_mps, 0.0);
}

TEST(PathFollowerTest, BlockedRobotBacksOffRotatesAndRecovers) {
  FollowerConfig c;
  PathFollower follower(c);
  follower.setPlan(LPlan([](int) { return 0.0; }), 0.0);
  Sim sim;
  sim.blocked = [](const Pose2d& p) { return p.x_m > 1.0; };  // an unseen wall at x = 1
  double x_at_stuck = 0.0, yaw_at_backoff_end = 0.0, min_x_after = 1e9;
  bool backing = false;
  const SimRun run = Simulate(&follower, &sim, 60.0, [&](const FollowCommand& cmd, const Sim& s) {
    if (cmd.state == FollowState::kStuck) x_at_stuck = s.pose.x_m;
    if (cmd.state == FollowState::kRecovering) {
      min_x_after = std::min(min_x_after, s.pose.x_m);
      if (cmd.linear_mps < 0.0) {
        backing = true;
        EXPECT_EQ(cmd.angular_radps, 0.0);
        EXPECT_NEAR(cmd.linear_mps, -c.recovery_backoff_speed_mps, 1e-12);
        yaw_at_backoff_end = s.pose.yaw_rad;
      } else {
        EXPECT_EQ(cmd.linear_mps, 0.0);  // rotating in place
        EXPECT_GT(cmd.angular_radps, 0.0);
      }
    }
  });
  ASSERT_EQ(run.states.back(), FollowState::kRecovered);
  EXPECT_TRUE(backing);
  EXPECT_GT(x_at_stuck, 0.95);
  EXPECT_NEAR(x_at_stuck - min_x_after, c.recovery_backoff_m, 0.03);
  const double turned = std::abs(WrapAngle(sim.pose.yaw_rad - yaw_at_backoff_end));
  EXPECT_NEAR(turned, c.recovery_rotate_rad, 0.1);
  EXPECT_EQ(run.commands.back().linear_mps, 0.0);
  EXPECT_EQ(run.commands.back().angular_radps, 0.0);
  // A new plan starts following again.
  follower.setPlan(LPlan([](int) { return 0.0; }), run.end_s);
  EXPECT_EQ(follower.state(), FollowState::kFollowing);
}

TEST(PathFollowerTest, FollowsPlannerOutputInBothCameraModes) {
  // A plan from the lattice planner around a wall, followed by the unicycle.
  ObstacleGrid grid;
  grid.geometry.resolution_m = 0.05;
  grid.geometry.width = 80;
  grid.geometry.height = 60;
  grid.cells.assign(80 * 60, kCellFree);
  for (int y = 0; y < 40; ++y) {
    for (int x = 38; x < 42; ++x) grid.cells[y * 80 + x] = kCellOccupied;
  }
  SafetyConfig sc;
  sc.known_radius_m = 0.0;
  const SafetyMap map(grid, sc);
  for (CameraMode camera : {CameraMode::kPan, CameraMode::kFixedForward}) {
    LatticeConfig lc;
    lc.camera_mode = camera;
    LatticePlan plan;
    const Status s = LatticePlanner(lc).plan(
        map, [](double, double, int) { return 0.0; }, 0.0, {0.5, 0.5}, 0.0, {3.5, 0.5}, -M_PI / 2,
        &plan);
    ASSERT_TRUE(s.ok()) << s.message();
    FollowerConfig fc;
    fc.camera_mode = camera;
    PathFollower follower(fc);
    follower.setPlan(plan, 0.0);
    Sim sim;
    sim.pose = {0.5, 0.5, 0.0};
    sim.blocked = [&](const Pose2d& p) { return map.cellAt(p.x_m, p.y_m) != kCellFree; };
    const SimRun run = Simulate(&follower, &sim, 120.0);
    EXPECT_EQ(run.states.back(), FollowState::kReached) << CameraModeName(camera);
    EXPECT_LE(
        std::hypot(sim.pose.x_m - plan.poses.back().x_m, sim.pose.y_m - plan.poses.back().y_m),
        fc.goal_tolerance_m);
    EXPECT_LE(std::abs(WrapAngle(sim.pose.yaw_rad + sim.pan_rad + M_PI / 2)),
              fc.azimuth_tolerance_rad);
    // The plan's duration is an estimate: the follower turns while driving and cuts corners
    // (fixed-forward plans turn in place at every corner), but it cannot be much faster.
    EXPECT_GT(run.end_s, 0.5 * plan.duration_s) << CameraModeName(camera);
    EXPECT_LT(run.end_s, 2.0 * plan.duration_s) << CameraModeName(camera);
  }
}

TEST(PathFollowerTest, IdleClearAndBadPoses) {
  PathFollower follower{FollowerConfig()};
  FollowCommand cmd = follower.update({0.0, 0.0, 0.0}, 0.3, 0.0);
  EXPECT_EQ(cmd.state, FollowState::kIdle);
  EXPECT_EQ(cmd.linear_mps, 0.0);
  EXPECT_EQ(cmd.pan_rad, 0.3);           // the camera is held where it is
  follower.setPlan(LatticePlan(), 0.0);  // an empty plan: nothing to follow
  EXPECT_EQ(follower.state(), FollowState::kIdle);
  follower.setPlan(LPlan([](int) { return 0.0; }), 0.0);
  EXPECT_TRUE(follower.hasPlan());
  cmd = follower.update({std::nan(""), 0.0, 0.0}, 0.0, 0.1);
  EXPECT_EQ(cmd.state, FollowState::kFollowing);
  EXPECT_EQ(cmd.linear_mps, 0.0);
  EXPECT_EQ(cmd.angular_radps, 0.0);
  cmd = follower.update({0.0, 0.0, 0.0}, 0.0, 0.2);
  EXPECT_GT(cmd.linear_mps, 0.0);
  follower.clear();
  EXPECT_FALSE(follower.hasPlan());
  cmd = follower.update({0.0, 0.0, 0.0}, 0.0, 0.3);
  EXPECT_EQ(cmd.state, FollowState::kIdle);
  EXPECT_EQ(cmd.linear_mps, 0.0);
}

TEST(PathFollowerTest, NamesAndValidation) {
  EXPECT_STREQ(FollowStateName(FollowState::kRecovered), "recovered");
  EXPECT_STREQ(FollowStateName(FollowState::kStuck), "stuck");
  FollowerConfig c;
  EXPECT_TRUE(c.validate().ok());
  c.recovery_backoff_speed_mps = 1.0;
  EXPECT_NE(c.validate().message().find("recovery_backoff_speed_mps"), std::string::npos);
  c = FollowerConfig();
  c.max_pan_rad = 4.0;
  EXPECT_NE(c.validate().message().find("max_pan_rad"), std::string::npos);
  c = FollowerConfig();
  c.stuck_window_s = 0.0;
  EXPECT_NE(c.validate().message().find("stuck_window_s"), std::string::npos);
}

}  // namespace
}  // namespace asu::planner
