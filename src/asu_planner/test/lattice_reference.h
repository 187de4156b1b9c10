// The lattice graph of lattice_planner.h written independently of the planner's move table,
// for the optimality tests: the cost of one move between nodes (cell, bin), +inf when it is not
// a move, and an O(N^2) Dijkstra over all nodes.
#pragma once

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "asu_core/transform.h"
#include "asu_planner/lattice_planner.h"
#include "asu_planner/safety_map.h"
#include "asu_planner/travel_distance.h"

namespace asu::planner::test_maps {

inline int BinOf(double azimuth_rad, int bins) {
  const int b = static_cast<int>(std::lround(azimuth_rad / (2 * M_PI / bins))) % bins;
  return b < 0 ? b + bins : b;
}

class Reference {
  static constexpr double kInf = std::numeric_limits<double>::infinity();


 public:
  Reference(const LatticeConfig& c, const SafetyMap& map, ViewScoreFn score, double score_max,
            const Eigen::Vector2d& start)
      : c_(c),
        map_(map),
        score_(std::move(score)),
        score_max_(score_max),
        grid_(LatticeGrid::Covering(map.geometry(), c.cell_m)) {
    grid_.cellOf(start.x(), start.y(), &start_cell_);
  }
  const LatticeGrid& grid() const { return grid_; }
  int nodes() const { return grid_.size() * c_.azimuth_bins; }
  bool traversable(int cell) const {
    const Eigen::Vector2d p = grid_.centreOf(cell);
    return cell == start_cell_ || map_.isTraversable(p.x(), p.y());
  }

  double edgeCost(int from, int to) const {
    const int B = c_.azimuth_bins;
    const double bin_rad = 2 * M_PI / B;
    const int fc = from / B, fb = from % B, tc = to / B, tb = to % B;
    const int dx = tc % grid_.width - fc % grid_.width, dy = tc / grid_.width - fc / grid_.width;
    if (std::abs(dx) > 1 || std::abs(dy) > 1) return kInf;
    const int raw = ((tb - fb) % B + B) % B;
    const int dbin = std::min(raw, B - raw);
    double duration;
    if (dx == 0 && dy == 0) {
      if (dbin != 1) return kInf;
      duration = bin_rad / c_.max_camera_rate_radps;
    } else {
      if (!traversable(tc) || !traversable(fc)) return kInf;
      duration = c_.cell_m * std::hypot(dx, dy) / c_.max_linear_speed_mps;
      if (c_.camera_mode == CameraMode::kPan) {
        if (dbin * bin_rad > c_.max_camera_rate_radps * duration + 1e-9) return kInf;
      } else {
        const double heading = std::atan2(dy, dx);
        if (dbin != 0 || std::abs(WrapAngle(fb * bin_rad - heading)) > bin_rad / 2 + 1e-9) {
          return kInf;
        }
      }
    }
    const Eigen::Vector2d p = grid_.centreOf(tc);
    const double f = std::max(0.0, score_(p.x(), p.y(), tb));
    const double fn = score_max_ > 0 ? std::min(c_.eta, c_.eta * f / score_max_) : 0.0;
    return duration * (c_.eta - c_.field_weight * fn + c_.eta * map_.obstacleCost(p.x(), p.y()));
  }

  // O(N^2) Dijkstra over all nodes, every node pair within one cell tried as a move.
  double optimum(int start, int goal) const {
    const int n = nodes(), B = c_.azimuth_bins;
    std::vector<double> d(n, kInf);
    std::vector<bool> done(n, false);
    d[start] = 0.0;
    for (;;) {
      int u = -1;
      for (int i = 0; i < n; ++i) {
        if (!done[i] && std::isfinite(d[i]) && (u < 0 || d[i] < d[u])) u = i;
      }
      if (u < 0) return kInf;
      if (u == goal) return d[u];
      done[u] = true;
      const int cx = (u / B) % grid_.width, cy = (u / B) / grid_.width;
      for (int ny = cy - 1; ny <= cy + 1; ++ny) {
        for (int nx = cx - 1; nx <= cx + 1; ++nx) {
          if (nx < 0 || ny < 0 || nx >= grid_.width || ny >= grid_.height) continue;
          for (int b = 0; b < B; ++b) {
            const int v = (ny * grid_.width + nx) * B + b;
            const double w = edgeCost(u, v);
            if (d[u] + w < d[v]) d[v] = d[u] + w;
          }
        }
      }
    }
  }

  // Node of a plan pose.
  int nodeOf(double x, double y, double azimuth) const {
    int cell = -1;
    grid_.cellOf(x, y, &cell);
    return cell * c_.azimuth_bins + BinOf(azimuth, c_.azimuth_bins);
  }
  // Cost of a plan's pose sequence under this graph (+inf if some step is not a move).
  double pathCost(const LatticePlan& plan) const {
    double cost = 0.0;
    for (std::size_t i = 1; i < plan.poses.size(); ++i) {
      const auto& a = plan.poses[i - 1];
      const auto& b = plan.poses[i];
      cost += edgeCost(nodeOf(a.x_m, a.y_m, a.azimuth_rad), nodeOf(b.x_m, b.y_m, b.azimuth_rad));
    }
    return cost;
  }

 private:
  LatticeConfig c_;
  const SafetyMap& map_;
  ViewScoreFn score_;
  double score_max_;
  LatticeGrid grid_;
  int start_cell_ = -1;
};

}  // namespace asu::planner::test_maps
