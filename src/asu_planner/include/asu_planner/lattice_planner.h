// Path and camera planned together (paper Section 3.4, eq. 9-10): A* over the lattice
// (x, y, theta) of cell_m cells (0.2 m, half the VSF cell, so that a 1 m doorway always holds a
// traversable column) x the VSF's azimuth bins, theta being the camera azimuth in the map frame.
// The cells are TravelDistanceMap's (LatticeGrid: aligned to the world origin, centres at
// (i + 0.5) cell_m); bin b is centred on b * 2 pi / bins as in the VSF.
//
// Start node: the robot's cell and the bin nearest to its camera azimuth (the start cell is
// allowed even when not traversable: a robot close to a wall may leave it). Goal node: the cell
// holding the goal xy (a VSF view centre lies on a lattice boundary and maps to the upper cell,
// the one TravelDistanceMap::reachable judged) and the goal azimuth's nearest bin.
//
// Moves: to one of the 8 neighbouring cells with theta changing by at most max_bins_per_move
// bins, or turning the camera in place by one bin. max_bins_per_move =
// floor(move_time * max_camera_rate / bin_width), move_time = distance / max_linear_speed (the
// rotation limit: 40 deg/s against 0.3 m/s gives 2 bins straight, 3 diagonally), capped below
// half a turn; within it a translation takes move_time, in place a bin takes
// bin_width / max_camera_rate. Both cells of a translation must be traversable
// (SafetyMap::isTraversable at the centres; the obstacle distance is 1-Lipschitz, so a segment
// between two cells keeps at least the clearance minus half a diagonal).
//
// Cost of a move into node n = duration_s * (eta - kappa * F_n(n) + eta * f_o(n)), where F_n is
// the score of the node's view (score(x, y, bin) at the cell centre) scaled so that the field's
// best view maps to eta (F_n = min(eta, eta * F / F_max); F < 0 or NaN counts as 0), kappa =
// field_weight in [0, 1), f_o at the cell centre. The paper's cost is eta - F + eta f_o with
// eta = 500. score() is called once per node of every traversable cell, up front: the heuristic
// is the exact cost-to-go of the 2-D relaxation (azimuths dropped, each cell at its cheapest
// bin's rate; a backward Dijkstra over the cells), maxed with (1 - kappa) eta |dtheta| /
// omega_max. Both are admissible and consistent, so A* returns the optimum of the lattice.
//
// Path modes: kFieldGuided (the above), kDijkstra (shortest 2-D path over the same cells and
// moves ignoring F and f_o, cost = metres; azimuths assigned afterwards: kPan turns from the
// start azimuth toward the goal azimuth by at most what each move's time allows, then turns in
// place at the goal if needed, so its azimuths are not bin centres except the last).
// Camera modes: kPan (theta free within the limit) and kFixedForward (the camera looks where the
// robot drives; the goal azimuth is reached by turning in place at the end). kFixedForward in
// the A*: a translation keeps its bin and may start only from a bin within half a bin of its
// direction (both neighbours of a 45 deg diagonal with 10 deg bins), so the robot turns in
// place (one bin per move) before changing direction. kFixedForward with kDijkstra: a
// post-process of the shortest path, each translation's azimuth the exact direction of motion,
// with an in-place turn pose wherever the direction changes.
//
// Plan poses: poses[0] is the robot (exact xy and azimuth); the others are cell centres. Times
// are recomputed from the poses: each step takes max(distance / v_max, |dtheta| / omega_max)
// (for lattice moves the move's duration; the first step leaves the exact start).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "asu_core/status.h"
#include "asu_planner/safety_map.h"

namespace asu::planner {

enum class PathMode { kFieldGuided, kDijkstra };
enum class CameraMode { kPan, kFixedForward };
const char* PathModeName(PathMode m);
const char* CameraModeName(CameraMode m);
bool PathModeFromName(const std::string& name, PathMode* m);
bool CameraModeFromName(const std::string& name, CameraMode* m);

struct LatticeConfig {
  double cell_m = 0.2;
  int azimuth_bins = 36;  // the VSF's
  double eta = 500.0;
  double field_weight = 0.9;  // kappa
  double max_linear_speed_mps = 0.3;
  double max_camera_rate_radps = 0.6981;  // 40 deg/s
  std::size_t max_expansions = 2000000;   // A* gives up beyond this (status says so)
  PathMode path_mode = PathMode::kFieldGuided;
  CameraMode camera_mode = CameraMode::kPan;
  Status validate() const;
};

struct LatticePose {
  double x_m = 0.0, y_m = 0.0;  // lattice cell centre (the start: the robot's position)
  double azimuth_rad = 0.0;     // camera azimuth in map (a bin centre; see kDijkstra, poses[0])
  double time_s = 0.0;          // earliest arrival time from the start along the plan
};

struct LatticePlan {
  std::vector<LatticePose> poses;  // start first, goal last (at least two)
  double cost = 0.0;  // what the mode minimised: kFieldGuided the A* cost, kDijkstra metres
  double length_m = 0.0;
  double duration_s = 0.0;     // time_s of the last pose
  std::size_t expansions = 0;  // nodes expanded (kDijkstra: cells settled)
  double plan_ms = 0.0;
};

// The VSF score of a view (x, y of a lattice cell centre, azimuth bin), already including the
// movement term or not as the caller wishes; >= 0.
using ViewScoreFn = std::function<double(double x_m, double y_m, int bin)>;

class LatticePlanner {
 public:
  explicit LatticePlanner(const LatticeConfig& config);  // config must validate() (asserted)

  // Plans from the robot (start xy, current camera azimuth) to the goal view (goal xy, azimuth).
  // score: F per view; score_max: the largest F (for F_n; <= 0 means the field is flat).
  // Errors: start or goal outside the map, goal not traversable, no path, too many expansions,
  // a non-finite azimuth, an empty map, no score function in kFieldGuided (kDijkstra ignores it).
  Status plan(const SafetyMap& safety, const ViewScoreFn& score, double score_max,
              const Eigen::Vector2d& start_xy_m, double start_azimuth_rad,
              const Eigen::Vector2d& goal_xy_m, double goal_azimuth_rad, LatticePlan* plan) const;

  const LatticeConfig& config() const { return config_; }

 private:
  LatticeConfig config_;
};

}  // namespace asu::planner
