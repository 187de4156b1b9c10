// Reachability on a 2-D free-space grid: the floor inside rooms, minus everything that a robot
// of the given radius would touch (objects between just above the floor and the robot height).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "asu_sim/scene.h"

namespace asu::sim {

struct FreeSpaceGrid {
  double cell_size_m = 0.05;
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();  // map coordinates of cell (0, 0)'s corner
  int width = 0, height = 0;
  std::vector<std::uint8_t> free;  // 1 = the robot's centre may be here

  bool isFree(const Eigen::Vector2d& p_map_m) const;
};

FreeSpaceGrid BuildFreeSpaceGrid(const Scene& scene, double robot_radius_m,
                                 double robot_height_m = 1.2, double cell_size_m = 0.05);

// For each room, whether its free cells connect to the start pose's cell; the rooms that don't.
std::vector<int> UnreachableRooms(const Scene& scene, const FreeSpaceGrid& grid);

}  // namespace asu::sim
