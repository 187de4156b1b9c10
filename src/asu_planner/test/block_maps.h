// Hand-drawn 2-D maps for the planner's tests: blocks of 0.2 m (4 x 4 cells of 5 cm, aligned with
// the 0.2 m lattice), rows given top first: '.' free, '#' occupied, '?' unknown.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "asu_core/grid_2d.h"
#include "asu_planner/safety_map.h"

namespace asu::planner::test_maps {

constexpr double kRes = 0.05;
constexpr double kCell = 0.2;

// Block (bx, by) covers [bx 0.2, (bx + 1) 0.2) + the origin block offset (min_bx, min_by).
inline ObstacleGrid BlockGrid(const std::vector<std::string>& rows_top_first,
                                         int min_bx = 0, int min_by = 0) {
  const int bw = static_cast<int>(rows_top_first[0].size());
  const int bh = static_cast<int>(rows_top_first.size());
  ObstacleGrid grid;
  grid.geometry.resolution_m = kRes;
  grid.geometry.min_ix = 4 * min_bx;
  grid.geometry.min_iy = 4 * min_by;
  grid.geometry.width = 4 * bw;
  grid.geometry.height = 4 * bh;
  grid.cells.resize(static_cast<std::size_t>(16) * bw * bh);
  for (int y = 0; y < 4 * bh; ++y) {
    for (int x = 0; x < 4 * bw; ++x) {
      const char c = rows_top_first[bh - 1 - y / 4][x / 4];
      grid.cells[static_cast<std::size_t>(y) * 4 * bw + x] =
          c == '#' ? kCellOccupied
                   : (c == '?' ? kCellUnknown : kCellFree);
    }
  }
  return grid;
}

// Small robot, no known radius: a lattice cell is traversable exactly when its block is free
// (the centre's 5 cm cell is at least 0.1 m from any other block).
inline SafetyConfig BlockSafety() {
  SafetyConfig c;
  c.robot_radius_m = 0.05;
  c.path_margin_m = 0.0;
  c.view_clearance_m = 0.05;
  c.known_radius_m = 0.0;
  return c;
}

// Centre of block (bx, by) in the world.
inline Eigen::Vector2d Centre(int bx, int by) {
  return {(bx + 0.5) * kCell, (by + 0.5) * kCell};
}

}  // namespace asu::planner::test_maps
