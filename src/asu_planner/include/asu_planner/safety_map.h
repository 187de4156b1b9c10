// The 2-D map the planner moves on: asu_occupancy's obstacle grid (5 cm cells) and its exact
// distance field, with the queries the view scoring field and A* ask: is a point in known free
// space, how far is it from the nearest obstacle, and the Gaussian obstacle cost of the paper
//   f_o(v) = exp(-d(v)^2 / (2 sigma_o^2)),  d = distance to the nearest occupied cell (m).
// Everything is precomputed in the constructor (distance field, known-free mask: both exact
// Euclidean distance transforms, O(cells)); queries read the 5 cm cell holding the point.
// Distances are cell centre to cell centre; the clearance tests (>=) allow 1e-5 m for the float
// field, so a centre exactly at the clearance (e.g. 7 x 0.05 m) counts as safe.
#pragma once

#include <cstdint>
#include <vector>

#include "asu_core/status.h"
#include "asu_core/grid_2d.h"

namespace asu::planner {

struct SafetyConfig {
  double view_clearance_m = 0.35;  // views only where the obstacle distance is at least this
  double robot_radius_m = 0.2;     // the path keeps at least robot_radius_m + path_margin_m
  double path_margin_m = 0.05;
  double obstacle_sigma_m = 0.25;  // sigma_o of f_o
  // A cell counts as free only when every 5 cm cell within this radius is known (not unknown):
  // the robot never plans into space nobody has seen. A disc (centre to centre, a cell exactly
  // on the radius included); beyond the grid counts as unknown.
  double known_radius_m = 0.1;
  Status validate() const;
};

class SafetyMap {
 public:
  SafetyMap() = default;
  SafetyMap(ObstacleGrid grid, const SafetyConfig& config);

  bool empty() const { return grid_.cells.empty(); }
  const GridGeometry& geometry() const { return grid_.geometry; }
  const ObstacleGrid& grid() const { return grid_; }
  const SafetyConfig& config() const { return config_; }

  std::int8_t cellAt(double x_m, double y_m) const;        // kCellUnknown outside the grid
  double obstacleDistanceM(double x_m, double y_m) const;  // +inf without obstacles; NaN outside
  bool isKnownFree(double x_m, double y_m) const;          // free, and its known_radius_m known
  bool isSafeView(double x_m, double y_m) const;           // known free, >= view_clearance_m
  bool isTraversable(double x_m, double y_m) const;        // known free, >= radius + margin
  double obstacleCost(double x_m, double y_m) const;       // f_o in [0, 1]; 1 outside the grid

 private:
  ObstacleGrid grid_;
  DistanceField distance_;
  std::vector<std::uint8_t> known_free_;  // per cell: isKnownFree
  SafetyConfig config_;
};

}  // namespace asu::planner
