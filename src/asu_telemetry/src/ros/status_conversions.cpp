// Planner, mapping and semantic statuses, objects, the obstacle grid and the referee's score
// (ros_conversions.h).
#include <cmath>
#include <string>

#include "asu_telemetry/ros/ros_conversions.h"

namespace asu::telemetry::ros_conv {

Status FromRos(const asu_msgs::PlannerStatus& msg, PlannerStatus* out) {
  if (msg.stage_names.size() != msg.stage_ms.size()) {
    return Status::Error("planner status has " + std::to_string(msg.stage_names.size()) +
                         " stage names but " + std::to_string(msg.stage_ms.size()) +
                         " stage times (parallel arrays)");
  }
  out->stamp_s = msg.header.stamp.toSec();
  out->state = msg.state;
  out->reason = msg.reason;
  out->total_entropy_nats = msg.total_entropy_nats;
  out->coverage_fraction = msg.coverage_fraction;
  out->stages.resize(msg.stage_names.size());
  for (size_t i = 0; i < msg.stage_names.size(); ++i) {
    out->stages[i] = {msg.stage_names[i], msg.stage_ms[i]};
  }
  out->nbv_targets = static_cast<int>(msg.nbv_targets);
  out->nbv_reached = static_cast<int>(msg.nbv_reached);
  return Status::Ok();
}

void ToRos(const PlannerStatus& in, asu_msgs::PlannerStatus* out) {
  out->header.stamp = ros::Time(in.stamp_s);
  out->state = in.state;
  out->reason = in.reason;
  out->total_entropy_nats = in.total_entropy_nats;
  out->coverage_fraction = in.coverage_fraction;
  out->stage_names.clear();
  out->stage_ms.clear();
  for (const StageTime& s : in.stages) {
    out->stage_names.push_back(s.name);
    out->stage_ms.push_back(s.ms);
  }
  out->nbv_targets = static_cast<std::uint32_t>(in.nbv_targets);
  out->nbv_reached = static_cast<std::uint32_t>(in.nbv_reached);
}

Status FromRos(const asu_msgs::FusionStatus& msg, FusionStats* out) {
  out->stamp_s = msg.header.stamp.toSec();
  out->frames_integrated = static_cast<std::int64_t>(msg.frames_integrated);
  out->frames_dropped = static_cast<std::int64_t>(msg.frames_dropped);
  out->pixels_skipped_last = static_cast<std::int64_t>(msg.pixels_skipped_last);
  out->num_blocks = static_cast<int>(msg.num_blocks);
  out->max_blocks = static_cast<int>(msg.max_blocks);
  out->changed_blocks_last = static_cast<int>(msg.changed_blocks_last);
  out->integrate_ms_last = msg.integrate_ms_last;
  out->last_error = msg.last_error;
  return Status::Ok();
}

void ToRos(const FusionStats& in, asu_msgs::FusionStatus* out) {
  out->header.stamp = ros::Time(in.stamp_s);
  out->frames_integrated = static_cast<std::uint64_t>(in.frames_integrated);
  out->frames_dropped = static_cast<std::uint64_t>(in.frames_dropped);
  out->pixels_skipped_last = static_cast<std::uint64_t>(in.pixels_skipped_last);
  out->num_blocks = static_cast<std::uint32_t>(in.num_blocks);
  out->max_blocks = static_cast<std::uint32_t>(in.max_blocks);
  out->changed_blocks_last = static_cast<std::uint32_t>(in.changed_blocks_last);
  out->integrate_ms_last = in.integrate_ms_last;
  out->last_error = in.last_error;
}

Status FromRos(const asu_msgs::OccupancyStatus& msg, OccupancyStats* out) {
  out->stamp_s = msg.header.stamp.toSec();
  out->frames_inserted = static_cast<std::int64_t>(msg.frames_inserted);
  out->frames_dropped = static_cast<std::int64_t>(msg.frames_dropped);
  out->num_occupied = static_cast<std::int64_t>(msg.num_occupied);
  out->num_free = static_cast<std::int64_t>(msg.num_free);
  out->num_frontier = static_cast<std::int64_t>(msg.num_frontier);
  out->total_entropy_nats = msg.total_entropy_nats;
  out->mean_entropy_nats = msg.mean_entropy_nats;
  out->insert_ms_last = msg.insert_ms_last;
  out->last_error = msg.last_error;
  return Status::Ok();
}

void ToRos(const OccupancyStats& in, asu_msgs::OccupancyStatus* out) {
  out->header.stamp = ros::Time(in.stamp_s);
  out->frames_inserted = static_cast<std::uint64_t>(in.frames_inserted);
  out->frames_dropped = static_cast<std::uint64_t>(in.frames_dropped);
  out->num_occupied = static_cast<std::uint64_t>(in.num_occupied);
  out->num_free = static_cast<std::uint64_t>(in.num_free);
  out->num_frontier = static_cast<std::uint64_t>(in.num_frontier);
  out->total_entropy_nats = in.total_entropy_nats;
  out->mean_entropy_nats = in.mean_entropy_nats;
  out->insert_ms_last = in.insert_ms_last;
  out->last_error = in.last_error;
}

Status FromRos(const asu_msgs::SemanticStatus& msg, SemanticStats* out) {
  out->stamp_s = msg.header.stamp.toSec();
  out->update_count = static_cast<std::int64_t>(msg.update_count);
  out->tsdf_messages = static_cast<std::int64_t>(msg.tsdf_messages);
  out->rejected_messages = static_cast<std::int64_t>(msg.rejected_messages);
  out->rejected_blocks = static_cast<std::int64_t>(msg.rejected_blocks);
  out->blocks_total = static_cast<int>(msg.blocks_total);
  out->blocks_recomputed = static_cast<int>(msg.blocks_recomputed);
  out->blocks_pending = static_cast<int>(msg.blocks_pending);
  out->changes_gated = static_cast<int>(msg.changes_gated);
  out->changes_gated_total = static_cast<std::int64_t>(msg.changes_gated_total);
  out->surface_voxels = static_cast<std::int64_t>(msg.surface_voxels);
  out->voxels_per_class.assign(msg.voxels_per_class.begin(), msg.voxels_per_class.end());
  out->total_entropy_nats = msg.total_entropy_nats;
  out->latency_ms = msg.latency_ms;
  out->network_ms = msg.network_ms;
  out->total_ms = msg.total_ms;
  out->num_objects = static_cast<int>(msg.num_objects);
  return Status::Ok();
}

void ToRos(const SemanticStats& in, asu_msgs::SemanticStatus* out) {
  out->header.stamp = ros::Time(in.stamp_s);
  out->update_count = static_cast<std::uint64_t>(in.update_count);
  out->tsdf_messages = static_cast<std::uint64_t>(in.tsdf_messages);
  out->rejected_messages = static_cast<std::uint64_t>(in.rejected_messages);
  out->rejected_blocks = static_cast<std::uint64_t>(in.rejected_blocks);
  out->blocks_total = static_cast<std::uint32_t>(in.blocks_total);
  out->blocks_recomputed = static_cast<std::uint32_t>(in.blocks_recomputed);
  out->blocks_pending = static_cast<std::uint32_t>(in.blocks_pending);
  out->changes_gated = static_cast<std::uint32_t>(in.changes_gated);
  out->changes_gated_total = static_cast<std::uint64_t>(in.changes_gated_total);
  out->surface_voxels = static_cast<std::uint64_t>(in.surface_voxels);
  out->voxels_per_class.assign(in.voxels_per_class.begin(), in.voxels_per_class.end());
  out->total_entropy_nats = in.total_entropy_nats;
  out->latency_ms = in.latency_ms;
  out->network_ms = in.network_ms;
  out->total_ms = in.total_ms;
  out->num_objects = static_cast<std::uint32_t>(in.num_objects);
}

Status FromRos(const asu_msgs::SemanticObjects& msg, ObjectList* out) {
  out->stamp_s = msg.header.stamp.toSec();
  out->frame_id = msg.header.frame_id;
  out->objects.resize(msg.objects.size());
  for (size_t i = 0; i < msg.objects.size(); ++i) {
    const asu_msgs::SemanticObject& m = msg.objects[i];
    SceneObject& o = out->objects[i];
    o.id = static_cast<int>(m.id);
    o.class_id = m.class_id;
    o.class_name = m.class_name;
    o.confidence = m.confidence;
    o.num_voxels = static_cast<int>(m.num_voxels);
    const geometry_msgs::Point* points[3] = {&m.box_min_m, &m.box_max_m, &m.centroid_m};
    double* targets[3] = {o.box_min_m, o.box_max_m, o.centroid_m};
    for (int k = 0; k < 3; ++k) {
      targets[k][0] = points[k]->x;
      targets[k][1] = points[k]->y;
      targets[k][2] = points[k]->z;
    }
  }
  return Status::Ok();
}

void ToRos(const ObjectList& in, asu_msgs::SemanticObjects* out) {
  out->header.stamp = ros::Time(in.stamp_s);
  out->header.frame_id = in.frame_id;
  out->objects.resize(in.objects.size());
  for (size_t i = 0; i < in.objects.size(); ++i) {
    const SceneObject& o = in.objects[i];
    asu_msgs::SemanticObject& m = out->objects[i];
    m.id = static_cast<std::uint32_t>(o.id);
    m.class_id = static_cast<std::uint16_t>(o.class_id);
    m.class_name = o.class_name;
    m.confidence = o.confidence;
    m.num_voxels = static_cast<std::uint32_t>(o.num_voxels);
    geometry_msgs::Point* points[3] = {&m.box_min_m, &m.box_max_m, &m.centroid_m};
    const double* sources[3] = {o.box_min_m, o.box_max_m, o.centroid_m};
    for (int k = 0; k < 3; ++k) {
      points[k]->x = sources[k][0];
      points[k]->y = sources[k][1];
      points[k]->z = sources[k][2];
    }
  }
}

Status FromRos(const nav_msgs::OccupancyGrid& msg, Grid2d* out) {
  const std::uint64_t cells = static_cast<std::uint64_t>(msg.info.width) * msg.info.height;
  if (msg.data.size() != cells) {
    return Status::Error("occupancy grid " + std::to_string(msg.info.width) + "x" +
                         std::to_string(msg.info.height) + " has " +
                         std::to_string(msg.data.size()) + " cells");
  }
  if (cells > static_cast<std::uint64_t>(INT32_MAX)) {
    return Status::Error("occupancy grid of " + std::to_string(cells) + " cells is too large");
  }
  const double resolution_m = msg.info.resolution;
  const geometry_msgs::Pose& o = msg.info.origin;
  double yaw = 0.0;
  if (!(resolution_m > 0.0) || !std::isfinite(resolution_m) || !std::isfinite(o.position.x) ||
      !std::isfinite(o.position.y) || !YawFromQuaternion(o.orientation, &yaw).ok()) {
    return Status::Error("occupancy grid has a non-positive resolution or a non-finite origin");
  }
  out->stamp_s = msg.header.stamp.toSec();
  out->frame_id = msg.header.frame_id;
  out->resolution_m = resolution_m;
  out->origin_x_m = o.position.x;
  out->origin_y_m = o.position.y;
  out->origin_yaw_rad = yaw;
  out->width = static_cast<int>(msg.info.width);
  out->height = static_cast<int>(msg.info.height);
  out->cells.assign(msg.data.begin(), msg.data.end());
  return Status::Ok();
}

void ToRos(const Grid2d& in, nav_msgs::OccupancyGrid* out) {
  out->header.stamp = ros::Time(in.stamp_s);
  out->header.frame_id = in.frame_id;
  out->info.resolution = static_cast<float>(in.resolution_m);
  out->info.width = static_cast<std::uint32_t>(in.width);
  out->info.height = static_cast<std::uint32_t>(in.height);
  out->info.origin.position.x = in.origin_x_m;
  out->info.origin.position.y = in.origin_y_m;
  out->info.origin.orientation.z = std::sin(0.5 * in.origin_yaw_rad);
  out->info.origin.orientation.w = std::cos(0.5 * in.origin_yaw_rad);
  out->data.assign(in.cells.begin(), in.cells.end());
}

Status FromRos(const asu_msgs::ExplorationScore& msg, RefereeScore* out) {
  for (double v : {msg.observed_fraction, msg.correct_fraction, msg.voxel_accuracy, msg.distance_m,
                   msg.time_s}) {
    if (!std::isfinite(v)) return Status::Error("referee score with a non-finite value");
  }
  if (msg.observed_voxels > msg.gt_voxels || msg.correct_voxels > msg.observed_voxels ||
      msg.objects_identified > msg.objects_total) {
    return Status::Error("referee score: " + std::to_string(msg.correct_voxels) + " correct of " +
                         std::to_string(msg.observed_voxels) + " observed of " +
                         std::to_string(msg.gt_voxels) + " voxels, " +
                         std::to_string(msg.objects_identified) + " of " +
                         std::to_string(msg.objects_total) + " objects: not nested");
  }
  out->stamp_s = msg.header.stamp.toSec();
  out->gt_voxels = static_cast<std::int64_t>(msg.gt_voxels);
  out->observed_voxels = static_cast<std::int64_t>(msg.observed_voxels);
  out->correct_voxels = static_cast<std::int64_t>(msg.correct_voxels);
  out->observed_fraction = msg.observed_fraction;
  out->correct_fraction = msg.correct_fraction;
  out->voxel_accuracy = msg.voxel_accuracy;
  out->labelled_voxels = static_cast<std::int64_t>(msg.labelled_voxels);
  out->objects_total = static_cast<int>(msg.objects_total);
  out->objects_identified = static_cast<int>(msg.objects_identified);
  out->distance_m = msg.distance_m;
  out->time_s = msg.time_s;
  out->collisions = static_cast<int>(msg.collisions);
  return Status::Ok();
}

void ToRos(const RefereeScore& in, asu_msgs::ExplorationScore* out) {
  out->header.stamp = ros::Time(in.stamp_s);
  out->header.frame_id = "map";
  out->gt_voxels = static_cast<std::uint64_t>(in.gt_voxels);
  out->observed_voxels = static_cast<std::uint64_t>(in.observed_voxels);
  out->correct_voxels = static_cast<std::uint64_t>(in.correct_voxels);
  out->observed_fraction = in.observed_fraction;
  out->correct_fraction = in.correct_fraction;
  out->voxel_accuracy = in.voxel_accuracy;
  out->labelled_voxels = static_cast<std::uint64_t>(in.labelled_voxels);
  out->objects_total = static_cast<std::uint32_t>(in.objects_total);
  out->objects_identified = static_cast<std::uint32_t>(in.objects_identified);
  out->distance_m = in.distance_m;
  out->time_s = in.time_s;
  out->collisions = static_cast<std::uint32_t>(in.collisions);
}

}  // namespace asu::telemetry::ros_conv
