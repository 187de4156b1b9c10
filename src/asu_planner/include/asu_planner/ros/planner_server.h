// The planner node's ROS face: occupancy_info (asu_msgs/OccupancyInfo), obstacle_map
// (nav_msgs/OccupancyGrid) and semantic/blocks (asu_msgs/SemanticBlocks) feed the core
// ExplorationPlanner; a control timer (ROS time, ~control_rate_hz) looks up the robot pose and
// the camera pan on tf, steps the planner and publishes cmd_vel and camera/pan_cmd. After each
// plan: planner/nbv, planner/path, planner/vsf, planner/markers; planner/status on every state
// change, after every plan and once per second. Malformed messages are rejected, counted and
// logged (throttled); a missing or stale transform stops the robot with a "waiting" status.
#pragma once

#include <asu_msgs/OccupancyInfo.h>
#include <asu_msgs/SemanticBlocks.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_set>

#include "asu_planner/exploration_planner.h"
#include "asu_planner/ros/planner_diagnostics.h"
#include "asu_planner/ros/planner_params.h"

namespace asu::planner {

class PlannerServer {
 public:
  PlannerServer(ros::NodeHandle nh, ros::NodeHandle nh_private, PlannerNodeParams params);

 private:
  void onOccupancyInfo(const asu_msgs::OccupancyInfo::ConstPtr& msg);
  void onObstacleMap(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onSemanticBlocks(const asu_msgs::SemanticBlocks::ConstPtr& msg);
  void onControl(const ros::TimerEvent& event);
  bool lookupRobot(const ros::Time& now, Pose2d* pose, double* pan_rad, std::string* error);
  void reject(PlannerProblem problem, const std::string& topic, const std::string& why);
  void publishCommand(double linear_mps, double angular_radps, double pan_rad);
  void publishPlan(const ros::Time& stamp);
  void publishStatus(const PlannerStatusReport& report, const ros::Time& stamp);

  ros::NodeHandle nh_;
  PlannerNodeParams params_;
  ExplorationPlanner planner_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Subscriber info_sub_, grid_sub_, semantic_sub_;
  ros::Publisher cmd_pub_, pan_pub_, nbv_pub_, path_pub_, vsf_pub_, status_pub_, markers_pub_;
  ros::Timer control_timer_;
  PlannerDiagnostics diagnostics_;
  // Geometry cells the planner holds (to clear those a new full message no longer has).
  std::unordered_set<Eigen::Vector3i, IndexHash> geometry_cells_;
  std::string waiting_reason_;  // the node's own reason to wait (tf), overrides the planner's
  ros::Time last_status_, last_vsf_;
  bool stopped_ = false;  // a zero command was sent and nothing since
};

}  // namespace asu::planner
