#include "asu_sim/ros/referee_server.h"

#include <asu_msgs/SaveGroundTruth.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "asu_ros_common/ros/param_reader.h"

namespace asu::sim {

using ros_common::ReadParam;

Status LoadRefereeParams(const ros::NodeHandle& nh, RefereeParams* p) {
  std::string e;
  const bool ok = ReadParam(nh, "rate_hz", &p->rate_hz, &e) &&
                  ReadParam(nh, "service_timeout_s", &p->service_timeout_s, &e) &&
                  ReadParam(nh, "retry_period_s", &p->retry_period_s, &e) &&
                  ReadParam(nh, "voxel_size_m", &p->voxel_size_m, &e) &&
                  ReadParam(nh, "observable_only", &p->observable_only, &e) &&
                  ReadParam(nh, "max_odom_step_m", &p->max_odom_step_m, &e) &&
                  ReadParam(nh, "work_dir", &p->work_dir, &e) &&
                  ReadParam(nh, "summary_path", &p->summary_path, &e) &&
                  ReadParam(nh, "min_object_voxels", &p->coverage.min_object_voxels, &e) &&
                  ReadParam(nh, "furniture_only_objects", &p->coverage.furniture_only_objects, &e);
  if (!ok) return Status::Error(e);
  if (Status s = p->coverage.validate(); !s.ok()) return Status::Error("parameter ~" + s.message());
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(p->rate_hz)) return Status::Error("parameter ~rate_hz must be > 0");
  if (!(std::isfinite(p->service_timeout_s) && p->service_timeout_s >= 0.0)) {
    return Status::Error("parameter ~service_timeout_s must be >= 0");
  }
  if (!positive(p->retry_period_s)) return Status::Error("parameter ~retry_period_s must be > 0");
  if (!(p->voxel_size_m >= 0.005 && p->voxel_size_m <= 1.0)) {
    return Status::Error(
        "parameter ~voxel_size_m must be in [0.005, 1] m (the simulator's limits)");
  }
  if (!positive(p->max_odom_step_m)) return Status::Error("parameter ~max_odom_step_m must be > 0");
  return Status::Ok();
}

namespace {

// Sleeps for duration_s of wall time, waking early when ROS shuts down.
void SleepWall(double duration_s) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(duration_s);
  while (ros::ok() && ros::WallTime::now() < end) ros::WallDuration(0.05).sleep();
}

// Waits up to timeout_s of wall time for the service (sim time does not run before the
// simulator does); quietly, unlike waitForExistence, which logs every call.
bool WaitForService(ros::ServiceClient& client, double timeout_s) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok()) {
    if (client.exists()) return true;
    if (ros::WallTime::now() >= end) return false;
    ros::WallDuration(0.1).sleep();
  }
  return false;
}

// ROS_*_THROTTLE measures ROS time: under sim time it stays silent until the clock has run for
// one period, so a first error would go unseen. This one measures wall time and lets the first
// through.
class WallThrottle {
 public:
  explicit WallThrottle(double period_s) : period_s_(period_s) {}
  bool due() {
    const double now_s = ros::WallTime::now().toSec();
    if (have_last_ && now_s - last_s_ < period_s_) return false;
    have_last_ = true;
    last_s_ = now_s;
    return true;
  }

 private:
  double period_s_;
  bool have_last_ = false;
  double last_s_ = 0.0;
};

}  // namespace

Status FetchGroundTruth(ros::NodeHandle nh, const RefereeParams& params, GroundTruthGrid* grid) {
  ros::ServiceClient client = nh.serviceClient<asu_msgs::SaveGroundTruth>("save_ground_truth");
  const std::string dir = params.work_dir.empty() ? "/tmp" : params.work_dir;
  const std::string path = dir + "/asu_referee_ground_truth_" + std::to_string(::getpid()) + ".ply";
  double wait_s = params.service_timeout_s;
  WallThrottle throttle(30.0);
  while (ros::ok()) {
    std::string error;
    if (!WaitForService(client, wait_s)) {
      error = "service " + client.getService() + " not available";
    } else {
      asu_msgs::SaveGroundTruth srv;
      srv.request.path = path;
      srv.request.voxel_size_m = params.voxel_size_m;
      srv.request.observable_only = params.observable_only;
      if (!client.call(srv)) {
        error = "call to " + client.getService() + " failed";
      } else if (!srv.response.success) {
        error = client.getService() + ": " + srv.response.message;
      } else {
        const Status s = LoadGroundTruthPly(path, grid);
        std::remove(path.c_str());  // a temporary: the simulator can write it again at any time
        if (s.ok() && std::abs(grid->voxel_size_m - params.voxel_size_m) <= 1e-9)
          return Status::Ok();
        error = s.ok() ? "the ground truth has voxel size " + std::to_string(grid->voxel_size_m) +
                             " m, not ~voxel_size_m"
                       : s.message();
      }
      SleepWall(params.retry_period_s);
    }
    if (throttle.due()) {
      ROS_ERROR("asu_sim_referee: no ground truth yet (%s); retrying every %.1f s", error.c_str(),
                params.retry_period_s);
    }
    wait_s = params.retry_period_s;
  }
  return Status::Error("shut down before the ground truth arrived");
}

Status BlockLabelsFromMsg(const asu_msgs::SemanticBlock& msg, BlockIndex* index,
                          CoverageEvaluator::BlockLabels* labels) {
  const BlockIndex b(msg.index[0], msg.index[1], msg.index[2]);
  const std::string where = "block (" + std::to_string(b.x()) + ", " + std::to_string(b.y()) +
                            ", " + std::to_string(b.z()) + ")";
  if (msg.labels.size() != msg.voxels.size()) {
    return Status::Error(where + ": " + std::to_string(msg.voxels.size()) + " voxels but " +
                         std::to_string(msg.labels.size()) + " labels");
  }
  CoverageEvaluator::BlockLabels out;
  out.reserve(msg.voxels.size());
  for (std::size_t i = 0; i < msg.voxels.size(); ++i) {
    if (msg.voxels[i] >= CoverageEvaluator::kVoxelsPerBlock) {
      return Status::Error(where + ": voxels[" + std::to_string(i) + "] = " +
                           std::to_string(msg.voxels[i]) + " is not a linear index below 512");
    }
    if (msg.labels[i] >= kNumClasses) {
      return Status::Error(where + ": labels[" + std::to_string(i) +
                           "] = " + std::to_string(msg.labels[i]) + " is not a class id");
    }
    out.emplace_back(msg.voxels[i], static_cast<ClassId>(msg.labels[i]));
  }
  *index = b;
  *labels = std::move(out);
  return Status::Ok();
}

std::string ExplorationScoreToJson(const asu_msgs::ExplorationScore& m) {
  nlohmann::ordered_json j;
  j["header"] = {{"seq", m.header.seq},
                 {"stamp", {{"secs", m.header.stamp.sec}, {"nsecs", m.header.stamp.nsec}}},
                 {"frame_id", m.header.frame_id}};
  j["gt_voxels"] = m.gt_voxels;
  j["observed_voxels"] = m.observed_voxels;
  j["correct_voxels"] = m.correct_voxels;
  j["observed_fraction"] = m.observed_fraction;
  j["correct_fraction"] = m.correct_fraction;
  j["voxel_accuracy"] = m.voxel_accuracy;
  j["labelled_voxels"] = m.labelled_voxels;
  j["objects_total"] = m.objects_total;
  j["objects_identified"] = m.objects_identified;
  j["distance_m"] = m.distance_m;
  j["time_s"] = m.time_s;
  j["collisions"] = m.collisions;
  return j.dump(2) + "\n";
}

RefereeServer::RefereeServer(ros::NodeHandle nh, RefereeParams params,
                             std::unique_ptr<CoverageEvaluator> evaluator)
    : nh_(nh), params_(std::move(params)), evaluator_(std::move(evaluator)) {
  start_time_ = ros::Time::now();
  score_pub_ = nh_.advertise<asu_msgs::ExplorationScore>("referee/score", 10);
  // A deep queue: the blocks are incremental, so a dropped message would leave stale labels.
  blocks_sub_ = nh_.subscribe("semantic/blocks", 100, &RefereeServer::onBlocks, this);
  odom_sub_ = nh_.subscribe("ground_truth/odom", 100, &RefereeServer::onOdometry, this);
  collision_sub_ = nh_.subscribe("collisions", 100, &RefereeServer::onCollision, this);
  timer_ = nh_.createTimer(ros::Duration(1.0 / params_.rate_hz), &RefereeServer::onTimer, this);
}

void RefereeServer::onBlocks(const asu_msgs::SemanticBlocks::ConstPtr& msg) {
  std::string problem;
  if (msg->block_size_voxels != CoverageEvaluator::kBlockSizeVoxels) {
    problem = "block_size_voxels " + std::to_string(msg->block_size_voxels) + " (8 expected)";
  } else if (!(std::abs(msg->voxel_size_m - evaluator_->voxelSizeM()) <= 1e-6)) {
    problem = "voxel_size_m " + std::to_string(msg->voxel_size_m) +
              " differs from the ground truth's " + std::to_string(evaluator_->voxelSizeM());
  } else if (msg->removed_blocks.size() % 3 != 0) {
    problem = "removed_blocks has " + std::to_string(msg->removed_blocks.size()) +
              " entries, not x, y, z triples";
  }
  if (!problem.empty()) {
    ++rejected_messages_;
    static WallThrottle throttle(10.0);
    if (throttle.due()) {
      ROS_ERROR("asu_sim_referee: semantic/blocks message rejected (%llu so far): %s",
                static_cast<unsigned long long>(rejected_messages_), problem.c_str());
    }
    return;
  }
  if (msg->full_map) evaluator_->clear();
  for (std::size_t i = 0; i + 2 < msg->removed_blocks.size(); i += 3) {
    evaluator_->removeBlock(
        BlockIndex(msg->removed_blocks[i], msg->removed_blocks[i + 1], msg->removed_blocks[i + 2]));
  }
  for (const asu_msgs::SemanticBlock& block : msg->blocks) {
    BlockIndex index;
    CoverageEvaluator::BlockLabels labels;
    Status s = BlockLabelsFromMsg(block, &index, &labels);
    if (s.ok()) s = evaluator_->setBlock(index, labels);
    if (!s.ok()) {
      // The block keeps the labels it had: a bad message never loses what the referee has.
      ++rejected_blocks_;
      static WallThrottle throttle(10.0);
      if (throttle.due()) {
        ROS_ERROR("asu_sim_referee: semantic block rejected (%llu so far): %s",
                  static_cast<unsigned long long>(rejected_blocks_), s.message().c_str());
      }
    }
  }
}

void RefereeServer::onOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
  const double x = msg->pose.pose.position.x, y = msg->pose.pose.position.y;
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  if (have_position_) {
    const double step_m = std::hypot(x - last_x_m_, y - last_y_m_);
    if (step_m <= params_.max_odom_step_m) distance_m_ += step_m;  // longer: a reset or a new scene
  }
  have_position_ = true;
  last_x_m_ = x;
  last_y_m_ = y;
}

void RefereeServer::onCollision(const asu_msgs::CollisionEvent::ConstPtr&) { ++collisions_; }

asu_msgs::ExplorationScore RefereeServer::currentScore() {
  const ros::Time now = ros::Time::now();
  if (start_time_.isZero()) start_time_ = now;
  const CoverageScore s = evaluator_->score();
  asu_msgs::ExplorationScore m;
  m.header.stamp = now;
  m.header.frame_id = "map";
  m.gt_voxels = s.gt_voxels;
  m.observed_voxels = s.observed_voxels;
  m.correct_voxels = s.correct_voxels;
  m.observed_fraction = s.observedFraction();
  m.correct_fraction = s.correctFraction();
  m.voxel_accuracy = s.accuracy();
  m.labelled_voxels = s.labelled_voxels;
  m.objects_total = s.objects_total;
  m.objects_identified = s.objects_identified;
  m.distance_m = distance_m_;
  m.time_s = (now - start_time_).toSec();
  m.collisions = collisions_;
  return m;
}

void RefereeServer::onTimer(const ros::TimerEvent&) {
  const asu_msgs::ExplorationScore m = currentScore();
  score_pub_.publish(m);
  if (Status s = writeSummary(m); !s.ok()) {
    static WallThrottle throttle(30.0);
    if (throttle.due()) ROS_ERROR("asu_sim_referee: ~summary_path: %s", s.message().c_str());
  }
}

Status RefereeServer::writeSummary() { return writeSummary(currentScore()); }

Status RefereeServer::writeSummary(const asu_msgs::ExplorationScore& msg) const {
  if (params_.summary_path.empty()) return Status::Ok();
  // Written next to the target and renamed over it, so a reader never sees half a file.
  const std::string tmp = params_.summary_path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) return Status::Error(tmp + ": cannot open for writing");
    out << ExplorationScoreToJson(msg);
    if (!out.flush()) return Status::Error(tmp + ": write failed");
  }
  if (std::rename(tmp.c_str(), params_.summary_path.c_str()) != 0) {
    return Status::Error("cannot rename " + tmp + " to " + params_.summary_path);
  }
  return Status::Ok();
}

}  // namespace asu::sim
