// Reachability on a 2-D free-space grid: the floor inside rooms, minus everything that a robot
// of the given radius would touch (objects between just above the floor and the robot height).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "asu_core/status.h"
#include "asu_sim/scene.h"

namespace asu::sim {

// Parts entirely below this height (floor boards, rugs) do not block the robot.
constexpr double kFloorClearanceM = 0.02;

struct FreeSpaceGrid {
  double cell_size_m = 0.05;
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();  // map coordinates of cell (0, 0)'s corner
  int width = 0, height = 0;
  std::vector<std::uint8_t> free;  // 1 = the robot's centre may be here; index y * width + x

  bool isFree(const Eigen::Vector2d& p_map_m) const;
  // The cell containing p; false when p lies outside the grid.
  bool cellOf(const Eigen::Vector2d& p_map_m, int* ix, int* iy) const;
  Eigen::Vector2d cellCentre(int ix, int iy) const;
};

// A cell is free when its centre lies inside a room grown by robot_radius_m (inside the scene
// bounds when the scene has no rooms) and no part of an object other than floor and ceiling,
// reaching into the height band (kFloorClearanceM, robot_height_m), comes within robot_radius_m
// of it. Rooms are grown so that a doorway through a wall up to 2 * robot_radius_m thick joins
// the rooms on its two sides; the walls themselves keep the grown margin blocked elsewhere.
// Footprints: oriented rectangles for boxes, discs for spheres and upright cylinders, the hull
// of the bounding box for tilted cylinders, the xy bounding box of each triangle for meshes.
FreeSpaceGrid BuildFreeSpaceGrid(const Scene& scene, double robot_radius_m,
                                 double robot_height_m = 1.2, double cell_size_m = 0.05);

// For each room, whether its free cells connect to the start pose's cell; the rooms that don't
// (indices into scene.rooms). A start pose on an occupied cell reaches nothing.
std::vector<int> UnreachableRooms(const Scene& scene, const FreeSpaceGrid& grid);

// Building blocks of BuildFreeSpaceGrid, for callers that add obstacles one at a time.
// A grid over bounds_m (aligned to multiples of cell_size_m) with the cells inside the rooms,
// grown by robot_radius_m, free (every cell when rooms is empty).
FreeSpaceGrid MakeRoomFreeSpaceGrid(const std::vector<Room>& rooms,
                                    const Eigen::AlignedBox2d& bounds_m, double robot_radius_m,
                                    double cell_size_m = 0.05);
// Whether objects of this class block the robot (everything but floor and ceiling).
bool BlocksRobot(ClassId class_id);
// Marks the cells within robot_radius_m of the part's footprint occupied, if the part reaches
// into the height band.
void MarkPartOccupied(const Part& part, double robot_radius_m, double robot_height_m,
                      FreeSpaceGrid* grid);

// 4-connected components of the free cells: label per cell (-1 when occupied), size per label.
struct FreeComponents {
  std::vector<int> label;
  std::vector<int> size;
};
FreeComponents LabelFreeComponents(const FreeSpaceGrid& grid);

// Moves the scene's start pose (keeping its yaw) to the free spot nearest to it where nothing
// that blocks the robot comes within clearance_m of the robot's centre, in the same free
// component (robot_radius_m) as the original start: a robot placed "in the open", as an
// operator would, where a horizontal camera that cannot see the floor near itself starts
// safely. Fails (the scene unchanged) when no such spot exists.
Status PlaceStartInTheOpen(double clearance_m, double robot_radius_m, double robot_height_m,
                           Scene* scene);

}  // namespace asu::sim
