#include "asu_fusion/ros/fusion_server.h"

#include <asu_msgs/TsdfBlocks.h>
#include <sensor_msgs/PointCloud2.h>
#include <visualization_msgs/Marker.h>

#include "asu_core/timing.h"
#include "asu_fusion/mesh_io.h"
#include "asu_fusion/ros/fusion_msg_conversions.h"
#include "asu_fusion/volume_io.h"
#include "asu_ros_common/ros/conversions.h"
#include "asu_ros_common/ros/depth_image_conversions.h"

namespace asu::fusion {

FusionServer::FusionServer(ros::NodeHandle nh, ros::NodeHandle nh_private, FusionNodeParams params,
                           std::unique_ptr<TsdfVolume> volume)
    : nh_(nh),
      params_(std::move(params)),
      volume_(std::move(volume)),
      extractor_(params_.mesh),
      tf_listener_(tf_buffer_),
      diagnostics_(nh_, nh_private) {
  const int q = params_.sync_queue_size;
  depth_sub_.subscribe(nh_, "camera/depth/image_raw", q);
  rgb_sub_.subscribe(nh_, "camera/rgb/image_raw", q);
  info_sub_.subscribe(nh_, "camera/rgb/camera_info", q);
  if (params_.sync_policy == SyncPolicy::kExact) {
    exact_sync_ = std::make_unique<message_filters::Synchronizer<ExactPolicy>>(
        ExactPolicy(q), depth_sub_, rgb_sub_, info_sub_);
    exact_sync_->registerCallback(&FusionServer::onFrame, this);
  } else {
    approximate_sync_ = std::make_unique<message_filters::Synchronizer<ApproximatePolicy>>(
        ApproximatePolicy(q), depth_sub_, rgb_sub_, info_sub_);
    approximate_sync_->registerCallback(&FusionServer::onFrame, this);
  }
  // Mesh and points are latched so that a late viewer gets the current surface at once; a new
  // tsdf_blocks subscriber gets the whole volume once, then the changes.
  mesh_pub_ = nh_.advertise<visualization_msgs::Marker>("mesh", 1, true);
  points_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("surface_points", 1, true);
  blocks_pub_ = nh_.advertise<asu_msgs::TsdfBlocks>(
      "tsdf_blocks", 10,
      [this](const ros::SingleSubscriberPublisher& pub) { onTsdfSubscriberConnect(pub); },
      ros::SubscriberStatusCallback());
  status_pub_ = nh_.advertise<asu_msgs::FusionStatus>("fusion_status", 10);
  save_mesh_srv_ = nh_.advertiseService("save_mesh", &FusionServer::onSaveMesh, this);
  save_volume_srv_ = nh_.advertiseService("save_volume", &FusionServer::onSaveVolume, this);
  load_volume_srv_ = nh_.advertiseService("load_volume", &FusionServer::onLoadVolume, this);
  mesh_timer_ =
      nh_.createTimer(ros::Duration(params_.mesh_period_s), &FusionServer::onMeshTimer, this);
  status_timer_ =
      nh_.createTimer(ros::Duration(params_.status_period_s), &FusionServer::onStatusTimer, this);

  status_.max_blocks = static_cast<std::uint32_t>(volume_->config().max_blocks);
  diagnostics_.setBlocks(volume_->numBlocks(), volume_->config().max_blocks);
  status_.num_blocks = static_cast<std::uint32_t>(volume_->numBlocks());
  if (volume_->numBlocks() > 0) {
    extractor_.rebuildAll(*volume_);
    mesh_published_dirty_ = true;
  }
  ROS_INFO(
      "asu_fusion: voxel %.3f m, blocks of %d^3, truncation %.3f m, max %zu blocks, map frame '%s'",
      volume_->config().voxel_size_m, volume_->config().block_size_voxels,
      volume_->config().truncation_distance_m, volume_->config().max_blocks,
      params_.map_frame.c_str());
}

void FusionServer::dropFrame(FrameProblem problem, const std::string& reason) {
  diagnostics_.frameDropped(problem, reason);
  ++status_.frames_dropped;
  status_.last_error = reason;
  ROS_ERROR_THROTTLE(2.0, "asu_fusion: frame dropped (%lu so far): %s",
                     static_cast<unsigned long>(status_.frames_dropped), reason.c_str());
  publishStatus();
}

void FusionServer::onFrame(const Image::ConstPtr& depth, const Image::ConstPtr& rgb,
                           const CameraInfo::ConstPtr& info) {
  diagnostics_.frameReceived();
  PinholeCamera camera;
  if (Status s = ros_common::CameraFromCameraInfo(*info, &camera); !s.ok()) {
    return dropFrame(FrameProblem::kBadCameraInfo, s.message());
  }
  auto size_of = [](const auto& m) {
    return std::to_string(m.width) + "x" + std::to_string(m.height);
  };
  if (depth->width != info->width || depth->height != info->height) {
    return dropFrame(FrameProblem::kSizeMismatch, "depth image is " + size_of(*depth) +
                                                      " but camera_info says " + size_of(*info));
  }
  if (rgb->width != info->width || rgb->height != info->height) {
    return dropFrame(FrameProblem::kSizeMismatch, "colour image is " + size_of(*rgb) +
                                                      " but camera_info says " + size_of(*info));
  }
  if (Status s = ros_common::DepthImageFromMsg(*depth, &depth_); !s.ok()) {
    return dropFrame(FrameProblem::kBadEncoding, s.message());
  }
  if (Status s = ColorFromImageMsg(*rgb, &rgb_); !s.ok()) {
    return dropFrame(FrameProblem::kBadEncoding, s.message());
  }

  Isometry3d T_map_optical;
  try {
    const geometry_msgs::TransformStamped t =
        tf_buffer_.lookupTransform(params_.map_frame, depth->header.frame_id, depth->header.stamp,
                                   ros::Duration(params_.tf_timeout_s));
    T_map_optical = ros_common::IsometryFromTransformMsg(t.transform);
  } catch (const tf2::TransformException& e) {
    return dropFrame(FrameProblem::kNoTransform,
                     "no transform " + params_.map_frame + " <- '" + depth->header.frame_id +
                         "' at " + std::to_string(depth->header.stamp.toSec()) + " s: " + e.what());
  }

  const Stopwatch watch;
  const ColorImageView color_view{camera.width_px, camera.height_px, rgb_.data()};
  IntegrationResult result;
  if (Status s = integrator_.integrate(depth_.view(), &color_view, camera, T_map_optical,
                                       volume_.get(), &result);
      !s.ok()) {
    return dropFrame(FrameProblem::kIntegrationFailed, s.message());
  }
  status_.pixels_skipped_last = result.pixels_invalid;
  if (result.pixels_used == 0) {
    return dropFrame(FrameProblem::kNoValidDepth,
                     "no valid depth pixel (" + std::to_string(result.pixels_invalid) +
                         " invalid, " + std::to_string(result.pixels_out_of_range) +
                         " outside [min_depth_m, max_depth_m])");
  }
  status_.integrate_ms_last = watch.elapsedMs();
  ++status_.frames_integrated;
  status_.changed_blocks_last = static_cast<std::uint32_t>(result.changed_blocks.size());
  status_.num_blocks = static_cast<std::uint32_t>(volume_->numBlocks());
  diagnostics_.frameIntegrated((ros::Time::now() - depth->header.stamp).toSec() * 1e3,
                               status_.integrate_ms_last);
  diagnostics_.setBlocks(volume_->numBlocks(), volume_->config().max_blocks);
  last_stamp_ = depth->header.stamp;
  if (result.blocks_refused > 0) {
    ROS_WARN_THROTTLE(
        5.0, "asu_fusion: max_blocks (%zu) reached: %zu new blocks not allocated in this frame",
        volume_->config().max_blocks, result.blocks_refused);
  }
  mesh_dirty_.insert(result.changed_blocks.begin(), result.changed_blocks.end());
  if (blocks_pub_.getNumSubscribers() > 0 && !result.changed_blocks.empty()) {
    std_msgs::Header header;
    header.stamp = depth->header.stamp;
    header.frame_id = params_.map_frame;
    asu_msgs::TsdfBlocksPtr msg(new asu_msgs::TsdfBlocks);
    ToTsdfBlocksMsg(*volume_, result.changed_blocks, false, status_.frames_integrated, header,
                    msg.get());
    blocks_pub_.publish(msg);
  }
  publishStatus();
}

void FusionServer::onTsdfSubscriberConnect(const ros::SingleSubscriberPublisher& pub) {
  if (volume_->numBlocks() == 0) return;
  std_msgs::Header header;
  header.stamp = last_stamp_;
  header.frame_id = params_.map_frame;
  asu_msgs::TsdfBlocks msg;
  ToTsdfBlocksMsg(*volume_, volume_->blockIndices(), true, status_.frames_integrated, header, &msg);
  pub.publish(msg);
}

void FusionServer::updateMesh() {
  if (mesh_dirty_.empty()) return;
  extractor_.update(*volume_, std::vector<BlockIndex>(mesh_dirty_.begin(), mesh_dirty_.end()));
  mesh_dirty_.clear();
  mesh_published_dirty_ = true;
}

void FusionServer::publishMesh() {
  if (!mesh_published_dirty_) return;
  mesh_published_dirty_ = false;
  const TriangleMesh mesh = extractor_.wholeMesh();
  std_msgs::Header header;
  header.stamp = last_stamp_;
  header.frame_id = params_.map_frame;
  if (!mesh.triangles.empty()) {
    visualization_msgs::MarkerPtr marker(new visualization_msgs::Marker);
    ToMeshMarker(mesh, header, marker.get());
    mesh_pub_.publish(marker);
  }
  sensor_msgs::PointCloud2Ptr cloud(new sensor_msgs::PointCloud2);
  ToSurfaceCloudMsg(mesh, header, cloud.get());
  points_pub_.publish(cloud);
}

void FusionServer::onMeshTimer(const ros::TimerEvent&) {
  updateMesh();
  publishMesh();
}

void FusionServer::publishStatus() {
  status_.header.stamp = ros::Time::now();
  status_.header.frame_id = params_.map_frame;
  status_.num_blocks = static_cast<std::uint32_t>(volume_->numBlocks());
  status_pub_.publish(status_);
}

bool FusionServer::onSaveMesh(asu_msgs::FilePath::Request& req, asu_msgs::FilePath::Response& res) {
  updateMesh();
  const TriangleMesh mesh = extractor_.wholeMesh();
  const Status s = SaveMeshPly(mesh, req.path);
  res.success = s.ok();
  res.message = s.ok()
                    ? "saved " + std::to_string(mesh.triangles.size()) + " triangles to " + req.path
                    : s.message();
  if (!s.ok()) ROS_ERROR("asu_fusion: save_mesh: %s", s.message().c_str());
  return true;
}

bool FusionServer::onSaveVolume(asu_msgs::FilePath::Request& req,
                                asu_msgs::FilePath::Response& res) {
  const Status s = SaveVolume(*volume_, req.path);
  res.success = s.ok();
  res.message = s.ok() ? "saved " + std::to_string(volume_->numBlocks()) + " blocks to " + req.path
                       : s.message();
  if (!s.ok()) ROS_ERROR("asu_fusion: save_volume: %s", s.message().c_str());
  return true;
}

bool FusionServer::onLoadVolume(asu_msgs::FilePath::Request& req,
                                asu_msgs::FilePath::Response& res) {
  const Status s = LoadVolume(req.path, volume_.get());
  res.success = s.ok();
  if (!s.ok()) {
    res.message = s.message() + " (the current volume is kept)";
    ROS_ERROR("asu_fusion: load_volume: %s", res.message.c_str());
    return true;
  }
  res.message = "loaded " + std::to_string(volume_->numBlocks()) + " blocks from " + req.path;
  ROS_INFO("asu_fusion: %s", res.message.c_str());
  mesh_dirty_.clear();
  extractor_.rebuildAll(*volume_);
  mesh_published_dirty_ = true;
  publishMesh();
  // Consumers of tsdf_blocks must resynchronise: the whole volume, flagged as such.
  std_msgs::Header header;
  header.stamp = last_stamp_;
  header.frame_id = params_.map_frame;
  asu_msgs::TsdfBlocksPtr msg(new asu_msgs::TsdfBlocks);
  ToTsdfBlocksMsg(*volume_, volume_->blockIndices(), true, status_.frames_integrated, header,
                  msg.get());
  blocks_pub_.publish(msg);
  publishStatus();
  return true;
}

}  // namespace asu::fusion
