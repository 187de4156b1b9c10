#include "asu_occupancy/ros/occupancy_server.h"

#include <asu_msgs/OccupancyInfo.h>
#include <asu_msgs/OccupancyStatus.h>
#include <asu_msgs/Octomap.h>
#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/PointCloud2.h>

#include "asu_occupancy/octomap_io.h"
#include "asu_ros_common/ros/conversions.h"
#include "asu_occupancy/ros/occupancy_msg_conversions.h"

namespace asu::occupancy {

OccupancyServer::OccupancyServer(ros::NodeHandle nh, ros::NodeHandle nh_private,
                                 OccupancyNodeParams params, std::unique_ptr<OccupancyMap> map)
    : nh_(nh),
      params_(std::move(params)),
      map_(std::move(map)),
      tf_listener_(tf_buffer_),
      depth_sub_(nh_, "camera/depth/image_raw", params_.queue_size),
      info_sub_(nh_, "camera/rgb/camera_info", params_.queue_size),
      sync_(depth_sub_, info_sub_, params_.queue_size),
      diagnostics_(nh_, nh_private) {
  sync_.registerCallback(&OccupancyServer::onFrame, this);
  grid_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("obstacle_map", 1, true);
  distance_pub_ = nh_.advertise<sensor_msgs::Image>("obstacle_distance", 1, true);
  frontier_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("frontiers", 1, true);
  info_pub_ = nh_.advertise<asu_msgs::OccupancyInfo>("occupancy_info", 1, true);
  octomap_pub_ = nh_.advertise<asu_msgs::Octomap>("octomap_binary", 1, true);
  status_pub_ = nh_.advertise<asu_msgs::OccupancyStatus>("occupancy_status", 10);
  save_srv_ = nh_.advertiseService("save_octomap", &OccupancyServer::onSaveOctomap, this);
}

void OccupancyServer::onFrame(const sensor_msgs::ImageConstPtr& depth,
                              const sensor_msgs::CameraInfoConstPtr& info) {
  const ros::Time stamp = depth->header.stamp;
  diagnostics_.frameReceived();
  if (Status s = ros_conv::FromDepthImage(*depth, *info, &depth_, &frame_); !s.ok()) {
    drop(FrameProblem::kBadImage, s.message(), stamp);
    return;
  }
  if (params_.max_frame_age_s > 0.0) {
    const double age_s = (ros::Time::now() - stamp).toSec();
    if (age_s > params_.max_frame_age_s) {
      drop(FrameProblem::kStale,
           "stale frame: " + std::to_string(age_s) + " s old (~max_frame_age_s " +
               std::to_string(params_.max_frame_age_s) + ")",
           stamp);
      return;
    }
  }
  Isometry3d T_map_camera;
  std::string error;
  FrameProblem problem = FrameProblem::kNoTransform;
  if (!lookupPose(depth->header, &T_map_camera, &problem, &error)) {
    drop(problem, error, stamp);
    return;
  }
  InsertStats stats;
  if (Status s = map_->insertFrame(frame_, T_map_camera, &stats); !s.ok()) {
    drop(FrameProblem::kInsertFailed, s.message(), stamp);
    return;
  }
  ++frames_inserted_;
  insert_ms_last_ = stats.insert_ms;
  diagnostics_.frameInserted((ros::Time::now() - stamp).toSec() * 1e3, stats.insert_ms);
  if (stats.voxels_refused > 0) {
    ROS_WARN_THROTTLE(5.0,
                      "occupancy: ~max_nodes (%zu) reached: %zu new voxels refused in the last "
                      "frame; known voxels keep being updated",
                      params_.map.max_nodes, stats.voxels_refused);
  }
  publishStatus(stamp);
  if (due(stamp, params_.map_publish_rate_hz, &last_map_publish_)) publishMaps(stamp);
  if (params_.octomap_publish_rate_hz > 0.0 &&
      due(stamp, params_.octomap_publish_rate_hz, &last_octomap_publish_)) {
    publishOctomap(stamp);
  }
}

bool OccupancyServer::lookupPose(const std_msgs::Header& header, Isometry3d* T_map_camera,
                                 FrameProblem* problem, std::string* error) {
  if (header.frame_id.empty()) {
    *problem = FrameProblem::kNoFrameId;
    *error = "depth image has no frame_id";
    return false;
  }
  try {
    const geometry_msgs::TransformStamped t = tf_buffer_.lookupTransform(
        params_.map_frame, header.frame_id, header.stamp, ros::Duration(params_.tf_timeout_s));
    *T_map_camera = ros_common::IsometryFromTransformMsg(t.transform);
    return true;
  } catch (const tf2::TransformException& e) {
    *problem = FrameProblem::kNoTransform;
    *error = "no transform " + params_.map_frame + " <- " + header.frame_id +
             " at the frame's stamp: " + e.what();
    return false;
  }
}

void OccupancyServer::drop(FrameProblem problem, const std::string& reason,
                           const ros::Time& stamp) {
  diagnostics_.frameDropped(problem, reason);
  ++frames_dropped_;
  last_error_ = reason;
  ROS_ERROR_THROTTLE(2.0, "occupancy: frame dropped (%lu so far): %s",
                     static_cast<unsigned long>(frames_dropped_), reason.c_str());
  publishStatus(stamp);
}

bool OccupancyServer::due(const ros::Time& stamp, double rate_hz, ros::Time* last) {
  if (!last->isZero() && stamp >= *last && (stamp - *last).toSec() < 1.0 / rate_hz) return false;
  *last = stamp;
  return true;
}

void OccupancyServer::publishStatus(const ros::Time& stamp) {
  asu_msgs::OccupancyStatus msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = params_.map_frame;
  msg.frames_inserted = frames_inserted_;
  msg.frames_dropped = frames_dropped_;
  msg.num_occupied = map_->numOccupied();
  msg.num_free = map_->numFree();
  msg.num_frontier = map_->numFrontier();
  msg.total_entropy_nats = map_->entropy().totalNats();
  msg.mean_entropy_nats = map_->entropy().meanNats();
  msg.insert_ms_last = insert_ms_last_;
  msg.last_error = last_error_;
  status_pub_.publish(msg);
}

void OccupancyServer::publishMaps(const ros::Time& stamp) {
  std_msgs::Header header;
  header.stamp = stamp;
  header.frame_id = params_.map_frame;
  const ObstacleGrid grid = map_->obstacleGrid();
  nav_msgs::OccupancyGrid grid_msg;
  grid_msg.header = header;
  grid_msg.info.map_load_time = stamp;
  ros_conv::ToOccupancyGridMsg(grid, &grid_msg);
  grid_pub_.publish(grid_msg);
  // Same stamp and geometry as obstacle_map, so that consumers can pair the two.
  sensor_msgs::Image distance_msg;
  distance_msg.header = header;
  ros_conv::ToDistanceImageMsg(map_->obstacleDistance(), &distance_msg);
  distance_pub_.publish(distance_msg);
  sensor_msgs::PointCloud2 cloud;
  cloud.header = header;
  ros_conv::ToVoxelCloudMsg(map_->frontierVoxels(), params_.map.voxel_size_m, &cloud);
  frontier_pub_.publish(cloud);
  // The full set of cells every time: a late subscriber (the planner) needs no history.
  asu_msgs::OccupancyInfo info;
  info.header = header;
  ros_conv::ToOccupancyInfoMsg(map_->infoLayer(), params_.map, &info);
  info_pub_.publish(info);
}

void OccupancyServer::publishOctomap(const ros::Time& stamp) {
  asu_msgs::Octomap msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = params_.map_frame;
  ros_conv::ToOctomapMsg(map_->tree(), &msg);
  octomap_pub_.publish(msg);
}

bool OccupancyServer::onSaveOctomap(asu_msgs::FilePath::Request& req,
                                    asu_msgs::FilePath::Response& res) {
  const std::string& path = req.path;
  if (path.size() < 4 || path.compare(path.size() - 3, 3, ".bt") != 0) {
    res.success = false;
    res.message = "path must end in .bt (OctoMap binary file): '" + path + "'";
    return true;
  }
  const Status s = SaveBinaryFile(map_->tree(), path);
  res.success = s.ok();
  res.message =
      s.ok() ? "wrote " + std::to_string(map_->tree().size()) + " nodes to " + path : s.message();
  if (s.ok()) {
    ROS_INFO("occupancy: %s", res.message.c_str());
  } else {
    ROS_ERROR("occupancy: save_octomap failed: %s", res.message.c_str());
  }
  return true;
}

}  // namespace asu::occupancy
