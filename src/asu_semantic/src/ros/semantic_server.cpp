#include "asu_semantic/ros/semantic_server.h"

#include <asu_msgs/SemanticBlocks.h>
#include <asu_msgs/SemanticObjects.h>
#include <sensor_msgs/PointCloud2.h>
#include <visualization_msgs/MarkerArray.h>

#include "asu_core/timing.h"
#include "asu_semantic/ros/object_msg_conversions.h"
#include "asu_semantic/ros/semantic_msg_conversions.h"

namespace asu::semantic {

SemanticServer::SemanticServer(ros::NodeHandle nh, SemanticNodeParams params,
                               std::shared_ptr<SemanticModel> model)
    : nh_(nh),
      params_(std::move(params)),
      model_(std::move(model)),
      map_(model_, params_.map),
      tracker_(params_.objects),
      diagnostics_(nh_, ros::NodeHandle("~")) {
  // A new semantic/blocks subscriber first gets the whole map (full_map), then the updates; the
  // cloud, objects and markers are latched so that a late viewer gets the current state at once.
  blocks_pub_ = nh_.advertise<asu_msgs::SemanticBlocks>(
      "semantic/blocks", 10,
      [this](const ros::SingleSubscriberPublisher& pub) { onBlocksSubscriberConnect(pub); },
      ros::SubscriberStatusCallback());
  cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("semantic/cloud", 1, true);
  status_pub_ = nh_.advertise<asu_msgs::SemanticStatus>("semantic/status", 10);
  objects_pub_ = nh_.advertise<asu_msgs::SemanticObjects>("semantic/objects", 1, true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("semantic/object_markers", 1, true);
  // ROS time: under /use_sim_time the periods follow the simulator's clock, like the data.
  update_timer_ =
      nh_.createTimer(ros::Duration(params_.update_period_s), &SemanticServer::onUpdateTimer, this);
  status_.model_path = params_.model.path;
  status_.voxels_per_class.assign(kNumClasses, 0);

  ros::SubscribeOptions options = ros::SubscribeOptions::create<asu_msgs::TsdfBlocks>(
      "tsdf_blocks", 20, [this](const asu_msgs::TsdfBlocks::ConstPtr& m) { onTsdfBlocks(m); },
      ros::VoidPtr(), &input_queue_);
  tsdf_sub_ = nh_.subscribe(options);
  input_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &input_queue_);
  input_spinner_->start();

  ROS_INFO(
      "asu_semantic: model %s; max_batch_blocks %d, num_threads %d, max_blocks_per_update %zu "
      "(0 = all), relabel_min_input_change %.3f, update every %.2f s, cloud %s every %.2f s, "
      "objects every %.2f s (>= %d voxels, mean confidence >= %.2f), frame '%s'",
      params_.model.path.c_str(), params_.model.max_batch_blocks, params_.model.num_threads,
      params_.map.max_blocks_per_update, params_.map.relabel_min_input_change,
      params_.update_period_s,
      params_.publish_cloud ? "on" : "off", params_.cloud_period_s, params_.objects_period_s,
      params_.objects.min_voxels, params_.objects.min_confidence, params_.frame_id.c_str());
}

SemanticServer::~SemanticServer() {
  input_spinner_->stop();
  tsdf_sub_.shutdown();
}

void SemanticServer::onTsdfBlocks(const asu_msgs::TsdfBlocks::ConstPtr& msg) {
  const ros::WallTime arrival = ros::WallTime::now();
  std::string block_error;
  Status s = Status::Ok();
  {
    std::lock_guard<std::mutex> lock(inbox_mutex_);
    s = inbox_.add(*msg, arrival, &block_error);
  }
  if (!s.ok())
    ROS_ERROR_THROTTLE(2.0, "asu_semantic: TsdfBlocks message rejected: %s", s.message().c_str());
  if (!block_error.empty()) {
    ROS_ERROR_THROTTLE(2.0,
                       "asu_semantic: TSDF block rejected (the rest of its message is used): %s",
                       block_error.c_str());
  }
  if (s.ok() && msg->header.frame_id != params_.frame_id) {
    ROS_WARN_THROTTLE(10.0, "asu_semantic: TsdfBlocks in frame '%s', but ~frame_id is '%s'",
                      msg->header.frame_id.c_str(), params_.frame_id.c_str());
  }
}

void SemanticServer::onUpdateTimer(const ros::TimerEvent&) {
  const ros::Time now = ros::Time::now();
  takeInput();
  bool updated = false;
  if (mirror_ && map_.numDirty() > 0) {
    const std::uint64_t before = map_.updateCount();
    updateMap();
    updated = map_.updateCount() != before;
  }
  if (objects_dirty_ && due(now, last_objects_time_, params_.objects_period_s)) updateObjects(now);
  if (params_.publish_cloud && cloud_dirty_ && due(now, last_cloud_time_, params_.cloud_period_s))
    publishCloud(now);
  std::uint64_t rejections = 0;
  {
    std::lock_guard<std::mutex> lock(inbox_mutex_);
    rejections = inbox_.counts().rejected_messages + inbox_.counts().rejected_blocks;
  }
  // Also after a rejection without an update, so that refused input shows in the status.
  if (updated || rejections != reported_rejections_) publishStatus();
}

void SemanticServer::takeInput() {
  TsdfBatch batch;
  {
    std::lock_guard<std::mutex> lock(inbox_mutex_);
    if (inbox_.empty()) return;
    batch = inbox_.take();
  }
  if (!oldest_unprocessed_) oldest_unprocessed_ = batch.oldest_arrival;
  newest_integration_count_ = batch.newest_integration_count;
  newest_stamp_ = batch.newest_stamp;
  bool geometry_changed = false;
  if (ApplyTsdfBatch(std::move(batch), &mirror_, &map_, &geometry_changed)) {
    publish_full_map_ = true;
    cloud_dirty_ = objects_dirty_ = true;
    if (geometry_changed) resetTracker();
    ROS_INFO("asu_semantic: TSDF volume (re)synchronised: %zu blocks, %s; full recompute",
             mirror_->numBlocks(), DescribeGeometry(mirror_->config()).c_str());
  }
}

void SemanticServer::updateMap() {
  const Stopwatch total;
  SemanticUpdateStats stats;
  std::vector<BlockIndex> updated;
  if (Status s = map_.update(*mirror_, &stats, &updated); !s.ok()) {
    ROS_ERROR_THROTTLE(
        5.0, "asu_semantic: map update failed (%zu dirty blocks kept for the next one): %s",
        map_.numDirty(), s.message().c_str());
    return;
  }
  nan_blocks_skipped_ += stats.nan_blocks_skipped;
  changes_gated_total_ += stats.changes_gated;
  if (!updated.empty()) cloud_dirty_ = objects_dirty_ = true;
  const double voxel_size_m = mirror_->config().voxel_size_m;
  if (blocks_pub_.getNumSubscribers() == 0) {
    publish_full_map_ = false;  // a subscriber that comes later gets the full map on connect
  } else if (publish_full_map_ || !updated.empty()) {
    asu_msgs::SemanticBlocksPtr msg(new asu_msgs::SemanticBlocks);
    ToSemanticBlocksMsg(map_.blocks(), publish_full_map_ ? AllBlockIndices(map_.blocks()) : updated,
                        publish_full_map_, voxel_size_m, map_.updateCount(), header(newest_stamp_),
                        msg.get());
    blocks_pub_.publish(msg);
    publish_full_map_ = false;
  }
  status_.latency_ms = 0.0;
  if (oldest_unprocessed_) {
    status_.latency_ms = (ros::WallTime::now() - *oldest_unprocessed_).toSec() * 1000.0;
    if (stats.blocks_pending == 0) oldest_unprocessed_.reset();
  }
  const std::uint64_t fused = newest_integration_count_ >= covered_integration_count_
                                  ? newest_integration_count_ - covered_integration_count_
                                  : newest_integration_count_;  // fusion restarted
  covered_integration_count_ = newest_integration_count_;
  status_.blocks_recomputed = static_cast<std::uint32_t>(stats.blocks_recomputed);
  status_.blocks_reused = static_cast<std::uint32_t>(stats.blocks_reused);
  status_.blocks_removed = static_cast<std::uint32_t>(stats.blocks_removed);
  status_.blocks_pending = static_cast<std::uint32_t>(stats.blocks_pending);
  status_.changes_gated = static_cast<std::uint32_t>(stats.changes_gated);
  status_.changes_gated_total = changes_gated_total_;
  status_.encode_ms = stats.encode_ms;
  status_.network_ms = stats.network_ms;
  status_.total_ms = total.elapsedMs();
  status_.fused_frames = static_cast<std::uint32_t>(fused);
  status_.ms_per_fused_frame = fused > 0 ? status_.total_ms / static_cast<double>(fused) : 0.0;
}

void SemanticServer::resetTracker() {
  for (const ObjectInstance& o : tracker_.instances()) removed_by_reset_.push_back(o.id);
  tracker_.reset();
  objects_dirty_ = true;
}

void SemanticServer::updateObjects(const ros::Time& now) {
  objects_dirty_ = false;
  last_objects_time_ = now;
  ObjectUpdate update;
  if (Status s =
          tracker_.update(LabeledVoxelsOf(map_.blocks()), mirror_->config().voxel_size_m, &update);
      !s.ok()) {
    ROS_ERROR_THROTTLE(5.0, "asu_semantic: object update failed (objects kept): %s",
                       s.message().c_str());
    return;
  }
  const std_msgs::Header h = header(newest_stamp_);
  asu_msgs::SemanticObjectsPtr objects(new asu_msgs::SemanticObjects);
  ToSemanticObjectsMsg(update, removed_by_reset_, h, objects.get());
  objects_pub_.publish(objects);
  visualization_msgs::MarkerArrayPtr markers(new visualization_msgs::MarkerArray);
  ToObjectMarkers(update, removed_by_reset_, h, markers.get());
  markers_pub_.publish(markers);
  removed_by_reset_.clear();
  status_.num_objects = static_cast<std::uint32_t>(update.instances.size());
}

void SemanticServer::publishCloud(const ros::Time& now) {
  cloud_dirty_ = false;
  last_cloud_time_ = now;
  sensor_msgs::PointCloud2Ptr cloud(new sensor_msgs::PointCloud2);
  ToSemanticCloudMsg(map_.blocks(), mirror_->config().voxel_size_m, header(newest_stamp_),
                     cloud.get());
  cloud_pub_.publish(cloud);
}

void SemanticServer::publishStatus() {
  {
    std::lock_guard<std::mutex> lock(inbox_mutex_);
    const TsdfInboxCounts& c = inbox_.counts();
    status_.tsdf_messages = c.messages;
    status_.rejected_messages = c.rejected_messages;
    status_.rejected_blocks = c.rejected_blocks;
  }
  reported_rejections_ = status_.rejected_messages + status_.rejected_blocks;
  status_.header = header(ros::Time::now());
  status_.update_count = map_.updateCount();
  status_.nan_blocks_skipped = nan_blocks_skipped_;
  status_.blocks_total = static_cast<std::uint32_t>(map_.blocks().size());
  status_.surface_voxels = map_.numSurfaceVoxels();
  const auto per_class = VoxelsPerClass(map_.blocks());
  status_.voxels_per_class.assign(per_class.begin(), per_class.end());
  status_.total_entropy_nats = map_.totalEntropyNats();
  status_pub_.publish(status_);
  diagnostics_.setStatus(status_);
}

void SemanticServer::onBlocksSubscriberConnect(const ros::SingleSubscriberPublisher& pub) {
  if (!mirror_ || map_.blocks().empty()) return;
  asu_msgs::SemanticBlocks msg;
  ToSemanticBlocksMsg(map_.blocks(), AllBlockIndices(map_.blocks()), true,
                      mirror_->config().voxel_size_m, map_.updateCount(), header(newest_stamp_),
                      &msg);
  pub.publish(msg);
}

std_msgs::Header SemanticServer::header(const ros::Time& stamp) const {
  std_msgs::Header h;
  h.stamp = stamp;
  h.frame_id = params_.frame_id;
  return h;
}

bool SemanticServer::due(const ros::Time& now, const ros::Time& last, double period_s) {
  return last.isZero() || now < last || (now - last).toSec() >= period_s;
}

}  // namespace asu::semantic
