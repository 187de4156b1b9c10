#include "asu_planner/exploration_config.h"

#include <cmath>

namespace asu::planner {

namespace {

Status Bad(const std::string& field, const std::string& why) {
  return Status::Error("ExplorationConfig." + field + " " + why);
}

}  // namespace

const char* ObjectiveName(Objective o) {
  switch (o) {
    case Objective::kCombined: return "combined";
    case Objective::kOccupancyOnly: return "occupancy_only";
    case Objective::kSemanticOnly: return "semantic_only";
    case Objective::kNearestFrontier: return "nearest_frontier";
  }
  return "?";
}

bool ObjectiveFromName(const std::string& name, Objective* o) {
  for (Objective c : {Objective::kCombined, Objective::kOccupancyOnly, Objective::kSemanticOnly,
                      Objective::kNearestFrontier}) {
    if (name == ObjectiveName(c)) {
      *o = c;
      return true;
    }
  }
  return false;
}

const char* NbvPolicyName(NbvPolicy p) {
  switch (p) {
    case NbvPolicy::kGreedy: return "greedy";
    case NbvPolicy::kTour: return "tour";
  }
  return "?";
}

bool NbvPolicyFromName(const std::string& name, NbvPolicy* p) {
  for (NbvPolicy c : {NbvPolicy::kGreedy, NbvPolicy::kTour}) {
    if (name == NbvPolicyName(c)) {
      *p = c;
      return true;
    }
  }
  return false;
}

const char* PlannerStateName(PlannerState s) {
  switch (s) {
    case PlannerState::kWaiting: return "waiting";
    case PlannerState::kInitialScan: return "initial_scan";
    case PlannerState::kPlanning: return "planning";
    case PlannerState::kMoving: return "moving";
    case PlannerState::kRecovering: return "recovering";
    case PlannerState::kDone: return "done";
    case PlannerState::kStuck: return "stuck";
  }
  return "?";
}

Status ExplorationConfig::validate() const {
  if (Status s = weights.validate(); !s.ok()) return s;
  if (Status s = vsf.validate(); !s.ok()) return s;
  if (Status s = safety.validate(); !s.ok()) return s;
  if (Status s = nbv.validate(); !s.ok()) return s;
  if (Status s = tour.validate(); !s.ok()) return s;
  if (Status s = lattice.validate(); !s.ok()) return s;
  if (Status s = follower.validate(); !s.ok()) return s;
  if (lattice.azimuth_bins != vsf.azimuth_bins) {
    return Bad("lattice.azimuth_bins", "must equal vsf.azimuth_bins");
  }
  if (!(initial_scan_rad >= 0.0) || !std::isfinite(initial_scan_rad)) {
    return Bad("initial_scan_rad", "must be >= 0");
  }
  if (!std::isfinite(stop_information) || stop_information < 0.0) {
    return Bad("stop_information", "must be >= 0");
  }
  if (!(worthless_fraction >= 0.0 && worthless_fraction < 1.0)) {
    return Bad("worthless_fraction", "must be in [0, 1)");
  }
  if (!(max_plan_age_s > 0.0) || !std::isfinite(max_plan_age_s)) {
    return Bad("max_plan_age_s", "must be > 0");
  }
  if (!(replan_check_period_s > 0.0) || !std::isfinite(replan_check_period_s)) {
    return Bad("replan_check_period_s", "must be > 0");
  }
  if (max_failed_plans < 1) return Bad("max_failed_plans", "must be >= 1");
  if (!(stall_window_s > 0.0) || !std::isfinite(stall_window_s)) {
    return Bad("stall_window_s", "must be > 0");
  }
  if (!(stall_fraction >= 0.0 && stall_fraction < 1.0)) {
    return Bad("stall_fraction", "must be in [0, 1)");
  }
  if (!(low_gain_fraction >= 0.0 && low_gain_fraction < 1.0)) {
    return Bad("low_gain_fraction", "must be in [0, 1)");
  }
  if (!(map_timeout_s > 0.0)) return Bad("map_timeout_s", "must be > 0");
  if (!(start_free_radius_m >= 0.0 && start_free_radius_m <= 5.0)) {
    return Bad("start_free_radius_m", "must be in [0, 5] m");
  }
  return Status::Ok();
}

}  // namespace asu::planner
