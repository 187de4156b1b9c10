// The semantic node's ROS face: TSDF blocks from asu_fusion_node in, the incremental semantic
// map (SemanticMap) and the object tracker in between; per-block class distributions, a labelled
// point cloud, objects, markers and a status out (topics and parameters: README.md).
//
// Threads: tsdf_blocks is served by its own callback queue and spinner thread, which only checks
// the message and stages its blocks in a TsdfInbox (cheap); everything else (the update timer, the
// new-subscriber callback of semantic/blocks) runs in the node's main spinner. So messages keep
// being taken while the network runs, and the mirror volume and the map are touched by one thread.
// Bad input (another geometry, bad blocks) is rejected, counted in semantic/status and logged
// throttled; the node keeps what it has.
#pragma once

#include <asu_msgs/SemanticStatus.h>
#include <asu_msgs/TsdfBlocks.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "asu_fusion/tsdf_volume.h"
#include "asu_semantic/object_tracker.h"
#include "asu_semantic/ros/semantic_diagnostics.h"
#include "asu_semantic/ros/semantic_params.h"
#include "asu_semantic/ros/tsdf_inbox.h"
#include "asu_semantic/semantic_map.h"
#include "asu_semantic/semantic_model.h"

namespace asu::semantic {

class SemanticServer {
 public:
  // nh: the namespace of the topics (relative names). The model must be loaded
  // (SemanticModel::Load) and params valid (LoadSemanticNodeParams).
  SemanticServer(ros::NodeHandle nh, SemanticNodeParams params,
                 std::shared_ptr<SemanticModel> model);
  ~SemanticServer();

 private:
  void onTsdfBlocks(const asu_msgs::TsdfBlocks::ConstPtr& msg);  // input thread
  void onUpdateTimer(const ros::TimerEvent&);
  void onBlocksSubscriberConnect(const ros::SingleSubscriberPublisher& pub);

  void takeInput();  // inbox -> mirror, marks the map
  void updateMap();  // SemanticMap::update, semantic/blocks, the update's status fields
  void updateObjects(const ros::Time& now);
  void publishCloud(const ros::Time& now);
  void publishStatus();
  void resetTracker();  // forgets the instances; their ids are deleted with the next objects
  std_msgs::Header header(const ros::Time& stamp) const;
  static bool due(const ros::Time& now, const ros::Time& last, double period_s);

  ros::NodeHandle nh_;
  SemanticNodeParams params_;
  std::shared_ptr<SemanticModel> model_;
  SemanticMap map_;
  ObjectTracker tracker_;
  std::unique_ptr<fusion::TsdfVolume> mirror_;  // fusion's volume as received; null until then

  std::mutex inbox_mutex_;
  TsdfInbox inbox_;  // guarded by inbox_mutex_
  ros::CallbackQueue input_queue_;
  std::unique_ptr<ros::AsyncSpinner> input_spinner_;
  ros::Subscriber tsdf_sub_;
  ros::Publisher blocks_pub_, cloud_pub_, status_pub_, objects_pub_, markers_pub_;
  ros::Timer update_timer_;

  // Data applied to the mirror and not yet through a complete update (latency, frames covered).
  std::optional<ros::WallTime> oldest_unprocessed_;
  std::uint64_t newest_integration_count_ = 0, covered_integration_count_ = 0;
  ros::Time newest_stamp_;
  bool publish_full_map_ = false;  // the map was rebuilt: the next blocks message replaces all
  bool cloud_dirty_ = false, objects_dirty_ = false;
  ros::Time last_cloud_time_, last_objects_time_;
  std::vector<ObjectId> removed_by_reset_;
  std::uint64_t nan_blocks_skipped_ = 0;
  std::uint64_t changes_gated_total_ = 0;  // block changes the gate kept from re-labelling
  std::uint64_t reported_rejections_ = 0;  // rejected messages + blocks at the last status
  asu_msgs::SemanticStatus status_;
  SemanticDiagnostics diagnostics_;
};

}  // namespace asu::semantic
