#include "asu_planner/ros/planner_diagnostics.h"

#include <numeric>

namespace asu::planner {

const char* PlannerProblemKey(PlannerProblem p) {
  switch (p) {
    case PlannerProblem::kBadOccupancyInfo: return "rejected/occupancy_info";
    case PlannerProblem::kBadObstacleMap: return "rejected/obstacle_map";
    case PlannerProblem::kBadSemanticBlock: return "rejected/semantic_blocks";
    case PlannerProblem::kNoTransform: return "dropped/no_transform";
    case PlannerProblem::kStaleTransform: return "dropped/stale_transform";
    case PlannerProblem::kCount: break;
  }
  return "?";
}

PlannerDiagnostics::PlannerDiagnostics(ros::NodeHandle nh, ros::NodeHandle nh_private)
    : updater_(nh, nh_private) {
  updater_.setHardwareID("none");
  updater_.add("planning", this, &PlannerDiagnostics::produce);
  timer_ =
      nh.createTimer(ros::Duration(0.1), [this](const ros::TimerEvent&) { updater_.update(); });
}

void PlannerDiagnostics::produce(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  const ros::Time now = ros::Time::now();
  const double dt_s = last_time_.isZero() || now <= last_time_ ? 0.0 : (now - last_time_).toSec();
  auto rate = [dt_s](std::uint64_t count, std::uint64_t before) {
    return dt_s > 0.0 && count >= before ? static_cast<double>(count - before) / dt_s : 0.0;
  };
  stat.add("rate_hz/occupancy_info", rate(info_messages_, last_info_));
  stat.add("rate_hz/obstacle_map", rate(grid_messages_, last_grid_));
  stat.add("rate_hz/semantic_blocks", rate(semantic_messages_, last_semantic_));
  stat.add("latency_ms/entropy", report_.stages.entropy_ms);
  stat.add("latency_ms/vsf", report_.stages.vsf_ms);
  stat.add("latency_ms/nbv", report_.stages.nbv_ms);
  stat.add("latency_ms/tour", report_.stages.tour_ms);
  stat.add("latency_ms/astar", report_.stages.astar_ms);
  for (int i = 0; i < static_cast<int>(PlannerProblem::kCount); ++i) {
    stat.add(PlannerProblemKey(static_cast<PlannerProblem>(i)), problems_[i]);
  }
  stat.add("state", PlannerStateName(report_.state));
  stat.add("nbv_targets", report_.nbv_targets);
  stat.add("nbv_reached", report_.nbv_reached);
  stat.add("total_information_nats", report_.total_information_nats);
  // What the stop rules read: the known volume (stall) and the gains (diminishing returns).
  stat.add("known_voxels", report_.known_voxels);
  stat.add("best_reachable_view_gain_nats", report_.max_view_gain_nats);
  stat.add("peak_view_gain_nats", report_.peak_view_gain_nats);
  // nbv_strategy tour (zero with greedy): the last replanning's tour.
  stat.add("tour_clusters", report_.tour_clusters);
  stat.add("tour_length_m", report_.tour_length_m);
  stat.add("tour_unreachable_arcs", report_.tour_unreachable_arcs);
  const std::uint64_t problems = std::accumulate(problems_.begin(), problems_.end(), std::uint64_t{0});
  using W = diagnostic_updater::DiagnosticStatusWrapper;
  if (report_.state == PlannerState::kStuck) {
    stat.summaryf(W::ERROR, "stuck: %s", report_.reason.c_str());
  } else if (problems > last_problems_) {
    stat.summaryf(W::WARN, "%lu inputs rejected or transforms missing since the last status",
                  static_cast<unsigned long>(problems - last_problems_));
  } else if (report_.state == PlannerState::kWaiting) {
    stat.summaryf(W::WARN, "waiting: %s", report_.reason.c_str());
  } else {
    stat.summaryf(W::OK, "%s%s%s", PlannerStateName(report_.state),
                  report_.reason.empty() ? "" : ": ", report_.reason.c_str());
  }
  last_time_ = now;
  last_info_ = info_messages_;
  last_grid_ = grid_messages_;
  last_semantic_ = semantic_messages_;
  last_problems_ = problems;
}

}  // namespace asu::planner
