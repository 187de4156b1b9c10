// The occupancy node's ROS face: synchronised depth image + camera_info in, the camera pose from
// tf (map <- the image's frame at its stamp), the core OccupancyMap updated per frame; the 2-D
// obstacle map, its distance field, the frontiers and the coarse information cells published at
// map_publish_rate_hz, the octomap at octomap_publish_rate_hz, the status after every frame
// (inserted or dropped), and the save_octomap service. Bad frames are dropped, counted and logged (throttled); the map
// keeps what it has. Health (rates, latencies, drops per reason) goes to /diagnostics
// (occupancy_diagnostics.h).
#pragma once

#include <asu_msgs/FilePath.h>
#include <message_filters/subscriber.h>
#include <message_filters/time_synchronizer.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cstdint>
#include <memory>
#include <string>

#include "asu_occupancy/occupancy_map.h"
#include "asu_occupancy/ros/occupancy_diagnostics.h"
#include "asu_occupancy/ros/occupancy_params.h"

namespace asu::occupancy {

class OccupancyServer {
 public:
  // nh: the namespace of the topics (relative names); nh_private: the node's private namespace
  // (~diagnostic_period).
  OccupancyServer(ros::NodeHandle nh, ros::NodeHandle nh_private, OccupancyNodeParams params,
                  std::unique_ptr<OccupancyMap> map);

 private:
  void onFrame(const sensor_msgs::ImageConstPtr& depth,
               const sensor_msgs::CameraInfoConstPtr& info);
  bool onSaveOctomap(asu_msgs::FilePath::Request& req, asu_msgs::FilePath::Response& res);
  // Counts the frame as dropped, remembers why, logs throttled, publishes the status.
  void drop(FrameProblem problem, const std::string& reason, const ros::Time& stamp);
  bool lookupPose(const std_msgs::Header& header, Isometry3d* T_map_camera, FrameProblem* problem,
                  std::string* error);
  void publishStatus(const ros::Time& stamp);
  void publishMaps(const ros::Time& stamp);
  void publishOctomap(const ros::Time& stamp);
  // Whether a publication with this period is due at stamp (also when time went backwards).
  static bool due(const ros::Time& stamp, double rate_hz, ros::Time* last);

  ros::NodeHandle nh_;
  OccupancyNodeParams params_;
  std::unique_ptr<OccupancyMap> map_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  message_filters::Subscriber<sensor_msgs::Image> depth_sub_;
  message_filters::Subscriber<sensor_msgs::CameraInfo> info_sub_;
  message_filters::TimeSynchronizer<sensor_msgs::Image, sensor_msgs::CameraInfo> sync_;
  ros::Publisher grid_pub_, distance_pub_, frontier_pub_, info_pub_, octomap_pub_, status_pub_;
  ros::ServiceServer save_srv_;
  OccupancyDiagnostics diagnostics_;
  DepthImage depth_;  // decoded pixels, reused between frames
  DepthFrame frame_;  // views depth_
  std::uint64_t frames_inserted_ = 0, frames_dropped_ = 0;
  double insert_ms_last_ = 0.0;
  std::string last_error_;
  ros::Time last_map_publish_, last_octomap_publish_;
};

}  // namespace asu::occupancy
