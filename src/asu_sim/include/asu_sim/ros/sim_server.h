// The simulator's ROS face: owns the publishers, subscribers and services, drives the core
// Simulator in simulated time, and publishes /clock. It never reads ros::Time::now(): every stamp
// is the simulator's own time, so the node works with or without /use_sim_time. Health (command
// rates, step time, rejected commands) goes to /diagnostics (sim_diagnostics.h).
#pragma once

#include <asu_msgs/LoadScene.h>
#include <asu_msgs/SaveGroundTruth.h>
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <std_msgs/Float64.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>

#include "asu_sim/ros/sim_diagnostics.h"
#include "asu_sim/ros/sim_params.h"
#include "asu_sim/simulator.h"

namespace asu::sim {

class SimServer {
 public:
  // nh: the namespace of the topics and services; nh_private: the node's private namespace
  // (~diagnostic_period).
  SimServer(ros::NodeHandle nh, ros::NodeHandle nh_private, SimNodeParams params,
            std::unique_ptr<Simulator> sim);

  // Runs until ROS shuts down: steps, publishes, paces to real_time_factor, serves callbacks.
  void spin();
  // One loop iteration: advances clock_step_s of simulated time and publishes what is due.
  void stepOnce();

 private:
  void onCmdVel(const geometry_msgs::Twist::ConstPtr& msg);
  void onPanCmd(const std_msgs::Float64::ConstPtr& msg);
  bool onReset(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  bool onLoadScene(asu_msgs::LoadScene::Request& req, asu_msgs::LoadScene::Response& res);
  bool onSaveGroundTruth(asu_msgs::SaveGroundTruth::Request& req,
                         asu_msgs::SaveGroundTruth::Response& res);

  void publishClock();
  void publishOdometry(const ros::Time& stamp);
  void publishTf(const ros::Time& stamp);
  void publishCamera(const CameraFrame& frame);
  void publishCollisions();
  void publishStaticTf();

  ros::NodeHandle nh_;
  SimNodeParams params_;
  std::unique_ptr<Simulator> sim_;

  ros::Publisher clock_pub_, rgb_pub_, depth_pub_, rgb_info_pub_, depth_info_pub_, class_pub_,
      instance_pub_, odom_pub_, gt_odom_pub_, collision_pub_;
  ros::Subscriber cmd_vel_sub_, pan_cmd_sub_;
  ros::ServiceServer reset_srv_, load_srv_, save_gt_srv_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  SimDiagnostics diagnostics_;
  double next_odom_time_s_ = 0.0;
  std::uint64_t rejected_commands_ = 0;
};

}  // namespace asu::sim
