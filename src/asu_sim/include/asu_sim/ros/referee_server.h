// asu_sim_referee's ROS face: scores the semantic map (semantic/blocks) against the simulator's
// ground truth with the core CoverageEvaluator (coverage_eval.h), adds the distance driven
// (ground_truth/odom) and the collisions, and publishes referee/score (asu_msgs/ExplorationScore)
// at ~rate_hz in ROS time (sim time). With ~summary_path, the latest score is also written there
// as JSON (keys = the message's field names) at every publication and at shutdown, atomically, so
// a script can read it after stopping the node.
#pragma once

#include <asu_msgs/CollisionEvent.h>
#include <asu_msgs/ExplorationScore.h>
#include <asu_msgs/SemanticBlocks.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <cstdint>
#include <memory>
#include <string>

#include "asu_core/status.h"
#include "asu_sim/coverage_eval.h"
#include "asu_sim/ground_truth.h"

namespace asu::sim {

// Private parameters, same names (~rate_hz, ~min_object_voxels, ...).
struct RefereeParams {
  CoverageConfig coverage;                   // ~min_object_voxels, ~furniture_only_objects
  double rate_hz = 1.0;                      // score publication rate (ROS time)
  double service_timeout_s = 30.0;           // first wait for save_ground_truth (wall time)
  double retry_period_s = 5.0;               // then a new attempt every this many seconds
  double voxel_size_m = kDefaultVoxelSizeM;  // ground-truth grid; must be the semantic map's
  double max_odom_step_m = 1.0;  // larger steps between odometry messages are resets, not driving
  std::string work_dir;          // where the ground-truth PLY goes for a moment; empty = /tmp
  std::string summary_path;      // JSON summary; empty = none
  // Score against the observable ground truth only (save_ground_truth's observable_only): the
  // surface the camera sees from some reachable pose; false = every ground-truth voxel.
  bool observable_only = true;
};

// Reads and validates the private parameters; the error names the parameter.
Status LoadRefereeParams(const ros::NodeHandle& nh_private, RefereeParams* params);

// Calls the simulator's save_ground_truth into a temporary file unique to this process and loads
// it. Waits up to service_timeout_s for the service, then retries every retry_period_s (throttled
// error) until it succeeds; returns an error only when ROS shuts down first.
Status FetchGroundTruth(ros::NodeHandle nh, const RefereeParams& params, GroundTruthGrid* grid);

// One SemanticBlock as the evaluator's labels; an error names the defect (array sizes that
// differ, a linear index >= 512, a label that is not a class id).
Status BlockLabelsFromMsg(const asu_msgs::SemanticBlock& msg, BlockIndex* index,
                          CoverageEvaluator::BlockLabels* labels);

// The JSON summary: every field of the message under its own name (header as seq, stamp
// {secs, nsecs}, frame_id).
std::string ExplorationScoreToJson(const asu_msgs::ExplorationScore& msg);

class RefereeServer {
 public:
  // nh: the namespace of the topics. Subscribes and starts the timer at once; construct it only
  // once the ground truth is in, so that the semantic node's full map (sent on connect) is kept.
  RefereeServer(ros::NodeHandle nh, RefereeParams params,
                std::unique_ptr<CoverageEvaluator> evaluator);

  // The score now (recomputed), stamped with the current ROS time.
  asu_msgs::ExplorationScore currentScore();
  // Writes currentScore() to ~summary_path (no-op without one).
  Status writeSummary();

  std::uint64_t rejectedBlocks() const { return rejected_blocks_; }
  std::uint64_t rejectedMessages() const { return rejected_messages_; }

 private:
  void onBlocks(const asu_msgs::SemanticBlocks::ConstPtr& msg);
  void onOdometry(const nav_msgs::Odometry::ConstPtr& msg);
  void onCollision(const asu_msgs::CollisionEvent::ConstPtr& msg);
  void onTimer(const ros::TimerEvent& event);
  Status writeSummary(const asu_msgs::ExplorationScore& msg) const;

  ros::NodeHandle nh_;
  RefereeParams params_;
  std::unique_ptr<CoverageEvaluator> evaluator_;
  ros::Subscriber blocks_sub_, odom_sub_, collision_sub_;
  ros::Publisher score_pub_;
  ros::Timer timer_;

  ros::Time start_time_;  // first valid ROS time seen (sim time starts with the simulator)
  bool have_position_ = false;
  double last_x_m_ = 0.0, last_y_m_ = 0.0;
  double distance_m_ = 0.0;
  std::uint32_t collisions_ = 0;
  std::uint64_t rejected_blocks_ = 0, rejected_messages_ = 0;
};

}  // namespace asu::sim
