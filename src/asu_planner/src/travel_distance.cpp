#include "asu_planner/travel_distance.h"

#include <cassert>
#include <cmath>
#include <functional>
#include <queue>
#include <utility>

namespace asu::planner {
namespace {

// See LatticeGrid: points a hair below a lattice boundary count as on it.
constexpr double kCellNudge = 1e-6;

int LatticeIndex(double v_m, double cell_m) {
  return static_cast<int>(std::floor(v_m / cell_m + kCellNudge));
}

}  // namespace

LatticeGrid LatticeGrid::Covering(const GridGeometry& geometry, double cell_m) {
  assert(cell_m > 0.0);
  LatticeGrid lattice;
  lattice.cell_m = cell_m;
  if (geometry.width <= 0 || geometry.height <= 0) return lattice;
  const double x0 = geometry.originXM(), y0 = geometry.originYM();
  const double x1 = x0 + geometry.width * geometry.resolution_m;
  const double y1 = y0 + geometry.height * geometry.resolution_m;
  lattice.min_cx = LatticeIndex(x0, cell_m);
  lattice.min_cy = LatticeIndex(y0, cell_m);
  // Up to the cell holding the far edge: at worst one column or row beyond the map, whose
  // centres lie outside it and so are never traversable.
  lattice.width = LatticeIndex(x1, cell_m) - lattice.min_cx + 1;
  lattice.height = LatticeIndex(y1, cell_m) - lattice.min_cy + 1;
  return lattice;
}

bool LatticeGrid::cellOf(double x_m, double y_m, int* cell) const {
  if (!std::isfinite(x_m) || !std::isfinite(y_m) || width <= 0) return false;
  const double fx = std::floor(x_m / cell_m + kCellNudge) - min_cx;
  const double fy = std::floor(y_m / cell_m + kCellNudge) - min_cy;
  if (fx < 0 || fy < 0 || fx >= width || fy >= height) return false;
  *cell = static_cast<int>(fy) * width + static_cast<int>(fx);
  return true;
}

Eigen::Vector2d LatticeGrid::centreOf(int cell) const {
  const int cx = cell % width, cy = cell / width;
  return {(min_cx + cx + 0.5) * cell_m, (min_cy + cy + 0.5) * cell_m};
}

std::vector<std::uint8_t> TraversableCells(const SafetyMap& safety, const LatticeGrid& lattice) {
  std::vector<std::uint8_t> traversable(lattice.size(), 0);
  for (int c = 0; c < lattice.size(); ++c) {
    const Eigen::Vector2d p = lattice.centreOf(c);
    traversable[c] = safety.isTraversable(p.x(), p.y());
  }
  return traversable;
}

void LatticeDijkstra(const LatticeGrid& lattice, const std::vector<std::uint8_t>& traversable,
                     int start, int goal, std::vector<double>* distance_m, std::vector<int>* parent,
                     std::size_t* settled_count) {
  const int n = lattice.size();
  distance_m->assign(n, std::numeric_limits<double>::infinity());
  parent->assign(n, -1);
  if (settled_count) *settled_count = 0;
  if (start < 0 || start >= n) return;
  const int w = lattice.width, h = lattice.height;
  const double straight = lattice.cell_m, diagonal = lattice.cell_m * std::sqrt(2.0);
  constexpr int kDx[8] = {1, 0, -1, 0, 1, -1, -1, 1};
  constexpr int kDy[8] = {0, 1, 0, -1, 1, 1, -1, -1};
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  std::vector<std::uint8_t> settled(n, 0);
  (*distance_m)[start] = 0.0;
  heap.push({0.0, start});
  while (!heap.empty()) {
    const auto [d, c] = heap.top();
    heap.pop();
    if (settled[c]) continue;  // a stale entry (lazy deletion)
    settled[c] = 1;
    if (settled_count) ++*settled_count;
    if (c == goal) return;
    const int cx = c % w, cy = c / w;
    for (int k = 0; k < 8; ++k) {
      const int nx = cx + kDx[k], ny = cy + kDy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      const int nc = ny * w + nx;
      if (!traversable[nc] || settled[nc]) continue;
      const double nd = d + (k < 4 ? straight : diagonal);
      if (nd < (*distance_m)[nc]) {
        (*distance_m)[nc] = nd;
        (*parent)[nc] = c;
        heap.push({nd, nc});
      }
    }
  }
}

TravelDistanceMap::TravelDistanceMap(const SafetyMap& safety, const Eigen::Vector2d& start_xy_m,
                                     double cell_m) {
  assert(cell_m > 0.0);
  lattice_ = LatticeGrid::Covering(safety.geometry(), cell_m);
  distance_m_.assign(lattice_.size(), std::numeric_limits<float>::infinity());
  std::size_t grid_index;
  int start = -1;
  start_valid_ = !safety.empty() &&
                 safety.geometry().indexOf(start_xy_m.x(), start_xy_m.y(), &grid_index) &&
                 lattice_.cellOf(start_xy_m.x(), start_xy_m.y(), &start);
  if (!start_valid_) return;
  std::vector<double> distance;
  std::vector<int> parent;
  LatticeDijkstra(lattice_, TraversableCells(safety, lattice_), start, -1, &distance, &parent);
  for (std::size_t i = 0; i < distance.size(); ++i)
    distance_m_[i] = static_cast<float>(distance[i]);
}

double TravelDistanceMap::distanceM(double x_m, double y_m) const {
  int cell;
  if (!lattice_.cellOf(x_m, y_m, &cell)) return std::numeric_limits<double>::infinity();
  return distance_m_[cell];
}

bool TravelDistanceMap::reachable(double x_m, double y_m) const {
  return std::isfinite(distanceM(x_m, y_m));
}

}  // namespace asu::planner
