// rosrun asu_planner asu_planner_node: explores the scene until it is understood (see README.md
// for topics and parameters).
#include <ros/ros.h>

#include "asu_planner/ros/planner_params.h"
#include "asu_planner/ros/planner_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "asu_planner");
  ros::NodeHandle nh, nh_private("~");
  asu::planner::PlannerNodeParams params;
  if (asu::Status s = asu::planner::LoadPlannerNodeParams(nh_private, &params); !s.ok()) {
    ROS_FATAL("asu_planner: bad configuration: %s", s.message().c_str());
    return 1;
  }
  asu::planner::PlannerServer server(nh, nh_private, std::move(params));
  ros::spin();
  return 0;
}
