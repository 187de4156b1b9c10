// The fusion node's ROS face: synchronised depth + colour + camera_info in, the camera pose from
// tf, the core integrator and mesh extractor in between; changed TSDF blocks, mesh, surface
// points and status out; services to save the mesh and to save/load the volume.
//
// A frame that cannot be used (an unsupported encoding, a size that disagrees with camera_info,
// no transform map <- camera at the image stamp within ~tf_timeout_s, no valid depth pixel) is
// dropped, counted in fusion_status.frames_dropped and logged throttled; the volume is never
// touched by a dropped frame. Health (rates, latencies, drops per reason) goes to /diagnostics
// (fusion_diagnostics.h).
#pragma once

#include <asu_msgs/FilePath.h>
#include <asu_msgs/FusionStatus.h>
#include <message_filters/subscriber.h>
#include <message_filters/sync_policies/approximate_time.h>
#include <message_filters/sync_policies/exact_time.h>
#include <message_filters/synchronizer.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <set>
#include <string>

#include "asu_fusion/mesh_extractor.h"
#include "asu_fusion/ros/fusion_diagnostics.h"
#include "asu_fusion/ros/fusion_params.h"
#include "asu_fusion/tsdf_integrator.h"
#include "asu_fusion/tsdf_volume.h"

namespace asu::fusion {

class FusionServer {
 public:
  // nh: the namespace of the topics and services (relative names); nh_private: the node's
  // private namespace (~diagnostic_period); the volume must be empty or hold what the node should
  // start from.
  FusionServer(ros::NodeHandle nh, ros::NodeHandle nh_private, FusionNodeParams params,
               std::unique_ptr<TsdfVolume> volume);

 private:
  using Image = sensor_msgs::Image;
  using CameraInfo = sensor_msgs::CameraInfo;
  using ApproximatePolicy =
      message_filters::sync_policies::ApproximateTime<Image, Image, CameraInfo>;
  using ExactPolicy = message_filters::sync_policies::ExactTime<Image, Image, CameraInfo>;

  void onFrame(const Image::ConstPtr& depth, const Image::ConstPtr& rgb,
               const CameraInfo::ConstPtr& info);
  void dropFrame(FrameProblem problem, const std::string& reason);
  void onMeshTimer(const ros::TimerEvent&);
  void onStatusTimer(const ros::TimerEvent&) { publishStatus(); }
  void onTsdfSubscriberConnect(const ros::SingleSubscriberPublisher& pub);
  bool onSaveMesh(asu_msgs::FilePath::Request& req, asu_msgs::FilePath::Response& res);
  bool onSaveVolume(asu_msgs::FilePath::Request& req, asu_msgs::FilePath::Response& res);
  bool onLoadVolume(asu_msgs::FilePath::Request& req, asu_msgs::FilePath::Response& res);

  void updateMesh();
  void publishMesh();
  void publishStatus();

  ros::NodeHandle nh_;
  FusionNodeParams params_;
  std::unique_ptr<TsdfVolume> volume_;
  TsdfIntegrator integrator_;
  MeshExtractor extractor_;

  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  message_filters::Subscriber<Image> depth_sub_, rgb_sub_;
  message_filters::Subscriber<CameraInfo> info_sub_;
  std::unique_ptr<message_filters::Synchronizer<ApproximatePolicy>> approximate_sync_;
  std::unique_ptr<message_filters::Synchronizer<ExactPolicy>> exact_sync_;
  ros::Publisher mesh_pub_, points_pub_, blocks_pub_, status_pub_;
  ros::ServiceServer save_mesh_srv_, save_volume_srv_, load_volume_srv_;
  ros::Timer mesh_timer_, status_timer_;

  // Blocks changed since the mesh was last brought up to date.
  std::set<BlockIndex, BlockIndexLess> mesh_dirty_;
  bool mesh_published_dirty_ = false;  // the mesh changed since it was last published
  ros::Time last_stamp_;

  FusionDiagnostics diagnostics_;
  asu_msgs::FusionStatus status_;
  DepthImage depth_;  // scratch, reused across frames
  std::vector<std::uint8_t> rgb_;
};

}  // namespace asu::fusion
