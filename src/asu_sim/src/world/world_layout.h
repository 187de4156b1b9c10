// What a loaded world's objects say about the space the robot lives in: the floor footprint,
// a free start spot and the wall height. Internal to the world module.
#pragma once

#include "asu_sim/scene.h"

namespace asu::sim::world {

struct LayoutConfig {
  double cell_size_m = 0.1;
  double robot_radius_m = 0.2;
  double robot_height_m = 1.2;
};

struct Layout {
  bool has_floor_objects = false;
  // Floor-class geometry projected on a grid of cell_size_m; without floor-class objects, the
  // xy bounding box of all geometry.
  double floor_area_m2 = 0.0;
  // Floor cells that no other object covers between just above the floor and the robot height.
  double free_floor_area_m2 = 0.0;
  bool start_found = false;
  // The free cell nearest to the floor's centre where a robot of the given radius touches
  // nothing and stays on the floor; the floor's centre when no such cell exists.
  Pose2d start_pose;
  bool has_walls = false;
  double wall_height_m = 0.0;  // the highest top (z) of a wall-class object
};

Layout ComputeLayout(const Scene& scene, const LayoutConfig& config);

}  // namespace asu::sim::world
