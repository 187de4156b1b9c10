// The planner node's health on /diagnostics: one diagnostic_updater status "<node>: planning"
// every ~diagnostic_period (1 s), with the ASU key convention the telemetry bridge reads
// (src/asu_telemetry/README.md): rate_hz/<input>, latency_ms/<stage>, rejected/<reason>.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <array>
#include <cstdint>
#include <string>

#include "asu_planner/exploration_planner.h"

namespace asu::planner {

enum class PlannerProblem {
  kBadOccupancyInfo,
  kBadObstacleMap,
  kBadSemanticBlock,
  kNoTransform,
  kStaleTransform,
  kCount
};
const char* PlannerProblemKey(PlannerProblem p);

class PlannerDiagnostics {
 public:
  PlannerDiagnostics(ros::NodeHandle nh, ros::NodeHandle nh_private);
  void infoReceived() { ++info_messages_; }
  void gridReceived() { ++grid_messages_; }
  void semanticReceived() { ++semantic_messages_; }
  void problem(PlannerProblem p) { ++problems_[static_cast<int>(p)]; }
  std::uint64_t count(PlannerProblem p) const { return problems_[static_cast<int>(p)]; }
  void setStatus(const PlannerStatusReport& report) { report_ = report; }

 private:
  void produce(diagnostic_updater::DiagnosticStatusWrapper& stat);
  diagnostic_updater::Updater updater_;
  ros::Timer timer_;
  PlannerStatusReport report_;
  std::uint64_t info_messages_ = 0, grid_messages_ = 0, semantic_messages_ = 0;
  std::array<std::uint64_t, static_cast<int>(PlannerProblem::kCount)> problems_{};
  ros::Time last_time_;
  std::uint64_t last_info_ = 0, last_grid_ = 0, last_semantic_ = 0, last_problems_ = 0;
};

}  // namespace asu::planner
