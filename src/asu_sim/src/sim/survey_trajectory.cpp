#include "asu_sim/survey_trajectory.h"

#include <cmath>
#include <deque>
#include <random>

#include "asu_sim/navigability.h"
#include "asu_sim/simulator.h"

namespace asu::sim {

Status SurveyConfig::validate() const {
  if (num_frames < 1) return Status::Error("num_frames must be >= 1");
  if (!(step_m > 0.0 && step_m <= 1.0)) return Status::Error("step_m must be in (0, 1]");
  if (!std::isfinite(pan_amplitude_rad)) return Status::Error("pan_amplitude_rad must be finite");
  if (!(pan_period_frames > 0.0)) return Status::Error("pan_period_frames must be > 0");
  if (!(clearance_m >= 0.0)) return Status::Error("clearance_m must be >= 0");
  if (!(min_waypoint_distance_m > 0.0)) return Status::Error("min_waypoint_distance_m must be > 0");
  return Status::Ok();
}

namespace {

// Breadth-first search over 8-connected free cells from start: the parent of every reached cell.
std::vector<int> SearchFrom(const sim::FreeSpaceGrid& grid, int start) {
  std::vector<int> parent(grid.free.size(), -2);
  std::deque<int> queue{start};
  parent[start] = -1;
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    const int cx = c % grid.width, cy = c / grid.width;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = cx + dx, y = cy + dy;
        if ((dx == 0 && dy == 0) || x < 0 || y < 0 || x >= grid.width || y >= grid.height) continue;
        const int n = y * grid.width + x;
        // Diagonal moves only when both side cells are free, so paths never cut corners.
        if (!grid.free[n] || parent[n] != -2) continue;
        if (dx != 0 && dy != 0 && (!grid.free[cy * grid.width + x] || !grid.free[y * grid.width + cx])) continue;
        parent[n] = c;
        queue.push_back(n);
      }
    }
  }
  return parent;
}

}  // namespace

Status MakeSurveyTrajectory(const Scene& scene, const RobotConfig& robot,
                            const SurveyConfig& config, std::vector<SurveyPose>* poses) {
  if (Status s = config.validate(); !s.ok()) return s;
  const sim::FreeSpaceGrid grid =
      sim::BuildFreeSpaceGrid(scene, robot.body_radius_m + config.clearance_m, robot.camera_height_m);
  int sx = 0, sy = 0;
  const Eigen::Vector2d start_m(scene.start_pose.x_m, scene.start_pose.y_m);
  if (!grid.cellOf(start_m, &sx, &sy) || !grid.free[sy * grid.width + sx]) {
    return Status::Error("the scene's start pose is not in free space with clearance " +
                         std::to_string(config.clearance_m) + " m");
  }
  std::mt19937 rng(config.seed);
  std::vector<Eigen::Vector2d> path{start_m};
  double length_m = 0.0;
  const double needed_m = config.step_m * config.num_frames;
  int current = sy * grid.width + sx;
  for (int attempt = 0; length_m < needed_m && attempt < 200; ++attempt) {
    const std::vector<int> parent = SearchFrom(grid, current);
    std::vector<int> candidates;
    const Eigen::Vector2d here = grid.cellCentre(current % grid.width, current / grid.width);
    for (int c = 0; c < static_cast<int>(parent.size()); ++c) {
      if (parent[c] == -2) continue;
      if ((grid.cellCentre(c % grid.width, c / grid.width) - here).norm() >= config.min_waypoint_distance_m) {
        candidates.push_back(c);
      }
    }
    if (candidates.empty()) break;
    const int goal = candidates[std::uniform_int_distribution<std::size_t>(0, candidates.size() - 1)(rng)];
    std::vector<Eigen::Vector2d> leg;
    for (int c = goal; c != current; c = parent[c]) leg.push_back(grid.cellCentre(c % grid.width, c / grid.width));
    for (auto it = leg.rbegin(); it != leg.rend(); ++it) {
      length_m += (*it - path.back()).norm();
      path.push_back(*it);
    }
    current = goal;
  }
  if (path.size() < 2) return Status::Error("no waypoint reachable from the start pose");
  // Resample the polyline every step_m; the heading looks a few steps ahead to stay smooth.
  std::vector<Eigen::Vector2d> samples{path.front()};
  double carried_m = 0.0;
  for (std::size_t i = 1; i < path.size() && static_cast<int>(samples.size()) < config.num_frames; ++i) {
    const Eigen::Vector2d a = path[i - 1], b = path[i];
    const double seg_m = (b - a).norm();
    double t_m = config.step_m - carried_m;
    while (t_m <= seg_m && static_cast<int>(samples.size()) < config.num_frames) {
      samples.push_back(a + (b - a) * (t_m / seg_m));
      t_m += config.step_m;
    }
    carried_m = seg_m - (t_m - config.step_m);
  }
  while (static_cast<int>(samples.size()) < config.num_frames) samples.push_back(samples.back());
  poses->clear();
  double yaw = scene.start_pose.yaw_rad;
  for (int i = 0; i < config.num_frames; ++i) {
    const Eigen::Vector2d ahead = samples[std::min<int>(i + 3, config.num_frames - 1)] - samples[i];
    if (ahead.norm() > 1e-6) yaw = std::atan2(ahead.y(), ahead.x());
    SurveyPose p;
    p.base = {samples[i].x(), samples[i].y(), yaw};
    p.pan_rad = config.pan_amplitude_rad * std::sin(2.0 * M_PI * i / config.pan_period_frames);
    p.T_map_optical = IsometryFromPose2d(p.base) * sim::T_base_pan(robot, p.pan_rad) * sim::T_pan_optical();
    poses->push_back(p);
  }
  return Status::Ok();
}

}  // namespace asu::sim
