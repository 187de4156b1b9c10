#include "asu_core/grid_2d.h"

#include <cmath>
#include <limits>

#include "asu_core/distance_transform.h"

namespace asu {

bool GridGeometry::indexOf(double x_m, double y_m, std::size_t* index) const {
  if (!std::isfinite(x_m) || !std::isfinite(y_m)) return false;
  const double fx = std::floor(x_m / resolution_m) - min_ix;
  const double fy = std::floor(y_m / resolution_m) - min_iy;
  if (fx < 0 || fy < 0 || fx >= width || fy >= height) return false;
  *index = static_cast<std::size_t>(fy) * width + static_cast<std::size_t>(fx);
  return true;
}

float DistanceField::distanceAtM(double x_m, double y_m) const {
  std::size_t i;
  if (!geometry.indexOf(x_m, y_m, &i)) return std::numeric_limits<float>::quiet_NaN();
  return distance_m[i];
}

DistanceField DistanceFieldOf(const ObstacleGrid& grid) {
  DistanceField field;
  field.geometry = grid.geometry;
  std::vector<std::uint8_t> obstacle(grid.cells.size());
  for (std::size_t i = 0; i < obstacle.size(); ++i) obstacle[i] = grid.cells[i] == kCellOccupied;
  field.distance_m =
      EuclideanDistanceTransform(grid.geometry.width, grid.geometry.height, obstacle);
  const float s = static_cast<float>(grid.geometry.resolution_m);
  for (float& d : field.distance_m) d *= s;  // inf stays inf
  return field;
}

}  // namespace asu
