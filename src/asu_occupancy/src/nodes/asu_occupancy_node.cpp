// rosrun asu_occupancy asu_occupancy_node: the occupancy map (see README.md for topics, parameters
// and services).
#include <ros/ros.h>

#include "asu_occupancy/occupancy_map.h"
#include "asu_occupancy/ros/occupancy_params.h"
#include "asu_occupancy/ros/occupancy_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "asu_occupancy");
  ros::NodeHandle nh, nh_private("~");
  asu::occupancy::OccupancyNodeParams params;
  if (asu::Status s = asu::occupancy::LoadOccupancyNodeParams(nh_private, &params); !s.ok()) {
    ROS_FATAL("asu_occupancy: bad configuration: %s", s.message().c_str());
    return 1;
  }
  auto map = std::make_unique<asu::occupancy::OccupancyMap>(params.map);
  asu::occupancy::OccupancyServer server(nh, nh_private, params, std::move(map));
  ros::spin();
  return 0;
}
