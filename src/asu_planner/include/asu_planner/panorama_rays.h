// Geometry of the view scoring field's panorama (view_scoring_field.h): the ray directions, the
// Amanatides-Woo cell traversal ("A Fast Voxel Traversal Algorithm for Ray Tracing", 1987), the
// fine azimuth bins a seen cell is filed under, and the panorama's rays merged into a prefix tree
// of cells. Kept apart from the field so that the traversal can be tested by hand and shared by
// the field and its reference computeViewGain.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace asu::planner {

constexpr int kFineAzimuthBins = 360;  // 1 degree
// A ray crossing a cell over less than this only touches it (a corner or an edge): skipped, so
// that a camera sitting exactly on a cell corner sees the same cells as one a hair away.
constexpr double kMinRaySegmentM = 1e-9;

// Fine bin of an azimuth: floor(azimuth / 1 deg), azimuth taken in [0, 2 pi).
int FineAzimuthBinOf(double azimuth_rad);

// Fine bins whose centre lies within +-half_fov_rad of azimuth_rad: {first, count}, circular
// (first may be negative or count run past the end; index modulo kFineAzimuthBins). A field of
// view of 2 pi or more takes every bin once.
std::pair<int, int> FineAzimuthWindow(double azimuth_rad, double half_fov_rad);
double FineWindowSum(const std::vector<double>& fine, std::pair<int, int> window);

// Unit ray directions of a panorama: azimuths a * 2 pi / n with n = round(2 pi / step), and per
// azimuth elevation_rays rows at the centres of equal slices of the vertical field of view
// (azimuth-major order).
std::vector<Eigen::Vector3d> PanoramaDirections(double azimuth_step_rad, double vertical_fov_rad,
                                                int elevation_rays);

// Visits the cells (edge cell_m, cell (i, j, k) covering [i, i + 1) x ... in cell units) that a
// ray from origin_cells (in cell units) along the unit direction dir crosses up to max_range_m:
// visit(cell, t_enter_m, t_exit_m) for each cell crossed over at least kMinRaySegmentM, in order;
// visit returns false to stop. Ties between axes step x, then y, then z.
template <typename Visit>
void TraceCells(const Eigen::Vector3d& origin_cells, const Eigen::Vector3d& dir, double cell_m,
                double max_range_m, Visit&& visit) {
  Eigen::Vector3i c(static_cast<int>(std::floor(origin_cells.x())),
                    static_cast<int>(std::floor(origin_cells.y())),
                    static_cast<int>(std::floor(origin_cells.z())));
  double t_max[3], t_delta[3];
  int step[3];
  for (int k = 0; k < 3; ++k) {
    const double frac = origin_cells[k] - c[k];
    if (dir[k] > 0.0) {
      step[k] = 1;
      t_delta[k] = cell_m / dir[k];
      t_max[k] = (1.0 - frac) * t_delta[k];
    } else if (dir[k] < 0.0) {
      step[k] = -1;
      t_delta[k] = -cell_m / dir[k];
      t_max[k] = frac * t_delta[k];
    } else {
      step[k] = 0;
      t_delta[k] = t_max[k] = std::numeric_limits<double>::infinity();
    }
  }
  double t = 0.0;
  while (t < max_range_m) {
    int k = 0;
    if (t_max[1] < t_max[k]) k = 1;
    if (t_max[2] < t_max[k]) k = 2;
    const double t_exit = std::min(t_max[k], max_range_m);
    if (t_exit - t >= kMinRaySegmentM &&
        !visit(static_cast<const Eigen::Vector3i&>(c), t, t_exit)) {
      return;
    }
    t = t_max[k];
    c[k] += step[k];
    t_max[k] += t_delta[k];
  }
}

// The cells of a panorama's rays as a prefix tree: rays that cross the same cells up to some
// point share those nodes, so a node is one (ray prefix, cell). Nodes are in depth-first
// pre-order, and skip[i] is the first node after i's subtree. Walking i = 0, 1, ... and jumping
// to skip[i] at an opaque cell visits exactly the cells the rays reach when each ray stops at
// its first opaque cell (counted): the same as tracing every ray, but the cells near the camera,
// which hundreds of rays cross, are looked at once.
struct PanoramaTree {
  std::vector<Eigen::Vector3i> cell;    // relative to the camera's cell
  std::vector<std::uint8_t> counted;    // a ray of the node leaves the cell beyond min_range_m
  std::vector<std::uint16_t> fine_bin;  // FineAzimuthBinOf the cell centre from the camera
  std::vector<std::uint32_t> skip;
  // One node per distinct cell that some node does not count (within min_range_m): reached
  // through such a node the cell is not in a position's seen list, yet if it turns transparent
  // the rays through it go on.
  std::vector<std::uint32_t> near;
  std::size_t ray_steps = 0;  // cells over all rays, before merging
};

// Traces dirs from offset_cells (in [0, 1)^3: the camera within its cell (0, 0, 0)) up to
// max_range_m; a ray ends before the first cell whose z lies outside [min_z_cell, max_z_cell]
// (relative to the camera's cell).
PanoramaTree BuildPanoramaTree(const Eigen::Vector3d& offset_cells,
                               const std::vector<Eigen::Vector3d>& dirs, double cell_m,
                               double min_range_m, double max_range_m, int min_z_cell,
                               int max_z_cell);

// The reference for the tree: the distinct cells the rays of dirs count when traced one by one,
// each ray ending after the first cell for which opaque(cell) holds, in order of first count.
// Cells, z band and origin in the same frame (here the origin need not lie in cell 0).
template <typename Opaque>
std::vector<Eigen::Vector3i> TracePanorama(const Eigen::Vector3d& origin_cells,
                                           const std::vector<Eigen::Vector3d>& dirs, double cell_m,
                                           double min_range_m, double max_range_m, int min_z_cell,
                                           int max_z_cell, Opaque&& opaque) {
  std::set<std::tuple<int, int, int>> seen;
  std::vector<Eigen::Vector3i> cells;
  for (const Eigen::Vector3d& dir : dirs) {
    TraceCells(origin_cells, dir, cell_m, max_range_m,
               [&](const Eigen::Vector3i& c, double, double t_exit) {
                 if (c.z() < min_z_cell || c.z() > max_z_cell) return false;
                 if (t_exit > min_range_m && seen.emplace(c.x(), c.y(), c.z()).second) {
                   cells.push_back(c);
                 }
                 return !opaque(c);
               });
  }
  return cells;
}

}  // namespace asu::planner
