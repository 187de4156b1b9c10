// Travel distances from the robot over the traversable 2-D map (SafetyMap::isTraversable):
// Dijkstra on an 8-connected grid of cell_m cells (the A* lattice's cells), the start cell being
// the robot's even when it is not traversable itself (a robot close to a wall may leave it).
// The movement term of the view scoring field and nearest-frontier exploration read it; views
// whose cell cannot be reached get no score.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "asu_planner/safety_map.h"

namespace asu::planner {

// The planning lattice shared by TravelDistanceMap and LatticePlanner: cell_m cells aligned to the
// world origin (cell i covers [i cell_m, (i + 1) cell_m), centre (i + 0.5) cell_m), spanning a
// safety map's bounds. Cell lookups floor x / cell_m + 1e-6: VSF view centres ((j + 0.5) 0.4 m)
// lie exactly on lattice boundaries, and without the nudge rounding would put some in the lower
// cell and some in the upper; with it both classes agree that the view's cell is the upper one.
struct LatticeGrid {
  double cell_m = 0.2;
  int min_cx = 0, min_cy = 0;  // world cell index of local cell (0, 0)
  int width = 0, height = 0;

  static LatticeGrid Covering(const GridGeometry& geometry, double cell_m);
  int size() const { return width * height; }
  // Local row-major index of the cell holding (x, y); false outside the lattice or non-finite.
  bool cellOf(double x_m, double y_m, int* cell) const;
  Eigen::Vector2d centreOf(int cell) const;
};

// Per lattice cell: 1 when its centre is SafetyMap::isTraversable.
std::vector<std::uint8_t> TraversableCells(const SafetyMap& safety, const LatticeGrid& lattice);

// Dijkstra from start over 8-connected moves between cells whose flag is set (the start is
// always allowed): metres (cell_m straight, sqrt(2) cell_m diagonal), +inf unreachable, and each
// cell's predecessor (-1 for the start and unreached cells). Stops once goal is settled when
// goal >= 0. Deterministic: the heap orders ties by cell index. settled_count: cells settled.
void LatticeDijkstra(const LatticeGrid& lattice, const std::vector<std::uint8_t>& traversable,
                     int start, int goal, std::vector<double>* distance_m, std::vector<int>* parent,
                     std::size_t* settled_count = nullptr);

class TravelDistanceMap {
 public:
  TravelDistanceMap() = default;
  // cell_m: lattice resolution (0.2 m); the grid spans the safety map's bounds.
  TravelDistanceMap(const SafetyMap& safety, const Eigen::Vector2d& start_xy_m, double cell_m);

  // Metres along the shortest traversable path to the lattice cell holding (x, y); +inf when
  // unreachable or outside.
  double distanceM(double x_m, double y_m) const;
  bool reachable(double x_m, double y_m) const;
  bool startValid() const { return start_valid_; }  // the start lies inside the map
  const LatticeGrid& lattice() const { return lattice_; }

 private:
  LatticeGrid lattice_;
  bool start_valid_ = false;
  std::vector<float> distance_m_;
};

}  // namespace asu::planner
