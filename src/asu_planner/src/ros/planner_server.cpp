#include "asu_planner/ros/planner_server.h"

#include <asu_msgs/PlannerStatus.h>
#include <asu_msgs/ViewScoringField.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Path.h>
#include <std_msgs/Float64.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>

#include "asu_occupancy/ros/occupancy_msg_conversions.h"
#include "asu_planner/ros/planner_markers.h"
#include "asu_planner/ros/planner_msg_conversions.h"

namespace asu::planner {

PlannerServer::PlannerServer(ros::NodeHandle nh, ros::NodeHandle nh_private,
                             PlannerNodeParams params)
    : nh_(nh),
      params_(std::move(params)),
      planner_(params_.planner),
      tf_listener_(tf_buffer_),
      diagnostics_(nh, nh_private) {
  info_sub_ = nh_.subscribe("occupancy_info", 2, &PlannerServer::onOccupancyInfo, this);
  grid_sub_ = nh_.subscribe("obstacle_map", 2, &PlannerServer::onObstacleMap, this);
  // Semantic updates are incremental: never drop one (a generous queue).
  semantic_sub_ = nh_.subscribe("semantic/blocks", 50, &PlannerServer::onSemanticBlocks, this);
  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  pan_pub_ = nh_.advertise<std_msgs::Float64>("camera/pan_cmd", 10);
  nbv_pub_ = nh_.advertise<geometry_msgs::PoseStamped>("planner/nbv", 1, true);
  path_pub_ = nh_.advertise<nav_msgs::Path>("planner/path", 1, true);
  vsf_pub_ = nh_.advertise<asu_msgs::ViewScoringField>("planner/vsf", 1, true);
  status_pub_ = nh_.advertise<asu_msgs::PlannerStatus>("planner/status", 10, true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("planner/markers", 1, true);
  control_timer_ = nh_.createTimer(ros::Duration(1.0 / params_.control_rate_hz),
                                   &PlannerServer::onControl, this);
  ROS_INFO("asu_planner: objective %s, path %s, camera %s, movement %s; waiting for maps",
           ObjectiveName(params_.planner.objective), PathModeName(params_.planner.lattice.path_mode),
           CameraModeName(params_.planner.lattice.camera_mode),
           MovementFormName(params_.planner.vsf.movement));
}

void PlannerServer::reject(PlannerProblem problem, const std::string& topic,
                           const std::string& why) {
  diagnostics_.problem(problem);
  ROS_ERROR_THROTTLE(2.0, "asu_planner: %s ignored: %s (%lu such so far)", topic.c_str(),
                     why.c_str(), static_cast<unsigned long>(diagnostics_.count(problem)));
}

void PlannerServer::onOccupancyInfo(const asu_msgs::OccupancyInfo::ConstPtr& msg) {
  diagnostics_.infoReceived();
  occupancy::OccupancyInfoData data;
  if (Status s = occupancy::ros_conv::FromOccupancyInfoMsg(*msg, &data); !s.ok()) {
    return reject(PlannerProblem::kBadOccupancyInfo, "occupancy_info", s.message());
  }
  if (data.cell_voxels != planner_.info().cellVoxels() ||
      std::abs(data.voxel_size_m - planner_.info().voxelSizeM()) > 1e-9) {
    return reject(PlannerProblem::kBadOccupancyInfo, "occupancy_info",
                  "cells of " + std::to_string(data.cell_voxels) + " voxels of " +
                      std::to_string(data.voxel_size_m) + " m; the planner uses " +
                      std::to_string(planner_.info().cellVoxels()) + " of " +
                      std::to_string(planner_.info().voxelSizeM()) + " m");
  }
  // The message is the full set: cells it no longer has are cleared.
  std::unordered_set<Eigen::Vector3i, IndexHash> now;
  now.reserve(data.cells.size());
  for (const auto& [index, cell] : data.cells) {
    planner_.setGeometryCell(index, cell.known, cell.occupied, cell.frontier,
                             cell.geometry_info_nats);
    now.insert(index);
  }
  for (const Eigen::Vector3i& old : geometry_cells_) {
    if (!now.count(old)) planner_.setGeometryCell(old, 0, 0, 0, 0.f);
  }
  geometry_cells_ = std::move(now);
}

void PlannerServer::onObstacleMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  diagnostics_.gridReceived();
  const auto& info = msg->info;
  if (!(info.resolution > 0.0) || !std::isfinite(info.resolution) ||
      msg->data.size() != static_cast<std::size_t>(info.width) * info.height ||
      !std::isfinite(info.origin.position.x) || !std::isfinite(info.origin.position.y)) {
    return reject(PlannerProblem::kBadObstacleMap, "obstacle_map",
                  "data has " + std::to_string(msg->data.size()) + " cells for " +
                      std::to_string(info.width) + " x " + std::to_string(info.height) +
                      " (resolution " + std::to_string(info.resolution) + ")");
  }
  planner_.setObstacleGrid(occupancy::ros_conv::FromOccupancyGridMsg(*msg),
                           msg->header.stamp.toSec());
}

void PlannerServer::onSemanticBlocks(const asu_msgs::SemanticBlocks::ConstPtr& msg) {
  diagnostics_.semanticReceived();
  if (msg->block_size_voxels != kDefaultBlockSizeVoxels || msg->num_classes == 0 ||
      msg->removed_blocks.size() % 3 != 0) {
    return reject(PlannerProblem::kBadSemanticBlock, "semantic/blocks",
                  "block_size_voxels " + std::to_string(msg->block_size_voxels) +
                      ", num_classes " + std::to_string(msg->num_classes) +
                      ", removed_blocks of length " + std::to_string(msg->removed_blocks.size()));
  }
  if (msg->full_map) planner_.clearSemantic();
  for (std::size_t i = 0; i + 2 < msg->removed_blocks.size(); i += 3) {
    planner_.removeSemanticBlock(
        BlockIndex(msg->removed_blocks[i], msg->removed_blocks[i + 1], msg->removed_blocks[i + 2]));
  }
  for (const asu_msgs::SemanticBlock& b : msg->blocks) {
    SemanticBlockView view;
    if (Status s = ros_conv::ToSemanticBlockView(b, msg->block_size_voxels, msg->num_classes, &view);
        !s.ok()) {
      reject(PlannerProblem::kBadSemanticBlock, "semantic/blocks", s.message());
      continue;
    }
    planner_.setSemanticBlock(view);
  }
}

bool PlannerServer::lookupRobot(const ros::Time& now, Pose2d* pose, double* pan_rad,
                                std::string* error) {
  geometry_msgs::TransformStamped T_map_base, T_base_pan;
  try {
    T_map_base = tf_buffer_.lookupTransform(params_.map_frame, params_.base_frame, ros::Time(0));
    T_base_pan = tf_buffer_.lookupTransform(params_.base_frame, params_.pan_frame, ros::Time(0));
  } catch (const tf2::TransformException& e) {
    diagnostics_.problem(PlannerProblem::kNoTransform);
    *error = std::string("no transform: ") + e.what();
    return false;
  }
  // A static transform (stamp 0) never goes stale.
  const double age_s = (now - T_map_base.header.stamp).toSec();
  if (!T_map_base.header.stamp.isZero() && age_s > params_.tf_timeout_s) {
    diagnostics_.problem(PlannerProblem::kStaleTransform);
    *error = "stale transform " + params_.map_frame + " -> " + params_.base_frame + ": " +
             std::to_string(age_s) + " s old";
    return false;
  }
  const auto& q = T_map_base.transform.rotation;
  const auto& qp = T_base_pan.transform.rotation;
  pose->x_m = T_map_base.transform.translation.x;
  pose->y_m = T_map_base.transform.translation.y;
  pose->yaw_rad = ros_conv::YawOfQuaternion(q.x, q.y, q.z, q.w);
  *pan_rad = ros_conv::YawOfQuaternion(qp.x, qp.y, qp.z, qp.w);
  if (!std::isfinite(pose->x_m) || !std::isfinite(pose->y_m) || !std::isfinite(pose->yaw_rad) ||
      !std::isfinite(*pan_rad)) {
    *error = "the robot's transform is not finite";
    return false;
  }
  return true;
}

void PlannerServer::publishCommand(double linear_mps, double angular_radps, double pan_rad) {
  const bool zero = linear_mps == 0.0 && angular_radps == 0.0;
  if (!(zero && stopped_)) {
    geometry_msgs::Twist t;
    t.linear.x = linear_mps;
    t.angular.z = angular_radps;
    cmd_pub_.publish(t);
  }
  stopped_ = zero;
  std_msgs::Float64 pan;
  pan.data = pan_rad;
  pan_pub_.publish(pan);
}

void PlannerServer::onControl(const ros::TimerEvent&) {
  const ros::Time now = ros::Time::now();
  Pose2d pose;
  double pan_rad = 0.0;
  std::string error;
  if (!lookupRobot(now, &pose, &pan_rad, &error)) {
    if (waiting_reason_ != error) {
      ROS_WARN_THROTTLE(5.0, "asu_planner: waiting, robot stopped: %s", error.c_str());
    }
    waiting_reason_ = error;
    if (!stopped_) publishCommand(0.0, 0.0, 0.0);
    PlannerStatusReport report = planner_.status();
    if (!planner_.finished()) {
      report.state = PlannerState::kWaiting;
      report.reason = error;
    }
    diagnostics_.setStatus(report);
    if ((now - last_status_).toSec() >= 1.0 || now < last_status_) publishStatus(report, now);
    return;
  }
  waiting_reason_.clear();
  const PlannerState before = planner_.state();
  const PlannerCommand cmd = planner_.step(pose, pan_rad, now.toSec());
  publishCommand(cmd.linear_mps, cmd.angular_radps, cmd.pan_rad);
  if (cmd.new_plan) publishPlan(now);
  if (cmd.state_changed) {
    const PlannerStatusReport& r = planner_.status();
    if (planner_.finished()) {
      ROS_INFO("asu_planner: %s: %s (%u views targeted, %u reached)", PlannerStateName(r.state),
               r.reason.c_str(), r.nbv_targets, r.nbv_reached);
    } else if (r.state == PlannerState::kWaiting || before == PlannerState::kWaiting) {
      ROS_INFO("asu_planner: %s%s%s", PlannerStateName(r.state), r.reason.empty() ? "" : ": ",
               r.reason.c_str());
    }
  }
  diagnostics_.setStatus(planner_.status());
  if (cmd.new_plan || cmd.state_changed || (now - last_status_).toSec() >= 1.0 ||
      now < last_status_) {
    publishStatus(planner_.status(), now);
  }
}

void PlannerServer::publishStatus(const PlannerStatusReport& report, const ros::Time& stamp) {
  asu_msgs::PlannerStatus msg;
  ros_conv::ToStatusMsg(report, &msg);
  msg.header.stamp = stamp;
  msg.header.frame_id = params_.map_frame;
  status_pub_.publish(msg);
  last_status_ = stamp;
}

void PlannerServer::publishPlan(const ros::Time& stamp) {
  std_msgs::Header header;
  header.stamp = stamp;
  header.frame_id = params_.map_frame;
  if (const auto& t = planner_.target()) {
    ROS_INFO("asu_planner: next best view (%.2f, %.2f) azimuth %.0f deg: gain %.1f, score %.1f, "
             "%.1f m away; plan %.1f m, %.1f s",
             t->x_m, t->y_m, t->azimuth_rad * 180.0 / M_PI, t->gain, t->score,
             t->travel_distance_m, planner_.plan().length_m, planner_.plan().duration_s);
    geometry_msgs::PoseStamped nbv;
    nbv.header = header;
    ros_conv::ToPoseMsg(*t, &nbv.pose);
    nbv.pose.position.z = params_.planner.vsf.camera_height_m;
    nbv_pub_.publish(nbv);
  }
  nav_msgs::Path path;
  ros_conv::ToPathMsg(planner_.plan(), header, &path);
  path_pub_.publish(path);
  if (vsf_pub_.getNumSubscribers() > 0 &&
      ((stamp - last_vsf_).toSec() >= params_.vsf_publish_min_period_s || stamp < last_vsf_)) {
    asu_msgs::ViewScoringField vsf;
    ros_conv::ToVsfMsg(planner_, &vsf);
    vsf.header = header;
    vsf_pub_.publish(vsf);
    last_vsf_ = stamp;
  }
  if (markers_pub_.getNumSubscribers() > 0) {
    visualization_msgs::MarkerArray markers;
    ros_conv::ToMarkers(planner_, header, &markers);
    markers_pub_.publish(markers);
  }
}

}  // namespace asu::planner
