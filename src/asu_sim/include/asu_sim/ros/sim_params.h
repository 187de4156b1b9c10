// Reads the simulator node's private parameters into the core config structs. Parameter names are
// the config field names (~max_linear_speed_mps, ~min_depth_m, ...) so that a validate() message
// names the parameter. Bad values stop the node at start-up (the error names the parameter).
#pragma once

#include <ros/node_handle.h>

#include <string>

#include "asu_core/status.h"
#include "asu_sim/house_generator.h"
#include "asu_sim/simulator.h"

namespace asu::sim {

struct SimNodeParams {
  SimulatorConfig sim;
  std::string scene_file;          // .yaml scene or Gazebo .world; empty = generate from seed
  int seed = 1;                    // house generator seed
  // Generated houses: HouseConfig fields of the same names (~min_rooms, ~max_rooms,
  // ~min_floor_area_m2, ~max_floor_area_m2, ~target_floor_area_m2).
  HouseConfig house;
  // > 0: the start pose moves to the nearest spot with this clearance around the robot's centre
  // (navigability.h PlaceStartInTheOpen), as an operator would place the robot; 0 = the scene's.
  double start_clearance_m = 0.0;
  std::string class_map;           // class map for .world files; empty = the shipped default
  double real_time_factor = 1.0;   // 0 = as fast as possible
  double odom_rate_hz = 50.0;      // odom, ground truth and tf
  double clock_step_s = 0.01;      // simulated time per loop iteration (one /clock message)
  std::string map_frame = "map", odom_frame = "odom", base_frame = "base_link";
  std::string pan_frame = "camera_pan_link", optical_frame = "camera_optical_frame";
};

// Fills params from the private node handle; returns an error naming the parameter.
Status LoadSimNodeParams(const ros::NodeHandle& nh_private, SimNodeParams* params);

}  // namespace asu::sim
