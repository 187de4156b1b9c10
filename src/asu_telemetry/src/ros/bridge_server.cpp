#include "asu_telemetry/ros/bridge_server.h"

#include <chrono>
#include <cmath>

#include "asu_telemetry/ros/bridge_topics.h"
#include "asu_telemetry/ros/ros_conversions.h"

namespace asu::telemetry {

namespace {

constexpr double kFlushPeriodS = 0.02;  // pending messages wait at most this beyond their slot

double MonotonicS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::int64_t UtimeNow() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

BridgeServer::BridgeServer(ros::NodeHandle nh, ros::NodeHandle nh_private, BridgeParams params,
                           std::unique_ptr<TelemetryPublisher> publisher)
    : nh_(nh),
      params_(std::move(params)),
      publisher_(std::move(publisher)),
      diagnostics_(nh_, nh_private, publisher_.get()),
      tf_listener_(tf_buffer_) {
  const double retry_s = publisher_->config().retry_period_s;
  if (publisher_->start(MonotonicS())) {
    ROS_INFO("asu_lcm_bridge: LCM up on %s, channels %s*", params_.lcm_url.c_str(),
             publisher_->config().channels.prefix.c_str());
  } else {
    ROS_ERROR(
        "asu_lcm_bridge: %s. The bridge keeps running on the ROS side and retries every "
        "%.1f s.",
        publisher_->link().error().c_str(), retry_s);
  }
  const uint32_t q = 10;
  using OdomCallback = boost::function<void(const nav_msgs::Odometry::ConstPtr&)>;
  subs_.push_back(nh_.subscribe<nav_msgs::Odometry>(
      topics::kOdom, q, OdomCallback([this](const nav_msgs::Odometry::ConstPtr& m) {
        onOdom(m, PoseSource::kOdom);
      })));
  subs_.push_back(nh_.subscribe<nav_msgs::Odometry>(
      topics::kGroundTruth, q, OdomCallback([this](const nav_msgs::Odometry::ConstPtr& m) {
        onOdom(m, PoseSource::kGroundTruth);
      })));
  subs_.push_back(nh_.subscribe(topics::kCollisions, 50, &BridgeServer::onCollision, this));
  subs_.push_back(nh_.subscribe(topics::kPlannerStatus, q, &BridgeServer::onPlannerStatus, this));
  subs_.push_back(nh_.subscribe(topics::kPlannerNbv, q, &BridgeServer::onNbv, this));
  subs_.push_back(nh_.subscribe(topics::kPlannerPath, 2, &BridgeServer::onPath, this));
  subs_.push_back(nh_.subscribe(topics::kDiagnostics, 50, &BridgeServer::onDiagnostics, this));
  subs_.push_back(nh_.subscribe(topics::kFusionStatus, q, &BridgeServer::onFusionStatus, this));
  subs_.push_back(
      nh_.subscribe(topics::kOccupancyStatus, q, &BridgeServer::onOccupancyStatus, this));
  subs_.push_back(nh_.subscribe(topics::kSemanticStatus, q, &BridgeServer::onSemanticStatus, this));
  subs_.push_back(
      nh_.subscribe(topics::kSemanticObjects, 2, &BridgeServer::onSemanticObjects, this));
  subs_.push_back(nh_.subscribe(topics::kObstacleMap, 1, &BridgeServer::onGrid, this));
  subs_.push_back(nh_.subscribe(topics::kRefereeScore, q, &BridgeServer::onRefereeScore, this));
  const double pose_hz = publisher_->config().channels.maxRateHz(Channel::kPose);
  if (pose_hz > 0.0) {
    pose_timer_ =
        nh_.createWallTimer(ros::WallDuration(1.0 / pose_hz), &BridgeServer::onPoseTimer, this);
  }
  flush_timer_ =
      nh_.createWallTimer(ros::WallDuration(kFlushPeriodS), &BridgeServer::onFlushTimer, this);
}

BridgeServer::~BridgeServer() { publisher_->shutdown(); }

void BridgeServer::send(Channel channel, const Record& record, const std::string& subkey) {
  publisher_->publish(channel, record, UtimeNow(), MonotonicS(), subkey);
}

void BridgeServer::reject(BridgeProblem problem, const std::string& topic, const std::string& why) {
  diagnostics_.problem(problem);
  ROS_ERROR_THROTTLE(2.0, "asu_lcm_bridge: %s ignored: %s (%lu such so far)", topic.c_str(),
                     why.c_str(), static_cast<unsigned long>(diagnostics_.count(problem)));
}

void BridgeServer::onOdom(const nav_msgs::Odometry::ConstPtr& msg, PoseSource source) {
  diagnostics_.inputReceived();
  RobotPose pose;
  if (Status s = ros_conv::FromRos(*msg, source, pan_rad_, &pose); !s.ok()) {
    return reject(BridgeProblem::kNonFinitePose,
                  source == PoseSource::kOdom ? topics::kOdom : topics::kGroundTruth, s.message());
  }
  send(source == PoseSource::kOdom ? Channel::kOdom : Channel::kGroundTruth, pose);
}

void BridgeServer::onPoseTimer(const ros::WallTimerEvent&) {
  geometry_msgs::TransformStamped T_map_base;
  try {
    T_map_base = tf_buffer_.lookupTransform(params_.map_frame, params_.base_frame, ros::Time(0));
  } catch (const tf2::TransformException& e) {
    diagnostics_.problem(BridgeProblem::kNoTransform);
    ROS_WARN_THROTTLE(10.0, "asu_lcm_bridge: no ASU_POSE yet: no transform %s -> %s: %s",
                      params_.map_frame.c_str(), params_.base_frame.c_str(), e.what());
    return;
  }
  try {
    const geometry_msgs::TransformStamped T_base_pan =
        tf_buffer_.lookupTransform(params_.base_frame, params_.pan_frame, ros::Time(0));
    double pan = kUnknown;
    if (ros_conv::YawFromQuaternion(T_base_pan.transform.rotation, &pan).ok()) pan_rad_ = pan;
  } catch (const tf2::TransformException&) {
    pan_rad_ = kUnknown;  // a robot without a pan joint
  }
  // Nothing new (the simulation paused): no duplicate.
  if (T_map_base.header.stamp == last_pose_stamp_ && !last_pose_stamp_.isZero()) return;
  RobotPose pose;
  if (Status s = ros_conv::FromRos(T_map_base, pan_rad_, &pose); !s.ok()) {
    return reject(BridgeProblem::kNonFinitePose,
                  "tf " + params_.map_frame + " -> " + params_.base_frame, s.message());
  }
  last_pose_stamp_ = T_map_base.header.stamp;
  send(Channel::kPose, pose);
}

void BridgeServer::onCollision(const asu_msgs::CollisionEvent::ConstPtr& msg) {
  diagnostics_.inputReceived();
  Collision c;
  ros_conv::FromRos(*msg, &c);
  send(Channel::kCollision, c);
}

void BridgeServer::onPlannerStatus(const asu_msgs::PlannerStatus::ConstPtr& msg) {
  diagnostics_.inputReceived();
  PlannerStatus status;
  if (Status s = ros_conv::FromRos(*msg, &status); !s.ok()) {
    return reject(BridgeProblem::kPlannerStageMismatch, topics::kPlannerStatus, s.message());
  }
  send(Channel::kPlanner, status);
}

void BridgeServer::onNbv(const geometry_msgs::PoseStamped::ConstPtr& msg) {
  diagnostics_.inputReceived();
  NbvTarget nbv;
  if (Status s = ros_conv::FromRos(*msg, &nbv); !s.ok()) {
    return reject(BridgeProblem::kNonFiniteNbv, topics::kPlannerNbv, s.message());
  }
  send(Channel::kNbv, nbv);
}

void BridgeServer::onPath(const nav_msgs::Path::ConstPtr& msg) {
  diagnostics_.inputReceived();
  PlanSummary plan;
  if (Status s = ros_conv::FromRos(*msg, params_.max_path_poses, &plan); !s.ok()) {
    return reject(BridgeProblem::kNonFinitePath, topics::kPlannerPath, s.message());
  }
  send(Channel::kPath, plan);
}

void BridgeServer::onDiagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& msg) {
  diagnostics_.inputReceived();
  if (msg->status.empty()) {
    diagnostics_.emptyDiagnosticArray();
    return;
  }
  const double stamp_s = msg->header.stamp.toSec();
  for (const diagnostic_msgs::DiagnosticStatus& status : msg->status) {
    NodeHealth health;
    if (Status s = ros_conv::FromRos(status, stamp_s, &health); !s.ok()) {
      reject(BridgeProblem::kBadDiagnosticStatus, topics::kDiagnostics, s.message());
      continue;
    }
    send(Channel::kHealth, health, health.name);
  }
}

void BridgeServer::onFusionStatus(const asu_msgs::FusionStatus::ConstPtr& msg) {
  diagnostics_.inputReceived();
  FusionStats stats;
  ros_conv::FromRos(*msg, &stats);
  send(Channel::kFusion, stats);
}

void BridgeServer::onOccupancyStatus(const asu_msgs::OccupancyStatus::ConstPtr& msg) {
  diagnostics_.inputReceived();
  OccupancyStats stats;
  ros_conv::FromRos(*msg, &stats);
  send(Channel::kOccupancy, stats);
}

void BridgeServer::onSemanticStatus(const asu_msgs::SemanticStatus::ConstPtr& msg) {
  diagnostics_.inputReceived();
  SemanticStats stats;
  ros_conv::FromRos(*msg, &stats);
  send(Channel::kSemantic, stats);
}

void BridgeServer::onSemanticObjects(const asu_msgs::SemanticObjects::ConstPtr& msg) {
  diagnostics_.inputReceived();
  ObjectList objects;
  ros_conv::FromRos(*msg, &objects);
  send(Channel::kObjects, objects);
}

void BridgeServer::onGrid(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  diagnostics_.inputReceived();
  Grid2d grid;
  if (Status s = ros_conv::FromRos(*msg, &grid); !s.ok()) {
    return reject(BridgeProblem::kBadGrid, topics::kObstacleMap, s.message());
  }
  send(Channel::kGrid, grid);
}

void BridgeServer::onRefereeScore(const asu_msgs::ExplorationScore::ConstPtr& msg) {
  diagnostics_.inputReceived();
  RefereeScore score;
  if (Status s = ros_conv::FromRos(*msg, &score); !s.ok()) {
    return reject(BridgeProblem::kBadRefereeScore, topics::kRefereeScore, s.message());
  }
  send(Channel::kReferee, score);
}

void BridgeServer::onFlushTimer(const ros::WallTimerEvent&) {
  switch (publisher_->tick(MonotonicS())) {
    case LinkEvent::kConnected:
      ROS_INFO("asu_lcm_bridge: LCM up on %s after %d attempts", params_.lcm_url.c_str(),
               publisher_->link().attempts());
      break;
    case LinkEvent::kStillDown:
      ROS_WARN_THROTTLE(30.0,
                        "asu_lcm_bridge: LCM still down (%d attempts): %s; retrying every %.1f s",
                        publisher_->link().attempts(), publisher_->link().error().c_str(),
                        publisher_->config().retry_period_s);
      break;
    case LinkEvent::kNone:
      break;
  }
  diagnostics_.update();
}

}  // namespace asu::telemetry
