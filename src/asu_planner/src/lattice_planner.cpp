#include "asu_planner/lattice_planner.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>
#include <queue>
#include <utility>

#include "asu_core/timing.h"
#include "asu_core/transform.h"
#include "asu_planner/travel_distance.h"

namespace asu::planner {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;
constexpr int kDx[8] = {1, 0, -1, 0, 1, -1, -1, 1};
constexpr int kDy[8] = {0, 1, 0, -1, 1, 1, -1, -1};

std::string Xy(const Eigen::Vector2d& p) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "(%.2f, %.2f)", p.x(), p.y());
  return buf;
}

// The translations along one of the 8 directions: the azimuth may change by up to max_bins
// bins (pan) within the same duration, the translation's time. Fixed-forward: no change, and
// only from the bins that face the direction.
struct DirectionMoves {
  int dx = 0, dy = 0;
  int max_bins = 0;
  double duration_s = 0.0;
  std::vector<std::uint8_t> allowed_bin;  // per bin: a translation may start from it
};

// The lattice graph of one plan call: its cells, bins, moves and obstacle costs.
class Lattice {
 public:
  Lattice(const LatticeConfig& config, const SafetyMap& safety)
      : grid_(LatticeGrid::Covering(safety.geometry(), config.cell_m)),
        bins_(config.azimuth_bins),
        bin_rad_(kTwoPi / config.azimuth_bins),
        turn_duration_s_(bin_rad_ / config.max_camera_rate_radps),
        traversable_(TraversableCells(safety, grid_)),
        obstacle_cost_(grid_.size()) {
    for (int c = 0; c < grid_.size(); ++c) {
      const Eigen::Vector2d p = grid_.centreOf(c);
      obstacle_cost_[c] = safety.obstacleCost(p.x(), p.y());
    }
    buildMoves(config);
  }

  const LatticeGrid& grid() const { return grid_; }
  int bins() const { return bins_; }
  double binRad() const { return bin_rad_; }
  double turnDurationS() const { return turn_duration_s_; }  // in place, one bin
  std::vector<std::uint8_t>& traversable() { return traversable_; }
  const DirectionMoves& direction(int dir) const { return directions_[dir]; }
  double obstacleCost(int cell) const { return obstacle_cost_[cell]; }
  // Nearest bin of an azimuth (bin b's centre is b * 2 pi / bins, as the VSF's).
  int binOf(double azimuth_rad) const {
    const int b = static_cast<int>(std::lround(WrapAngle(azimuth_rad) / bin_rad_)) % bins_;
    return b < 0 ? b + bins_ : b;
  }
  double azimuthOf(int bin) const { return WrapAngle(bin * bin_rad_); }

 private:
  void buildMoves(const LatticeConfig& config) {
    const double v = config.max_linear_speed_mps, w = config.max_camera_rate_radps;
    const bool forward = config.camera_mode == CameraMode::kFixedForward;
    for (int dir = 0; dir < 8; ++dir) {
      DirectionMoves& m = directions_[dir];
      m.dx = kDx[dir];
      m.dy = kDy[dir];
      m.duration_s = config.cell_m * std::hypot(m.dx, m.dy) / v;
      // The rotation limit: no more bins than the translation's time allows the camera to turn
      // (the nudge keeps an exact multiple, e.g. 2 bins in exactly their time, allowed). Within
      // it the turn never lengthens the move: duration = distance / v_max.
      m.max_bins = forward ? 0 : static_cast<int>(std::floor(m.duration_s * w / bin_rad_ + 1e-9));
      m.max_bins = std::min(m.max_bins, (bins_ - 1) / 2);  // no two changes reach the same bin
      // Fixed-forward: a translation starts (and ends) in a bin nearest to its direction (both
      // when the direction lies halfway, e.g. 45 deg with 10 deg bins).
      const double heading = std::atan2(m.dy, m.dx);
      m.allowed_bin.assign(bins_, 1);
      if (forward) {
        for (int b = 0; b < bins_; ++b) {
          m.allowed_bin[b] = std::abs(WrapAngle(b * bin_rad_ - heading)) <= 0.5 * bin_rad_ + 1e-9;
        }
      }
    }
  }

  LatticeGrid grid_;
  int bins_;
  double bin_rad_;
  double turn_duration_s_;
  std::vector<std::uint8_t> traversable_;
  std::vector<double> obstacle_cost_;
  DirectionMoves directions_[8];
};

// Earliest arrival times, length and duration of a pose sequence: each step takes
// max(distance / v_max, |dtheta| / omega_max).
void TimePoses(const LatticeConfig& config, LatticePlan* plan) {
  plan->length_m = 0.0;
  double t = 0.0;
  auto& poses = plan->poses;
  if (!poses.empty()) poses[0].time_s = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const double d = std::hypot(poses[i].x_m - poses[i - 1].x_m, poses[i].y_m - poses[i - 1].y_m);
    const double turn = std::abs(WrapAngle(poses[i].azimuth_rad - poses[i - 1].azimuth_rad));
    t += std::max(d / config.max_linear_speed_mps, turn / config.max_camera_rate_radps);
    poses[i].time_s = t;
    plan->length_m += d;
  }
  plan->duration_s = t;
}

// A* over (cell, bin) with the field-guided cost; returns the node path start..goal.
Status FieldGuidedSearch(const LatticeConfig& config, Lattice& lattice, const ViewScoreFn& score,
                         double score_max, int start, int goal, LatticePlan* plan,
                         std::vector<int>* path) {
  const LatticeGrid& grid = lattice.grid();
  const int bins = lattice.bins(), w = grid.width, h = grid.height;
  const std::size_t nodes = static_cast<std::size_t>(grid.size()) * bins;
  const double eta = config.eta, kappa = config.field_weight;
  const double omega = config.max_camera_rate_radps;
  const double min_rate = (1.0 - kappa) * eta;
  const int goal_cell = goal / bins, goal_bin = goal % bins;
  using Entry = std::pair<double, int>;  // (key, node or cell)

  // One record per node (one cache access per relaxation); rate: the cost per second of being
  // at the node, eta - kappa F_n + eta f_o.
  struct NodeState {
    double g = std::numeric_limits<double>::infinity();
    double rate = 0.0;
    int parent = -1;
    bool closed = false;
  };
  std::vector<NodeState> state(nodes);
  std::vector<double> cell_min_rate(grid.size(), std::numeric_limits<double>::infinity());
  const auto& traversable = lattice.traversable();
  for (int cell = 0; cell < grid.size(); ++cell) {
    if (!traversable[cell]) continue;
    const Eigen::Vector2d p = grid.centreOf(cell);
    const double obstacle_rate = eta * lattice.obstacleCost(cell);
    for (int bin = 0; bin < bins; ++bin) {
      double f = score(p.x(), p.y(), bin);
      if (!(f > 0.0)) f = 0.0;  // negative or NaN scores count as nothing
      // F_n = eta F / F_max, capped at eta so that every second costs at least (1 - kappa) eta.
      const double fn = score_max > 0.0 ? std::min(eta, eta * f / score_max) : 0.0;
      const double r = eta - kappa * fn + obstacle_rate;
      state[cell * bins + bin].rate = r;
      cell_min_rate[cell] = std::min(cell_min_rate[cell], r);
    }
  }
  // Heuristic: the exact cost to the goal on the 2-D relaxation of the lattice (azimuths
  // dropped, each cell at its cheapest bin's rate), by a backward Dijkstra over the cells; and
  // the azimuth gap to the goal / omega_max at the least rate (1 - kappa) eta. Both are
  // admissible and consistent, and so is their maximum: A* returns the lattice's optimum.
  // Cells that cannot reach the goal get +inf and are never entered.
  std::vector<double> h_xy(grid.size(), std::numeric_limits<double>::infinity());
  {
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    std::vector<std::uint8_t> done(grid.size(), 0);
    h_xy[goal_cell] = 0.0;
    queue.push({0.0, goal_cell});
    while (!queue.empty()) {
      const auto [d, c] = queue.top();
      queue.pop();
      if (done[c]) continue;
      done[c] = 1;
      const int cx = c % w, cy = c / w;
      for (int dir = 0; dir < 8; ++dir) {
        const DirectionMoves& m = lattice.direction(dir);
        const int ux = cx - m.dx, uy = cy - m.dy;  // a move u -> c along dir
        if (ux < 0 || uy < 0 || ux >= w || uy >= h) continue;
        const int u = uy * w + ux;
        if (!traversable[u] || done[u]) continue;
        const double du = d + m.duration_s * cell_min_rate[c];
        if (du < h_xy[u]) {
          h_xy[u] = du;
          queue.push({du, u});
        }
      }
    }
  }
  if (!std::isfinite(h_xy[start / bins])) return Status::Error("no path");
  std::vector<double> h_turn(bins);  // by bin
  for (int b = 0; b < bins; ++b) {
    const int db = std::abs(b - goal_bin);
    h_turn[b] = min_rate * std::min(db, bins - db) * lattice.binRad() / omega;
  }

  // Binary heap with lazy deletion; ties pop the smaller node id first (deterministic).
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  // Relaxes the move node -> next taking duration_s; h_cell: next's cell heuristic.
  const auto relax = [&](double g_node, int node, int next, int next_bin, double duration_s,
                         double h_cell) {
    NodeState& ns = state[next];
    if (ns.closed) return;
    const double ng = g_node + duration_s * ns.rate;
    if (ng < ns.g) {
      ns.g = ng;
      ns.parent = node;
      open.push({ng + std::max(h_cell, h_turn[next_bin]), next});
    }
  };
  state[start].g = 0.0;
  open.push({std::max(h_xy[start / bins], h_turn[start % bins]), start});
  std::size_t expansions = 0;
  while (!open.empty()) {
    const int node = open.top().second;
    open.pop();
    NodeState& ns = state[node];
    if (ns.closed) continue;  // stale entry (lazy deletion)
    if (node == goal) break;
    if (expansions >= config.max_expansions) {
      plan->expansions = expansions;
      return Status::Error("A* gave up after " + std::to_string(expansions) + " expansions");
    }
    ns.closed = true;
    ++expansions;
    const double g_node = ns.g;
    const int cell = node / bins, bin = node % bins;
    const int cx = cell % w, cy = cell / w;
    for (int dir = 0; dir < 8; ++dir) {
      const DirectionMoves& m = lattice.direction(dir);
      const int nx = cx + m.dx, ny = cy + m.dy;
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      const int ncell = ny * w + nx;
      if (!std::isfinite(h_xy[ncell]) || !m.allowed_bin[bin]) continue;  // also untraversable
      const double h_cell = h_xy[ncell];
      for (int dbin = -m.max_bins; dbin <= m.max_bins; ++dbin) {
        int nbin = bin + dbin;
        if (nbin < 0) nbin += bins;
        if (nbin >= bins) nbin -= bins;
        relax(g_node, node, ncell * bins + nbin, nbin, m.duration_s, h_cell);
      }
    }
    const double h_cell = h_xy[cell];  // turning in place by one bin
    const int up = bin + 1 == bins ? 0 : bin + 1, down = bin == 0 ? bins - 1 : bin - 1;
    relax(g_node, node, cell * bins + up, up, lattice.turnDurationS(), h_cell);
    relax(g_node, node, cell * bins + down, down, lattice.turnDurationS(), h_cell);
  }
  plan->expansions = expansions;
  // The loop ends on popping the goal or on an exhausted open list (goal never reached).
  if (!std::isfinite(state[goal].g)) return Status::Error("no path");
  plan->cost = state[goal].g;
  path->clear();
  for (int n = goal; n >= 0; n = state[n].parent) path->push_back(n);
  std::reverse(path->begin(), path->end());
  return Status::Ok();
}

}  // namespace

const char* PathModeName(PathMode m) {
  return m == PathMode::kFieldGuided ? "field_guided" : "dijkstra";
}
const char* CameraModeName(CameraMode m) { return m == CameraMode::kPan ? "pan" : "fixed_forward"; }
bool PathModeFromName(const std::string& name, PathMode* m) {
  for (PathMode c : {PathMode::kFieldGuided, PathMode::kDijkstra}) {
    if (name == PathModeName(c)) {
      *m = c;
      return true;
    }
  }
  return false;
}
bool CameraModeFromName(const std::string& name, CameraMode* m) {
  for (CameraMode c : {CameraMode::kPan, CameraMode::kFixedForward}) {
    if (name == CameraModeName(c)) {
      *m = c;
      return true;
    }
  }
  return false;
}

Status LatticeConfig::validate() const {
  if (!(cell_m >= 0.01 && cell_m <= 5.0)) return Status::Error("cell_m must be in [0.01, 5] m");
  if (azimuth_bins < 4 || azimuth_bins > 720) {
    return Status::Error("azimuth_bins must be in [4, 720]");
  }
  if (!(std::isfinite(eta) && eta > 0.0)) return Status::Error("eta must be finite and > 0");
  if (!(field_weight >= 0.0 && field_weight < 1.0)) {
    return Status::Error("field_weight must be in [0, 1) (kappa >= 1 breaks the A* heuristic)");
  }
  if (!(std::isfinite(max_linear_speed_mps) && max_linear_speed_mps > 0.0)) {
    return Status::Error("max_linear_speed_mps must be finite and > 0");
  }
  if (!(std::isfinite(max_camera_rate_radps) && max_camera_rate_radps > 0.0)) {
    return Status::Error("max_camera_rate_radps must be finite and > 0");
  }
  if (max_expansions < 1) return Status::Error("max_expansions must be at least 1");
  return Status::Ok();
}

LatticePlanner::LatticePlanner(const LatticeConfig& config) : config_(config) {
  assert(config_.validate().ok());
}

Status LatticePlanner::plan(const SafetyMap& safety, const ViewScoreFn& score, double score_max,
                            const Eigen::Vector2d& start_xy_m, double start_azimuth_rad,
                            const Eigen::Vector2d& goal_xy_m, double goal_azimuth_rad,
                            LatticePlan* plan) const {
  const Stopwatch watch;
  *plan = LatticePlan();
  if (safety.empty()) return Status::Error("the safety map is empty");
  if (!std::isfinite(start_azimuth_rad) || !std::isfinite(goal_azimuth_rad)) {
    return Status::Error("start or goal azimuth is not finite");
  }
  if (config_.path_mode == PathMode::kFieldGuided && !score) {
    return Status::Error("field-guided planning needs a view score function");
  }
  Lattice lattice(config_, safety);
  const LatticeGrid& grid = lattice.grid();
  std::size_t grid_index;
  int start_cell, goal_cell;
  if (!safety.geometry().indexOf(start_xy_m.x(), start_xy_m.y(), &grid_index) ||
      !grid.cellOf(start_xy_m.x(), start_xy_m.y(), &start_cell)) {
    return Status::Error("start " + Xy(start_xy_m) + " is outside the map");
  }
  if (!safety.geometry().indexOf(goal_xy_m.x(), goal_xy_m.y(), &grid_index) ||
      !grid.cellOf(goal_xy_m.x(), goal_xy_m.y(), &goal_cell)) {
    return Status::Error("goal " + Xy(goal_xy_m) + " is outside the map");
  }
  // The robot may stand where it should not (close to a wall after a push): it may leave.
  lattice.traversable()[start_cell] = 1;
  if (!lattice.traversable()[goal_cell]) {
    return Status::Error("goal " + Xy(goal_xy_m) + " is not traversable");
  }
  const int bins = lattice.bins();
  const int goal_bin = lattice.binOf(goal_azimuth_rad);
  const double goal_azimuth = lattice.azimuthOf(goal_bin);
  const std::string route = "from " + Xy(start_xy_m) + " to " + Xy(goal_xy_m);

  auto& poses = plan->poses;
  poses.push_back({start_xy_m.x(), start_xy_m.y(), WrapAngle(start_azimuth_rad), 0.0});
  if (config_.path_mode == PathMode::kFieldGuided) {
    std::vector<int> path;
    const int start = start_cell * bins + lattice.binOf(start_azimuth_rad);
    const int goal = goal_cell * bins + goal_bin;
    const Status s =
        FieldGuidedSearch(config_, lattice, score, score_max, start, goal, plan, &path);
    if (!s.ok()) {
      plan->poses.clear();
      plan->plan_ms = watch.elapsedMs();
      return s.message() == "no path" ? Status::Error("no path " + route) : s;
    }
    // The start node is the robot itself (poses[0], exact position and azimuth).
    for (std::size_t i = 1; i < path.size(); ++i) {
      const Eigen::Vector2d p = grid.centreOf(path[i] / bins);
      poses.push_back({p.x(), p.y(), lattice.azimuthOf(path[i] % bins), 0.0});
    }
  } else {
    std::vector<double> distance;
    std::vector<int> parent;
    LatticeDijkstra(grid, lattice.traversable(), start_cell, goal_cell, &distance, &parent,
                    &plan->expansions);
    if (!std::isfinite(distance[goal_cell])) {
      plan->plan_ms = watch.elapsedMs();
      plan->poses.clear();
      return Status::Error("no path " + route);
    }
    std::vector<int> cells;
    for (int c = goal_cell; c >= 0; c = parent[c]) cells.push_back(c);
    std::reverse(cells.begin(), cells.end());
    plan->cost = distance[goal_cell];
    // Azimuths: pan turns toward the goal azimuth as fast as each move allows; fixed-forward
    // looks along each translation (turning in place where the direction changes).
    const bool forward = config_.camera_mode == CameraMode::kFixedForward;
    for (std::size_t i = std::min<std::size_t>(1, cells.size() - 1); i < cells.size(); ++i) {
      const LatticePose prev = poses.back();  // a copy: push_back below may reallocate
      const Eigen::Vector2d p = grid.centreOf(cells[i]);
      const double dx = p.x() - prev.x_m, dy = p.y() - prev.y_m;
      const double d = std::hypot(dx, dy);
      double azimuth = prev.azimuth_rad;
      if (forward) {
        if (d > 1e-9) azimuth = std::atan2(dy, dx);
        if (std::abs(WrapAngle(azimuth - prev.azimuth_rad)) > 1e-9) {
          poses.push_back({prev.x_m, prev.y_m, azimuth, 0.0});  // turn in place first
        }
      } else {
        const double max_turn = config_.max_camera_rate_radps * d / config_.max_linear_speed_mps;
        const double gap = WrapAngle(goal_azimuth - prev.azimuth_rad);
        azimuth = WrapAngle(prev.azimuth_rad + std::clamp(gap, -max_turn, max_turn));
      }
      poses.push_back({p.x(), p.y(), azimuth, 0.0});
    }
    if (std::abs(WrapAngle(goal_azimuth - poses.back().azimuth_rad)) > 1e-9) {
      poses.push_back({poses.back().x_m, poses.back().y_m, goal_azimuth, 0.0});
    }
  }
  if (poses.size() == 1) {  // already at the goal node: the goal pose itself
    const Eigen::Vector2d p = grid.centreOf(goal_cell);
    poses.push_back({p.x(), p.y(), goal_azimuth, 0.0});
  }
  TimePoses(config_, plan);
  plan->plan_ms = watch.elapsedMs();
  return Status::Ok();
}

}  // namespace asu::planner
