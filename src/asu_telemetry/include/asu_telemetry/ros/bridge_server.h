// The bridge's ROS face: subscribes the robot's, the mapping nodes', the planner's and every
// node's health topics, converts them (ros_conversions.h) and hands them to the core
// TelemetryPublisher, which limits each channel's rate and sends them over LCM. The robot pose
// comes from tf (map -> base_link, and the camera pan from base_link -> camera_pan_link), polled
// at the ASU_POSE rate. Malformed input is rejected with a throttled error and counted; when LCM is
// down the bridge keeps subscribing and retries; nothing a publisher sends can stop it.
#pragma once

#include <asu_msgs/CollisionEvent.h>
#include <asu_msgs/ExplorationScore.h>
#include <asu_msgs/FusionStatus.h>
#include <asu_msgs/OccupancyStatus.h>
#include <asu_msgs/PlannerStatus.h>
#include <asu_msgs/SemanticObjects.h>
#include <asu_msgs/SemanticStatus.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <vector>

#include "asu_telemetry/ros/bridge_diagnostics.h"
#include "asu_telemetry/ros/bridge_params.h"
#include "asu_telemetry/telemetry_publisher.h"

namespace asu::telemetry {

class BridgeServer {
 public:
  BridgeServer(ros::NodeHandle nh, ros::NodeHandle nh_private, BridgeParams params,
               std::unique_ptr<TelemetryPublisher> publisher);
  // Sends what is still pending and closes LCM (a file:// log is complete afterwards).
  ~BridgeServer();

 private:
  void onOdom(const nav_msgs::Odometry::ConstPtr& msg, PoseSource source);
  void onCollision(const asu_msgs::CollisionEvent::ConstPtr& msg);
  void onPlannerStatus(const asu_msgs::PlannerStatus::ConstPtr& msg);
  void onNbv(const geometry_msgs::PoseStamped::ConstPtr& msg);
  void onPath(const nav_msgs::Path::ConstPtr& msg);
  void onDiagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& msg);
  void onFusionStatus(const asu_msgs::FusionStatus::ConstPtr& msg);
  void onOccupancyStatus(const asu_msgs::OccupancyStatus::ConstPtr& msg);
  void onSemanticStatus(const asu_msgs::SemanticStatus::ConstPtr& msg);
  void onSemanticObjects(const asu_msgs::SemanticObjects::ConstPtr& msg);
  void onGrid(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onRefereeScore(const asu_msgs::ExplorationScore::ConstPtr& msg);
  void onPoseTimer(const ros::WallTimerEvent&);
  void onFlushTimer(const ros::WallTimerEvent&);

  void send(Channel channel, const Record& record, const std::string& subkey = "");
  void reject(BridgeProblem problem, const std::string& topic, const std::string& why);

  ros::NodeHandle nh_;
  BridgeParams params_;
  std::unique_ptr<TelemetryPublisher> publisher_;
  BridgeDiagnostics diagnostics_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  std::vector<ros::Subscriber> subs_;
  ros::WallTimer pose_timer_, flush_timer_;
  double pan_rad_ = kUnknown;  // the latest camera pan from tf
  ros::Time last_pose_stamp_;
};

}  // namespace asu::telemetry
