// rosrun asu_sim asu_sim_node: the simulator (see README.md for topics and parameters).
#include <ros/ros.h>

#include "asu_sim/navigability.h"
#include "asu_sim/ros/sim_params.h"
#include "asu_sim/ros/sim_server.h"
#include "asu_sim/scene_source.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "asu_sim");
  ros::NodeHandle nh, nh_private("~");
  asu::sim::SimNodeParams params;
  if (asu::Status s = asu::sim::LoadSimNodeParams(nh_private, &params); !s.ok()) {
    ROS_FATAL("asu_sim: bad configuration: %s", s.message().c_str());
    return 1;
  }
  asu::sim::SceneRequest request;
  request.path = params.scene_file;
  request.seed = static_cast<std::uint32_t>(params.seed);
  request.class_map_path = params.class_map;
  request.house = params.house;
  asu::sim::Scene scene;
  std::vector<std::string> report;
  if (asu::Status s = asu::sim::LoadSceneFromRequest(request, &scene, &report); !s.ok()) {
    ROS_FATAL("asu_sim: parameter ~scene_file / ~seed: %s", s.message().c_str());
    return 1;
  }
  for (const std::string& line : report) {
    // What Gazebo would tolerate (a missing include, a bad inertia) is loaded around, loudly.
    if (line.rfind("warning: ", 0) == 0 || line.rfind("skipped: ", 0) == 0) {
      ROS_WARN("asu_sim: %s", line.c_str());
    } else {
      ROS_INFO("asu_sim: %s", line.c_str());
    }
  }
  if (params.start_clearance_m > 0.0) {
    const auto& robot = params.sim.robot;
    if (asu::Status s = asu::sim::PlaceStartInTheOpen(params.start_clearance_m, robot.body_radius_m,
                                                      robot.camera_height_m, &scene);
        !s.ok()) {
      ROS_FATAL("asu_sim: parameter ~start_clearance_m: %s", s.message().c_str());
      return 1;
    }
    ROS_INFO("asu_sim: start pose moved into the open (%.2f m clearance): (%.2f, %.2f)",
             params.start_clearance_m, scene.start_pose.x_m, scene.start_pose.y_m);
  }
  asu::sim::SimServer server(nh, nh_private, params,
                             std::make_unique<asu::sim::Simulator>(std::move(scene), params.sim));
  server.spin();
  return 0;
}
