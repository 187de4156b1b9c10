// The exploration loop's configuration: the objective (the paper's ablation), the planner's
// states and ExplorationConfig, which holds the configs of every stage the planner owns.
#pragma once

#include <string>

#include "asu_core/status.h"
#include "asu_planner/info_grid.h"
#include "asu_planner/lattice_planner.h"
#include "asu_planner/nbv_selector.h"
#include "asu_planner/path_follower.h"
#include "asu_planner/safety_map.h"
#include "asu_planner/view_clusters.h"
#include "asu_planner/view_scoring_field.h"

namespace asu::planner {

// The information the NBV maximises (the paper's ablation, Section 4): combined (alpha I_sem +
// beta I_geo, the default), occupancy_only (alpha = 0), semantic_only (beta = 0), and classic
// nearest-frontier exploration.
enum class Objective { kCombined, kOccupancyOnly, kSemanticOnly, kNearestFrontier };
const char* ObjectiveName(Objective o);
bool ObjectiveFromName(const std::string& name, Objective* o);

// How the field's objective picks the next target (issue #21): greedy, the argmax of F = G L
// (the paper's NBV), or tour, the best-scoring view of the first cluster of a tour over the
// high-gain view clusters from the robot (tour_planner.h). nearest_frontier ignores it.
enum class NbvPolicy { kGreedy, kTour };
const char* NbvPolicyName(NbvPolicy p);
bool NbvPolicyFromName(const std::string& name, NbvPolicy* p);

enum class PlannerState { kWaiting, kInitialScan, kPlanning, kMoving, kRecovering, kDone, kStuck };
const char* PlannerStateName(PlannerState s);

struct ExplorationConfig {
  Objective objective = Objective::kCombined;
  InfoWeights weights;  // alpha, beta (the objective zeroes one of them)
  VsfConfig vsf;
  SafetyConfig safety;
  NbvConfig nbv;
  NbvPolicy nbv_strategy = NbvPolicy::kGreedy;  // greedy stays the default until the sweep says
  TourConfig tour;                              // nbv_strategy tour
  LatticeConfig lattice;
  FollowerConfig follower;
  double initial_scan_rad = 6.2832;      // camera turn of the initial scan (0 = none)
  double stop_information = 150.0;       // total remaining information (nats) that ends the run
  // The run also ends when, over the last stall_window_s, the remaining information fell by less
  // than stall_fraction of its value AND the known volume grew by less than stall_fraction (the
  // robot neither understands what it has seen better nor discovers more: what is left lies where
  // its camera cannot reach). While a large house is explored the total hardly falls (every new
  // room brings its own information), so the known volume must stall too. stall_fraction 0 = off.
  double stall_window_s = 120.0;
  double stall_fraction = 0.02;
  // Diminishing returns: the run also ends when, for stall_window_s, no view the robot can reach
  // was worth more than low_gain_fraction of the best view it could reach earlier in the run
  // (gain V + I, before the movement term; the peak is usually the first plan's). Late in a run
  // the remaining information still falls as re-observation firms up what was seen, without
  // adding correct labels: the robot crosses the house for scraps. 0 = off.
  double low_gain_fraction = 0.1;
  double worthless_fraction = 0.3;       // replan when the target's gain falls below this share
  double max_plan_age_s = 30.0;          // replan a plan older than this (new maps, new views)
  double replan_check_period_s = 1.0;    // how often the moving robot re-checks its plan
  int max_failed_plans = 5;              // consecutive A* failures before kStuck
  double map_timeout_s = 10.0;           // maps older than this (vs now) are stale: kWaiting
  // Unknown 2-D cells within this distance of the robot's first pose count as free: the robot
  // starts in a clear spot. The camera (1 m up, horizontal) never sees the floor within ~2 m of
  // itself; with asu_occupancy's obstacle_free_max_z_m low, no column near the start is known
  // free and the robot could not leave it. 0 (default) = no such assumption.
  double start_free_radius_m = 0.0;
  Status validate() const;               // names the field
};

}  // namespace asu::planner
