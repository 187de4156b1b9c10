#include "asu_planner/safety_map.h"

#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

#include "asu_core/distance_transform.h"

namespace asu::planner {
namespace {

// The distance field is float (metres = cells x float resolution): a centre exactly at the
// clearance (e.g. 7 x 0.05 m) may come out a few 1e-8 m short, and ">=" should still hold.
constexpr double kDistanceToleranceM = 1e-5;

bool PositiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

// Known-free mask: a cell is known free when it is free and no unknown cell centre lies within
// radius_m of its centre. Cells outside the grid are unknown, so the grid is padded with an
// unknown border before the (exact, O(cells)) distance transform of the unknown cells.
std::vector<std::uint8_t> KnownFreeMask(const ObstacleGrid& grid, double radius_m) {
  const int w = grid.geometry.width, h = grid.geometry.height;
  const double s = grid.geometry.resolution_m;
  const double radius_cells = radius_m / s;
  const int pad = static_cast<int>(std::ceil(radius_cells)) + 1;
  const int pw = w + 2 * pad, ph = h + 2 * pad;
  std::vector<std::uint8_t> unknown(static_cast<std::size_t>(pw) * ph, 1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::int8_t c = grid.cells[static_cast<std::size_t>(y) * w + x];
      unknown[static_cast<std::size_t>(y + pad) * pw + x + pad] = c == kCellUnknown;
    }
  }
  const std::vector<float> d_cells = EuclideanDistanceTransform(pw, ph, unknown);
  // Distances are square roots of integers (in cells) stored as float: an unknown cell exactly
  // radius_m away counts as within the radius, hence the small tolerance.
  const double threshold = radius_cells + 1e-4;
  std::vector<std::uint8_t> known_free(static_cast<std::size_t>(w) * h, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      known_free[i] = grid.cells[i] == kCellFree &&
                      d_cells[static_cast<std::size_t>(y + pad) * pw + x + pad] > threshold;
    }
  }
  return known_free;
}

}  // namespace

Status SafetyConfig::validate() const {
  if (!(std::isfinite(view_clearance_m) && view_clearance_m >= 0.0)) {
    return Status::Error("view_clearance_m must be finite and >= 0 m");
  }
  if (!PositiveFinite(robot_radius_m)) return Status::Error("robot_radius_m must be > 0 m");
  if (!(std::isfinite(path_margin_m) && path_margin_m >= 0.0)) {
    return Status::Error("path_margin_m must be finite and >= 0 m");
  }
  if (!PositiveFinite(obstacle_sigma_m)) return Status::Error("obstacle_sigma_m must be > 0 m");
  if (!(std::isfinite(known_radius_m) && known_radius_m >= 0.0 && known_radius_m <= 2.0)) {
    return Status::Error("known_radius_m must be in [0, 2] m");
  }
  return Status::Ok();
}

SafetyMap::SafetyMap(ObstacleGrid grid, const SafetyConfig& config)
    : grid_(std::move(grid)), config_(config) {
  assert(config_.validate().ok());
  assert(grid_.cells.size() ==
         static_cast<std::size_t>(grid_.geometry.width) * grid_.geometry.height);
  distance_ = DistanceFieldOf(grid_);
  known_free_ = KnownFreeMask(grid_, config_.known_radius_m);
}

std::int8_t SafetyMap::cellAt(double x_m, double y_m) const {
  std::size_t i;
  if (!grid_.geometry.indexOf(x_m, y_m, &i)) return kCellUnknown;
  return grid_.cells[i];
}

double SafetyMap::obstacleDistanceM(double x_m, double y_m) const {
  std::size_t i;
  if (!grid_.geometry.indexOf(x_m, y_m, &i)) return std::numeric_limits<double>::quiet_NaN();
  return distance_.distance_m[i];  // float inf stays inf
}

bool SafetyMap::isKnownFree(double x_m, double y_m) const {
  std::size_t i;
  return grid_.geometry.indexOf(x_m, y_m, &i) && known_free_[i];
}

bool SafetyMap::isSafeView(double x_m, double y_m) const {
  std::size_t i;
  return grid_.geometry.indexOf(x_m, y_m, &i) && known_free_[i] &&
         distance_.distance_m[i] >= config_.view_clearance_m - kDistanceToleranceM;
}

bool SafetyMap::isTraversable(double x_m, double y_m) const {
  std::size_t i;
  return grid_.geometry.indexOf(x_m, y_m, &i) && known_free_[i] &&
         distance_.distance_m[i] >=
             config_.robot_radius_m + config_.path_margin_m - kDistanceToleranceM;
}

double SafetyMap::obstacleCost(double x_m, double y_m) const {
  std::size_t i;
  if (!grid_.geometry.indexOf(x_m, y_m, &i)) return 1.0;
  const double d = distance_.distance_m[i];
  if (!std::isfinite(d)) return 0.0;
  const double sigma = config_.obstacle_sigma_m;
  return std::exp(-d * d / (2.0 * sigma * sigma));
}

}  // namespace asu::planner
