#include "asu_planner/exploration_planner.h"

#include <cassert>
#include <cmath>
#include <limits>

#include "asu_core/timing.h"
#include "number_text.h"

namespace asu::planner {

namespace {

constexpr double kTwoPi = 6.283185307179586;

InfoWeights WeightsFor(const ExplorationConfig& c) {
  InfoWeights w = c.weights;
  if (c.objective == Objective::kOccupancyOnly) w.alpha = 0.0;
  if (c.objective == Objective::kSemanticOnly) w.beta = 0.0;
  return w;
}

// The field scores with the objective's weights.
VsfConfig VsfFor(const ExplorationConfig& c) {
  VsfConfig v = c.vsf;
  v.weights = WeightsFor(c);
  return v;
}

NbvConfig NbvFor(const ExplorationConfig& c) {
  NbvConfig n = c.nbv;
  n.strategy = c.objective == Objective::kNearestFrontier ? NbvStrategy::kNearestFrontier
                                                          : NbvStrategy::kField;
  return n;
}

LatticeConfig LatticeFor(const ExplorationConfig& c) {
  LatticeConfig l = c.lattice;
  l.azimuth_bins = c.vsf.azimuth_bins;
  return l;
}

FollowerConfig FollowerFor(const ExplorationConfig& c) {
  FollowerConfig f = c.follower;
  f.camera_mode = c.lattice.camera_mode;
  f.max_linear_speed_mps = c.lattice.max_linear_speed_mps;
  return f;
}

}  // namespace

ExplorationPlanner::ExplorationPlanner(const ExplorationConfig& config)
    : config_(config),
      info_(4, kDefaultVoxelSizeM),
      semantic_(&info_),
      field_(VsfFor(config)),
      selector_(NbvFor(config)),
      lattice_(LatticeFor(config)),
      follower_(FollowerFor(config)),
      tour_planner_(config.tour) {
  assert(config.validate().ok());
  config_.weights = WeightsFor(config);
}

void ExplorationPlanner::setGeometryCell(const CellIndex& c, std::uint16_t known,
                                         std::uint16_t occupied, std::uint16_t frontier,
                                         float geometry_info_nats) {
  Stopwatch w;
  info_.setGeometry(c, known, occupied, frontier, geometry_info_nats);
  entropy_ms_since_plan_ += w.elapsedMs();
}

void ExplorationPlanner::setSemanticBlock(const SemanticBlockView& block) {
  Stopwatch w;
  semantic_.setBlock(block);
  entropy_ms_since_plan_ += w.elapsedMs();
}

void ExplorationPlanner::removeSemanticBlock(const BlockIndex& index) {
  semantic_.removeBlock(index);
}

void ExplorationPlanner::clearSemantic() { semantic_.clear(); }

void ExplorationPlanner::setObstacleGrid(ObstacleGrid grid, double stamp_s) {
  pending_grid_ = std::move(grid);
  grid_pending_ = true;
  grid_stamp_s_ = stamp_s;
}

void ExplorationPlanner::rebuildSafety() {
  ObstacleGrid grid = std::move(pending_grid_);
  grid_pending_ = false;
  const double r = config_.start_free_radius_m;
  if (start_xy_m_ && r > 0.0) {
    const GridGeometry& g = grid.geometry;
    const double s = g.resolution_m;
    for (int y = 0; y < g.height; ++y) {
      for (int x = 0; x < g.width; ++x) {
        const double cx = g.originXM() + (x + 0.5) * s, cy = g.originYM() + (y + 0.5) * s;
        std::int8_t& c = grid.cells[static_cast<std::size_t>(y) * g.width + x];
        if (c == kCellUnknown && (Eigen::Vector2d(cx, cy) - *start_xy_m_).norm() <= r) {
          c = kCellFree;
        }
      }
    }
  }
  safety_ = SafetyMap(std::move(grid), config_.safety);
  safety_changed_ = true;
  ++safety_version_;
}

void ExplorationPlanner::setState(PlannerState s, const std::string& reason,
                                  PlannerCommand* cmd) {
  if (status_.state != s || status_.reason != reason) cmd->state_changed = true;
  status_.state = s;
  status_.reason = reason;
}

void ExplorationPlanner::updateTotals() {
  const double frontier =
      config_.vsf.frontier_weight * static_cast<double>(info_.numFrontierVoxels());
  status_.total_information_nats = info_.totalKnownInformation(config_.weights) + frontier;
  // Coverage estimate: known voxels over the volume of the mapped floor's bounding box between
  // min_z_m and max_z_m (the robot cannot know the scene's true extent).
  const GridGeometry& g = safety_.geometry();
  double known = 0.0;
  for (const auto& [index, cell] : info_.cells()) known += cell.known;
  const double voxel_m3 = std::pow(info_.voxelSizeM(), 3);
  const double box_m3 = g.width * g.height * g.resolution_m * g.resolution_m *
                        (config_.vsf.max_z_m - config_.vsf.min_z_m);
  status_.known_voxels = known;
  status_.coverage_fraction = box_m3 > 0.0 ? std::min(1.0, known * voxel_m3 / box_m3) : 0.0;
}

PlannerCommand ExplorationPlanner::step(const Pose2d& pose, double pan_rad, double now_s) {
  PlannerCommand cmd;
  cmd.pan_rad = pan_rad;
  if (finished()) return cmd;
  if (!start_xy_m_) start_xy_m_ = Eigen::Vector2d(pose.x_m, pose.y_m);
  if (grid_pending_) rebuildSafety();
  // No map yet, or stale maps: wait (with the robot at rest).
  if (safety_.empty() || info_.cells().empty()) {
    setState(PlannerState::kWaiting,
             safety_.empty() ? "no obstacle map yet" : "no occupancy information yet", &cmd);
    return cmd;
  }
  if (now_s - grid_stamp_s_ > config_.map_timeout_s &&
      status_.state != PlannerState::kInitialScan) {
    follower_.clear();
    setState(PlannerState::kWaiting, "stale maps: the obstacle map is " +
                                         FixedText(now_s - grid_stamp_s_, 1) + " s old",
             &cmd);
    return cmd;
  }
  if (status_.state == PlannerState::kWaiting) {
    if (config_.initial_scan_rad > 0.0 && status_.nbv_targets == 0) {
      setState(PlannerState::kInitialScan, "", &cmd);
      scan_start_s_ = now_s;
      scan_start_pan_ = pan_rad;
    } else {
      setState(PlannerState::kPlanning, "", &cmd);
    }
  }
  if (status_.state == PlannerState::kInitialScan) {
    // Turn the camera a full circle at the camera rate, in place.
    const double rate = config_.lattice.max_camera_rate_radps;
    const double turned = (now_s - scan_start_s_) * rate;
    if (turned < config_.initial_scan_rad) {
      cmd.pan_rad = scan_start_pan_ + std::min(turned + 0.5, config_.initial_scan_rad);
      return cmd;
    }
    setState(PlannerState::kPlanning, "", &cmd);
  }
  if (status_.state == PlannerState::kMoving || status_.state == PlannerState::kRecovering) {
    const FollowCommand f = follower_.update(pose, pan_rad, now_s);
    cmd.linear_mps = f.linear_mps;
    cmd.angular_radps = f.angular_radps;
    cmd.pan_rad = f.pan_rad;
    switch (f.state) {
      case FollowState::kReached:
        ++status_.nbv_reached;
        if (target_) selector_.excludeView(target_->position, target_->bin);
        setState(PlannerState::kPlanning, "", &cmd);
        break;
      case FollowState::kStuck:
      case FollowState::kRecovering:
        if (status_.state != PlannerState::kRecovering) ++status_.recoveries;
        setState(PlannerState::kRecovering, "stuck on the way to the target: backing off", &cmd);
        return cmd;
      case FollowState::kRecovered:
        if (target_) selector_.blacklist(Eigen::Vector2d(target_->x_m, target_->y_m));
        setState(PlannerState::kPlanning, "", &cmd);
        break;
      case FollowState::kFailed:
        follower_.clear();
        setState(PlannerState::kStuck, "recovery failed: the robot cannot move", &cmd);
        return cmd;
      default:
        if (now_s - last_check_s_ >= config_.replan_check_period_s) {
          last_check_s_ = now_s;
          if (!planStillGood(now_s)) setState(PlannerState::kPlanning, "", &cmd);
        }
        if (status_.state == PlannerState::kMoving) return cmd;
    }
  }
  if (status_.state == PlannerState::kPlanning) replan(pose, pan_rad, now_s, &cmd);
  return cmd;
}

PlannerCommand ExplorationPlanner::replanNow(const Pose2d& pose, double pan_rad, double now_s) {
  PlannerCommand cmd;
  cmd.pan_rad = pan_rad;
  if (!start_xy_m_) start_xy_m_ = Eigen::Vector2d(pose.x_m, pose.y_m);
  if (grid_pending_) rebuildSafety();
  if (finished() || safety_.empty() || info_.cells().empty()) return cmd;
  setState(PlannerState::kPlanning, "", &cmd);
  replan(pose, pan_rad, now_s, &cmd);
  return cmd;
}

bool ExplorationPlanner::planStillGood(double now_s) {
  if (!target_) return false;
  if (now_s - plan_time_s_ > config_.max_plan_age_s) return false;
  if (safety_changed_) {
    // The rest of the path must still be traversable in the newest 2-D map.
    const LatticePlan& p = follower_.plan();
    for (std::size_t i = follower_.progressIndex() + 1; i < p.poses.size(); ++i) {
      if (!safety_.isTraversable(p.poses[i].x_m, p.poses[i].y_m)) return false;
    }
  }
  // New observations made the target worthless: its stored gain now (the field is brought up
  // to date here, incrementally).
  Stopwatch w;
  VsfUpdateStats stats;
  field_.update(info_, info_.takeChanged(), safety_, safety_changed_, &stats);
  safety_changed_ = false;
  entropy_ms_since_plan_ += w.elapsedMs();
  const double gain_now = field_.gain(target_->position, target_->bin);
  return field_.isSafe(target_->position) &&
         gain_now >= config_.worthless_fraction * target_->gain;
}

bool ExplorationPlanner::gainsDiminished(double max_gain, double now_s) {
  status_.max_view_gain_nats = max_gain;
  if (max_gain > status_.peak_view_gain_nats) status_.peak_view_gain_nats = max_gain;
  if (max_gain >= config_.low_gain_fraction * status_.peak_view_gain_nats) valuable_view_s_ = now_s;
  return config_.low_gain_fraction > 0.0 && now_s - valuable_view_s_ >= config_.stall_window_s;
}

ViewCandidate ExplorationPlanner::tourTarget(const std::vector<ViewCandidate>& per_position,
                                             const ViewCandidate& greedy) {
  std::vector<ViewCluster> clusters =
      ClusterViews(per_position, field_, config_.tour, config_.nbv.min_view_score);
  const TourPlan plan = tour_planner_.plan(clusters, safety_, safety_version_, travel_);
  status_.tour_clusters = static_cast<unsigned>(clusters.size());
  status_.tour_length_m = plan.length_m;
  status_.tour_unreachable_arcs = static_cast<unsigned>(plan.unreachable_arcs);
  status_.tour_dijkstra_runs = static_cast<unsigned>(plan.dijkstra_runs);
  tour_.clear();
  for (int i : plan.order) tour_.push_back(std::move(clusters[i]));
  return tour_.empty() ? greedy : BestScoringMember(tour_.front());
}

void ExplorationPlanner::replan(const Pose2d& pose, double pan_rad, double now_s,
                                PlannerCommand* cmd) {
  ++status_.replans;
  StageTimes t;
  t.entropy_ms = entropy_ms_since_plan_;
  entropy_ms_since_plan_ = 0.0;
  Stopwatch w;
  field_.update(info_, info_.takeChanged(), safety_, safety_changed_, &status_.vsf);
  safety_changed_ = false;
  t.vsf_ms = w.elapsedMs();
  updateTotals();
  const Eigen::Vector2d robot(pose.x_m, pose.y_m);
  const double camera_azimuth = WrapAngle(pose.yaw_rad + pan_rad);
  if (status_.total_information_nats < config_.stop_information) {
    follower_.clear();
    status_.stages = t;
    setState(PlannerState::kDone,
             "total remaining information " + FixedText(status_.total_information_nats, 1) +
                 " nats is below stop_information " + FixedText(config_.stop_information, 1),
             cmd);
    return;
  }
  // Stalled: the remaining information hardly fell and the known volume hardly grew over the
  // last stall_window_s.
  information_history_.push_back({now_s, status_.total_information_nats, status_.known_voxels});
  while (information_history_.size() > 1 &&
         now_s - information_history_[1].time_s >= config_.stall_window_s) {
    information_history_.erase(information_history_.begin());
  }
  const HistoryEntry& then = information_history_.front();
  const double info_fall = then.information_nats - status_.total_information_nats;
  const double known_growth = status_.known_voxels - then.known_voxels;
  if (config_.stall_fraction > 0.0 && now_s - then.time_s >= config_.stall_window_s &&
      info_fall < config_.stall_fraction * then.information_nats &&
      known_growth < config_.stall_fraction * then.known_voxels) {
    follower_.clear();
    status_.stages = t;
    setState(PlannerState::kDone,
             "in " + FixedText(now_s - then.time_s) + " s the remaining information (" +
                 FixedText(status_.total_information_nats) + " nats) fell and the known "
                 "volume grew by less than " + FixedText(100.0 * config_.stall_fraction, 1) +
                 "%: what is left is out of reach",
             cmd);
    return;
  }
  const bool tour = config_.nbv_strategy == NbvPolicy::kTour &&
                    config_.objective != Objective::kNearestFrontier;
  std::vector<ViewCandidate> per_position;
  for (int attempt = 0; attempt < config_.max_failed_plans; ++attempt) {
    w.restart();
    travel_ = TravelDistanceMap(safety_, robot, config_.lattice.cell_m);
    const NbvResult nbv =
        selector_.select(field_, travel_, robot, &safety_, tour ? &per_position : nullptr);
    t.nbv_ms += w.elapsedMs();
    if (attempt == 0 && gainsDiminished(nbv.max_gain, now_s)) {
      follower_.clear();
      status_.stages = t;
      target_.reset();
      setState(PlannerState::kDone,
               "for " + FixedText(config_.stall_window_s) +
                   " s no reachable view was worth more than " +
                   FixedText(100.0 * config_.low_gain_fraction, 1) +
                   "% of the best one of the run (" + FixedText(status_.peak_view_gain_nats) +
                   " nats; now " + FixedText(nbv.max_gain) + ")",
               cmd);
      return;
    }
    if (!nbv.best) {
      follower_.clear();
      status_.stages = t;
      target_.reset();
      setState(PlannerState::kDone, nbv.reason, cmd);
      return;
    }
    // The field with the movement term, normalised by its best reachable view (also with the
    // tour, whose target may score less: the A* cost per move stays positive).
    score_max_ = nbv.best->score;
    ViewCandidate goal = *nbv.best;
    if (tour) {
      w.restart();
      goal = tourTarget(per_position, *nbv.best);
      t.tour_ms += w.elapsedMs();
    }
    const ViewScoreFn score = [this](double x_m, double y_m, int bin) {
      const PositionIndex p = field_.positionOf(x_m, y_m);
      return field_.score(field_.gain(p, bin), travel_.distanceM(x_m, y_m));
    };
    w.restart();
    LatticePlan plan;
    const Status s = lattice_.plan(safety_, score, score_max_, robot, camera_azimuth,
                                   Eigen::Vector2d(goal.x_m, goal.y_m), goal.azimuth_rad,
                                   &plan);
    t.astar_ms += w.elapsedMs();
    if (s.ok()) {
      target_ = goal;
      ++status_.nbv_targets;
      failed_plans_ = 0;
      follower_.setPlan(plan, now_s);
      plan_time_s_ = last_check_s_ = now_s;
      status_.stages = t;
      cmd->new_plan = true;
      setState(PlannerState::kMoving, "", cmd);
      // First command of the plan at once.
      const FollowCommand f = follower_.update(pose, pan_rad, now_s);
      cmd->linear_mps = f.linear_mps;
      cmd->angular_radps = f.angular_radps;
      cmd->pan_rad = f.pan_rad;
      return;
    }
    ++status_.plans_failed;
    ++failed_plans_;
    selector_.blacklist(Eigen::Vector2d(goal.x_m, goal.y_m));
  }
  follower_.clear();
  target_.reset();
  status_.stages = t;
  setState(PlannerState::kStuck,
           "no path to any of " + std::to_string(config_.max_failed_plans) +
               " next best views in a row (robot boxed in?)",
           cmd);
}

}  // namespace asu::planner
