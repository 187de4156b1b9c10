// The paper's Algorithm 1 as one ROS-free object, shared by the ROS node and asu_bench: it owns
// the information grid (geometry + semantics), the 2-D safety map, the view scoring field, the
// NBV selector, the lattice A* and the path follower, and is stepped with the robot's pose and
// the time. The caller feeds maps as they arrive (setGeometryCell / setSemanticBlock /
// setObstacleGrid) and sends the returned command to the robot.
//
// States: kWaiting (no map yet, or maps stale) -> kInitialScan (the camera turns a full circle
// in place: the paper's "few random scans") -> kPlanning (VSF update, NBV, A*) -> kMoving
// (following; replans when the target is reached, when the path becomes untraversable in a new
// 2-D map, when the target's gain fell below worthless_fraction of its gain at selection, or
// when the plan is older than max_plan_age_s) -> ... -> kDone (the total remaining information
// fell below stop_information, or no safe reachable view scores min_view_score) or kStuck (the
// robot is boxed in: no plan to any candidate after max_failed_plans attempts, or a recovery
// failed). kRecovering while the follower backs off and turns after getting stuck; the target
// is blacklisted afterwards.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "asu_core/status.h"
#include "asu_core/transform.h"
#include "asu_core/grid_2d.h"
#include "asu_planner/exploration_config.h"
#include "asu_planner/info_grid.h"
#include "asu_planner/lattice_planner.h"
#include "asu_planner/nbv_selector.h"
#include "asu_planner/path_follower.h"
#include "asu_planner/safety_map.h"
#include "asu_planner/semantic_info.h"
#include "asu_planner/tour_planner.h"
#include "asu_planner/travel_distance.h"
#include "asu_planner/view_scoring_field.h"

namespace asu::planner {

struct StageTimes {
  double entropy_ms = 0.0;  // information grid updates since the last plan
  double vsf_ms = 0.0;
  double nbv_ms = 0.0;      // travel distances + selection
  double tour_ms = 0.0;     // nbv_strategy tour: clusters, their travel distances, the tour
  double astar_ms = 0.0;
  double totalMs() const { return vsf_ms + nbv_ms + tour_ms + astar_ms; }  // one replanning
};

struct PlannerStatusReport {
  PlannerState state = PlannerState::kWaiting;
  std::string reason;  // why waiting / done / stuck; empty otherwise
  double total_information_nats = 0.0;
  double coverage_fraction = 0.0;
  double known_voxels = 0.0;  // voxels the information grid knows (observed volume)
  double max_view_gain_nats = 0.0;   // the best reachable view's gain at the last NBV selection
  double peak_view_gain_nats = 0.0;  // the largest max_view_gain_nats of the run
  StageTimes stages;   // of the last replanning
  unsigned nbv_targets = 0, nbv_reached = 0, plans_failed = 0, recoveries = 0;
  unsigned replans = 0;  // replannings so far (each sets stages)
  // nbv_strategy tour, at the last replanning: clusters in the tour, its length from the robot
  // (finite arcs) and its arcs without a path; lattice Dijkstra runs (rows not in the cache).
  unsigned tour_clusters = 0, tour_unreachable_arcs = 0, tour_dijkstra_runs = 0;
  double tour_length_m = 0.0;
  VsfUpdateStats vsf;
};

struct PlannerCommand {
  double linear_mps = 0.0;
  double angular_radps = 0.0;
  double pan_rad = 0.0;     // camera pan target relative to base_link
  bool new_plan = false;    // a plan was made in this step (publish nbv, path, vsf)
  bool state_changed = false;
};

class ExplorationPlanner {
 public:
  explicit ExplorationPlanner(const ExplorationConfig& config);  // must validate() (asserted)

  // --- maps ---
  void setGeometryCell(const CellIndex& c, std::uint16_t known, std::uint16_t occupied,
                       std::uint16_t frontier, float geometry_info_nats);
  void setSemanticBlock(const SemanticBlockView& block);
  void removeSemanticBlock(const BlockIndex& index);
  void clearSemantic();
  // The 2-D map; the safety map is rebuilt from it at the next step().
  void setObstacleGrid(ObstacleGrid grid, double stamp_s);

  // --- the loop ---
  // pose: base_link in map; pan_rad: current camera pan; now_s: the same clock as the stamps.
  PlannerCommand step(const Pose2d& pose, double pan_rad, double now_s);

  // Plans now (field update, NBV, A*), whatever the state, unless finished: what step() does
  // when a replanning is due. For benchmarks that time one replanning at chosen moments.
  PlannerCommand replanNow(const Pose2d& pose, double pan_rad, double now_s);

  const PlannerStatusReport& status() const { return status_; }
  PlannerState state() const { return status_.state; }
  bool finished() const {
    return status_.state == PlannerState::kDone || status_.state == PlannerState::kStuck;
  }
  const std::optional<ViewCandidate>& target() const { return target_; }
  const LatticePlan& plan() const { return follower_.plan(); }
  const ViewScoringField& field() const { return field_; }
  const TravelDistanceMap& travel() const { return travel_; }
  const InfoGrid& info() const { return info_; }
  const SafetyMap& safety() const { return safety_; }
  const NbvSelector& selector() const { return selector_; }
  const ExplorationConfig& config() const { return config_; }
  double fieldScoreMax() const { return score_max_; }
  // nbv_strategy tour: the clusters of the last replanning in tour order (empty otherwise).
  const std::vector<ViewCluster>& tour() const { return tour_; }

 private:
  void setState(PlannerState s, const std::string& reason, PlannerCommand* cmd);
  void replan(const Pose2d& pose, double pan_rad, double now_s, PlannerCommand* cmd);
  bool planStillGood(double now_s);
  // Records the best reachable gain of this selection; true when none has been worth
  // low_gain_fraction of the run's peak for stall_window_s.
  bool gainsDiminished(double max_gain, double now_s);
  void updateTotals();
  // The tour's target: the best-scoring view of the tour's first cluster; greedy when there is
  // no cluster.
  ViewCandidate tourTarget(const std::vector<ViewCandidate>& per_position,
                           const ViewCandidate& greedy);

  ExplorationConfig config_;
  InfoGrid info_;
  SemanticInfoLayer semantic_;
  void rebuildSafety();
  SafetyMap safety_;
  ObstacleGrid pending_grid_;
  bool grid_pending_ = false;
  bool safety_changed_ = false;
  std::optional<Eigen::Vector2d> start_xy_m_;
  ViewScoringField field_;
  NbvSelector selector_;
  LatticePlanner lattice_;
  PathFollower follower_;
  TravelDistanceMap travel_;
  TourPlanner tour_planner_;
  std::vector<ViewCluster> tour_;
  std::uint64_t safety_version_ = 0;  // counts 2-D maps (the tour's distance cache)
  PlannerStatusReport status_;
  std::optional<ViewCandidate> target_;
  double score_max_ = 0.0;
  double grid_stamp_s_ = -1.0;
  double entropy_ms_since_plan_ = 0.0;
  double scan_start_s_ = 0.0, scan_start_pan_ = 0.0;
  double plan_time_s_ = 0.0, last_check_s_ = 0.0;
  int failed_plans_ = 0;
  struct HistoryEntry {
    double time_s, information_nats, known_voxels;
  };
  std::vector<HistoryEntry> information_history_;  // per replanning
  // When a reachable view last had a gain of at least low_gain_fraction of the run's peak.
  double valuable_view_s_ = 0.0;
};

}  // namespace asu::planner
