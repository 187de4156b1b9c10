#include "asu_sim/ros/sim_server.h"

#include <asu_msgs/CollisionEvent.h>
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <cmath>

#include "asu_core/timing.h"
#include "asu_ros_common/ros/conversions.h"
#include "asu_sim/ground_truth.h"
#include "asu_sim/navigability.h"
#include "asu_sim/observable_surface.h"
#include "asu_sim/ros/sim_msg_conversions.h"
#include "asu_sim/scene_source.h"

namespace asu::sim {

SimServer::SimServer(ros::NodeHandle nh, ros::NodeHandle nh_private, SimNodeParams params,
                     std::unique_ptr<Simulator> sim)
    : nh_(nh),
      params_(std::move(params)),
      sim_(std::move(sim)),
      diagnostics_(nh_, nh_private, params_.real_time_factor) {
  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  rgb_pub_ = nh_.advertise<sensor_msgs::Image>("camera/rgb/image_raw", 2);
  depth_pub_ = nh_.advertise<sensor_msgs::Image>("camera/depth/image_raw", 2);
  rgb_info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("camera/rgb/camera_info", 2);
  depth_info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("camera/depth/camera_info", 2);
  class_pub_ = nh_.advertise<sensor_msgs::Image>("camera/semantic/image_raw", 2);
  instance_pub_ = nh_.advertise<sensor_msgs::Image>("camera/instance/image_raw", 2);
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 10);
  gt_odom_pub_ = nh_.advertise<nav_msgs::Odometry>("ground_truth/odom", 10);
  collision_pub_ = nh_.advertise<asu_msgs::CollisionEvent>("collisions", 10);
  cmd_vel_sub_ = nh_.subscribe("cmd_vel", 10, &SimServer::onCmdVel, this);
  pan_cmd_sub_ = nh_.subscribe("camera/pan_cmd", 10, &SimServer::onPanCmd, this);
  reset_srv_ = nh_.advertiseService("reset_sim", &SimServer::onReset, this);
  load_srv_ = nh_.advertiseService("load_scene", &SimServer::onLoadScene, this);
  save_gt_srv_ = nh_.advertiseService("save_ground_truth", &SimServer::onSaveGroundTruth, this);
  publishStaticTf();
  next_odom_time_s_ = sim_->timeS();
}

void SimServer::spin() {
  const ros::WallTime start_wall = ros::WallTime::now();
  const double start_sim_s = sim_->timeS();
  while (ros::ok()) {
    stepOnce();
    ros::spinOnce();
    if (params_.real_time_factor > 0.0) {
      // Sleep until wall time catches up with simulated time / real_time_factor.
      const double due_wall_s = (sim_->timeS() - start_sim_s) / params_.real_time_factor;
      const double ahead_s = due_wall_s - (ros::WallTime::now() - start_wall).toSec();
      if (ahead_s > 0.0) ros::WallDuration(ahead_s).sleep();
    }
  }
}

void SimServer::stepOnce() {
  const Stopwatch watch;
  const CameraFrame* frame = sim_->step(params_.clock_step_s);
  publishClock();
  const ros::Time stamp(sim_->timeS());
  // tf goes out at the odometry rate and at every camera frame's exact stamp, so consumers of the
  // images never extrapolate; never twice with one stamp (tf2 rejects repeated data).
  const bool odom_due = sim_->timeS() + 1e-9 >= next_odom_time_s_;
  if (odom_due) {
    publishOdometry(stamp);
    while (next_odom_time_s_ <= sim_->timeS() + 1e-9) next_odom_time_s_ += 1.0 / params_.odom_rate_hz;
  }
  if (odom_due || frame) publishTf(stamp);
  if (frame) publishCamera(*frame);
  publishCollisions();
  diagnostics_.stepDone(watch.elapsedMs(), sim_->timeS(), frame != nullptr);
}

void SimServer::publishClock() {
  rosgraph_msgs::Clock clock;
  clock.clock = ros::Time(sim_->timeS());
  clock_pub_.publish(clock);
}

void SimServer::publishStaticTf() {
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time(sim_->timeS());
  t.header.frame_id = params_.pan_frame;
  t.child_frame_id = params_.optical_frame;
  t.transform = ros_common::ToTransformMsg(T_pan_optical());
  static_tf_.sendTransform(t);
}

void SimServer::publishOdometry(const ros::Time& stamp) {
  const RobotPhysics& robot = sim_->robot();
  const WheelOdometry& odom = sim_->odometry();
  const Pose2d truth = robot.pose();
  nav_msgs::Odometry msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = params_.odom_frame;
  msg.child_frame_id = params_.base_frame;
  ros_conv::ToOdometry(odom.pose(), odom.linearVelocityMps(), odom.angularVelocityRadps(), &msg);
  odom_pub_.publish(msg);

  const double yaw = truth.yaw_rad;
  const Vector3d v_map = robot.linearVelocityMps();
  const double forward_mps = std::cos(yaw) * v_map.x() + std::sin(yaw) * v_map.y();
  nav_msgs::Odometry gt;
  gt.header.stamp = stamp;
  gt.header.frame_id = params_.map_frame;
  gt.child_frame_id = params_.base_frame;
  ros_conv::ToOdometry(truth, forward_mps, robot.yawRateRadps(), &gt);
  gt_odom_pub_.publish(gt);
}

void SimServer::publishTf(const ros::Time& stamp) {
  const RobotPhysics& robot = sim_->robot();
  const WheelOdometry& odom = sim_->odometry();
  const Pose2d truth = robot.pose();
  // map -> odom absorbs the odometry error so that map -> base_link is the true pose (REP-105).
  const Isometry3d T_odom_base = IsometryFromPose2d(odom.pose());
  const Isometry3d T_map_base = IsometryFromPose2d(truth);
  std::vector<geometry_msgs::TransformStamped> tfs(3);
  tfs[0].header.frame_id = params_.map_frame;
  tfs[0].child_frame_id = params_.odom_frame;
  tfs[0].transform = ros_common::ToTransformMsg(T_map_base * T_odom_base.inverse());
  tfs[1].header.frame_id = params_.odom_frame;
  tfs[1].child_frame_id = params_.base_frame;
  tfs[1].transform = ros_common::ToTransformMsg(T_odom_base);
  tfs[2].header.frame_id = params_.base_frame;
  tfs[2].child_frame_id = params_.pan_frame;
  tfs[2].transform = ros_common::ToTransformMsg(T_base_pan(sim_->config().robot, robot.panRad()));
  for (auto& t : tfs) t.header.stamp = stamp;
  tf_.sendTransform(tfs);
}

void SimServer::publishCamera(const CameraFrame& frame) {
  std_msgs::Header header;
  header.stamp = ros::Time(frame.stamp_s);
  header.frame_id = params_.optical_frame;
  // Messages are only built for topics somebody listens to; rendering itself always runs so the
  // noise sequence (and thus every image) does not depend on who subscribes.
  auto publish_image = [&](ros::Publisher& pub, void (*convert)(const RenderedFrame&, sensor_msgs::Image*)) {
    if (pub.getNumSubscribers() == 0) return;
    sensor_msgs::ImagePtr msg(new sensor_msgs::Image);
    msg->header = header;
    convert(frame.images, msg.get());
    pub.publish(msg);
  };
  publish_image(rgb_pub_, &ros_conv::ToRgbImage);
  publish_image(depth_pub_, &ros_conv::ToDepthImage);
  publish_image(class_pub_, &ros_conv::ToClassImage);
  publish_image(instance_pub_, &ros_conv::ToInstanceImage);
  sensor_msgs::CameraInfo info;
  ros_common::ToCameraInfo(sim_->config().render.camera, &info);
  info.header = header;
  rgb_info_pub_.publish(info);
  depth_info_pub_.publish(info);
}

void SimServer::publishCollisions() {
  for (const CollisionEvent& c : sim_->robot().takeNewCollisions()) {
    asu_msgs::CollisionEvent msg;
    msg.header.stamp = ros::Time(sim_->timeS());
    msg.header.frame_id = params_.map_frame;
    msg.position.x = c.position_map_m.x();
    msg.position.y = c.position_map_m.y();
    msg.position.z = c.position_map_m.z();
    msg.instance_id = c.instance_id;
    msg.class_id = c.class_id;
    msg.object_name = c.object_name;
    msg.total_collisions = sim_->robot().totalCollisions();
    collision_pub_.publish(msg);
    diagnostics_.collision(c.object_name, sim_->robot().totalCollisions());
    ROS_WARN_THROTTLE(1.0, "collision with %s (%s) at (%.2f, %.2f); %u so far", c.object_name.c_str(),
                      ClassName(c.class_id), c.position_map_m.x(), c.position_map_m.y(),
                      sim_->robot().totalCollisions());
  }
}

void SimServer::onCmdVel(const geometry_msgs::Twist::ConstPtr& msg) {
  const double v = msg->linear.x, w = msg->angular.z;
  diagnostics_.cmdVelReceived();
  if (!sim_->robot().setCommand(v, w)) {
    ++rejected_commands_;
    diagnostics_.cmdVelRejected();
    ROS_WARN_THROTTLE(2.0, "cmd_vel ignored: non-finite command (v=%f, w=%f); %lu rejected so far", v, w,
                      static_cast<unsigned long>(rejected_commands_));
    return;
  }
  const RobotConfig& r = sim_->config().robot;
  if (std::abs(v) > r.max_linear_speed_mps || std::abs(w) > r.max_angular_speed_radps) {
    diagnostics_.cmdVelClamped();
    ROS_WARN_THROTTLE(5.0, "cmd_vel (%.3f m/s, %.3f rad/s) clamped to the limits (%.3f m/s, %.3f rad/s)", v,
                      w, r.max_linear_speed_mps, r.max_angular_speed_radps);
  }
}

void SimServer::onPanCmd(const std_msgs::Float64::ConstPtr& msg) {
  diagnostics_.panCmdReceived();
  if (!sim_->robot().setPanTarget(msg->data)) {
    ++rejected_commands_;
    diagnostics_.panCmdRejected();
    ROS_WARN_THROTTLE(2.0, "camera/pan_cmd ignored: non-finite angle %f", msg->data);
  }
}

bool SimServer::onReset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  sim_->reset();
  res.success = true;
  res.message = "robot reset to the start pose of scene " + sim_->scene().name;
  ROS_INFO("%s", res.message.c_str());
  return true;
}

bool SimServer::onLoadScene(asu_msgs::LoadScene::Request& req, asu_msgs::LoadScene::Response& res) {
  SceneRequest request;
  request.path = req.path;
  request.seed = req.seed;
  request.class_map_path = req.class_map_path;
  request.house = params_.house;
  Scene scene;
  std::vector<std::string> report;
  const Status s = LoadSceneFromRequest(request, &scene, &report);
  res.success = s.ok();
  if (!s.ok()) {
    res.message = "scene not loaded, the current scene stays: " + s.message();
    ROS_ERROR("%s", res.message.c_str());
    return true;
  }
  if (params_.start_clearance_m > 0.0) {
    const RobotConfig& robot = params_.sim.robot;
    if (Status p = PlaceStartInTheOpen(params_.start_clearance_m, robot.body_radius_m,
                                       robot.camera_height_m, &scene);
        !p.ok()) {
      ROS_WARN("asu_sim: ~start_clearance_m: %s; the scene's own start pose is kept",
               p.message().c_str());
    }
  }
  sim_->setScene(std::move(scene));
  res.message.clear();
  for (const std::string& line : report) res.message += line + "\n";
  ROS_INFO("%s", res.message.c_str());
  return true;
}

bool SimServer::onSaveGroundTruth(asu_msgs::SaveGroundTruth::Request& req,
                                  asu_msgs::SaveGroundTruth::Response& res) {
  const double voxel_size_m = req.voxel_size_m > 0.0 ? req.voxel_size_m : kDefaultVoxelSizeM;
  if (!std::isfinite(voxel_size_m) || voxel_size_m < 0.005 || voxel_size_m > 1.0) {
    res.success = false;
    res.message = "voxel_size_m must be in [0.005, 1] m";
    return true;
  }
  GroundTruthGrid grid = ComputeGroundTruth(sim_->scene(), voxel_size_m);
  std::string what = "voxels";
  if (req.observable_only) {
    ObservableStats stats;
    grid = ObservableGroundTruth(sim_->scene(), grid, params_.sim.robot, params_.sim.render,
                                 ObservableConfig(), &stats);
    what = "observable voxels (" + std::to_string(stats.unobservable) + " unobservable left out, " +
           std::to_string(stats.poses) + " camera poses)";
  }
  const Status s = SaveGroundTruthPly(grid, req.path);
  res.success = s.ok();
  res.num_voxels = grid.voxels.size();
  res.message = s.ok() ? "wrote " + std::to_string(grid.voxels.size()) + " " + what + " to " + req.path : s.message();
  return true;
}

}  // namespace asu::sim
