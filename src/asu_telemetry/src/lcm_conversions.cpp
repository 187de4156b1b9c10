#include "asu_telemetry/lcm_conversions.h"

#include <string>

namespace asu::telemetry {

namespace {

template <typename Vector>
std::int32_t CountOf(const Vector& v) {
  return static_cast<std::int32_t>(v.size());
}

std::vector<asu_lcm::named_value_t> ToLcmValues(const std::vector<NamedValue>& in) {
  std::vector<asu_lcm::named_value_t> out(in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    out[i].name = in[i].name;
    out[i].value = in[i].value;
  }
  return out;
}

std::vector<asu_lcm::named_count_t> ToLcmCounts(const std::vector<NamedCount>& in) {
  std::vector<asu_lcm::named_count_t> out(in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    out[i].name = in[i].name;
    out[i].count = in[i].count;
  }
  return out;
}

std::vector<NamedValue> FromLcmValues(const std::vector<asu_lcm::named_value_t>& in) {
  std::vector<NamedValue> out(in.size());
  for (size_t i = 0; i < in.size(); ++i) out[i] = {in[i].name, in[i].value};
  return out;
}

std::vector<NamedCount> FromLcmCounts(const std::vector<asu_lcm::named_count_t>& in) {
  std::vector<NamedCount> out(in.size());
  for (size_t i = 0; i < in.size(); ++i) out[i] = {in[i].name, in[i].count};
  return out;
}

}  // namespace

void ToLcm(const RobotPose& in, std::int64_t utime, asu_lcm::pose_t* out) {
  out->utime = utime;
  out->stamp_s = in.stamp_s;
  out->source = static_cast<std::int8_t>(in.source);
  out->frame_id = in.frame_id;
  out->child_frame_id = in.child_frame_id;
  out->x_m = in.x_m;
  out->y_m = in.y_m;
  out->z_m = in.z_m;
  out->yaw_rad = in.yaw_rad;
  out->pan_rad = in.pan_rad;
  out->linear_mps = in.linear_mps;
  out->angular_radps = in.angular_radps;
}

Status FromLcm(const asu_lcm::pose_t& in, RobotPose* out) {
  if (in.source < 0 || in.source > 2) {
    return Status::Error("pose_t: unknown source " + std::to_string(in.source));
  }
  out->stamp_s = in.stamp_s;
  out->source = static_cast<PoseSource>(in.source);
  out->frame_id = in.frame_id;
  out->child_frame_id = in.child_frame_id;
  out->x_m = in.x_m;
  out->y_m = in.y_m;
  out->z_m = in.z_m;
  out->yaw_rad = in.yaw_rad;
  out->pan_rad = in.pan_rad;
  out->linear_mps = in.linear_mps;
  out->angular_radps = in.angular_radps;
  return Status::Ok();
}

void ToLcm(const Collision& in, std::int64_t utime, asu_lcm::collision_t* out) {
  out->utime = utime;
  out->stamp_s = in.stamp_s;
  out->x_m = in.x_m;
  out->y_m = in.y_m;
  out->z_m = in.z_m;
  out->instance_id = in.instance_id;
  out->class_id = in.class_id;
  out->object_name = in.object_name;
  out->total_collisions = in.total_collisions;
}

Status FromLcm(const asu_lcm::collision_t& in, Collision* out) {
  out->stamp_s = in.stamp_s;
  out->x_m = in.x_m;
  out->y_m = in.y_m;
  out->z_m = in.z_m;
  out->instance_id = in.instance_id;
  out->class_id = in.class_id;
  out->object_name = in.object_name;
  out->total_collisions = in.total_collisions;
  return Status::Ok();
}

void ToLcm(const PlannerStatus& in, std::int64_t utime, asu_lcm::planner_status_t* out) {
  out->utime = utime;
  out->stamp_s = in.stamp_s;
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
  out->num_stages = CountOf(in.stages);
  out->nbv_targets = in.nbv_targets;
  out->nbv_reached = in.nbv_reached;
}

Status FromLcm(const asu_lcm::planner_status_t& in, PlannerStatus* out) {
  out->stamp_s = in.stamp_s;
  out->state = in.state;
  out->reason = in.reason;
  out->total_entropy_nats = in.total_entropy_nats;
  out->coverage_fraction = in.coverage_fraction;
  out->stages.resize(in.stage_names.size());
  for (size_t i = 0; i < in.stage_names.size(); ++i) {
    out->stages[i] = {in.stage_names[i], in.stage_ms[i]};
  }
  out->nbv_targets = in.nbv_targets;
  out->nbv_reached = in.nbv_reached;
  return Status::Ok();
}

void ToLcm(const NbvTarget& in, std::int64_t utime, asu_lcm::nbv_t* out) {
  out->utime = utime;
  out->stamp_s = in.stamp_s;
  out->frame_id = in.frame_id;
  out->x_m = in.x_m;
  out->y_m = in.y_m;
  out->z_m = in.z_m;
  out->yaw_rad = in.yaw_rad;
}

Status FromLcm(const asu_lcm::nbv_t& in, NbvTarget* out) {
  out->stamp_s = in.stamp_s;
  out->frame_id = in.frame_id;
  out->x_m = in.x_m;
  out->y_m = in.y_m;
  out->z_m = in.z_m;
  out->yaw_rad = in.yaw_rad;
  return Status::Ok();
}

void ToLcm(const PlanSummary& in, std::int64_t utime, asu_lcm::path_t* out) {
  out->utime = utime;
  out->stamp_s = in.stamp_s;
  out->frame_id = in.frame_id;
  out->total_poses = in.total_poses;
  out->length_m = in.length_m;
  out->num_poses = CountOf(in.poses);
  out->x_m.resize(in.poses.size());
  out->y_m.resize(in.poses.size());
  out->yaw_rad.resize(in.poses.size());
  for (size_t i = 0; i < in.poses.size(); ++i) {
    out->x_m[i] = in.poses[i].x_m;
    out->y_m[i] = in.poses[i].y_m;
    out->yaw_rad[i] = in.poses[i].yaw_rad;
  }
}

Status FromLcm(const asu_lcm::path_t& in, PlanSummary* out) {
  out->stamp_s = in.stamp_s;
  out->frame_id = in.frame_id;
  out->total_poses = in.total_poses;
  out->length_m = in.length_m;
  out->poses.resize(in.x_m.size());
  for (size_t i = 0; i < in.x_m.size(); ++i) {
    out->poses[i] = {in.x_m[i], in.y_m[i], in.yaw_rad[i]};
  }
  return Status::Ok();
}

void ToLcm(const NodeHealth& in, std::int64_t utime, asu_lcm::health_t* out) {
  out->utime = utime;
  out->stamp_s = in.stamp_s;
  out->name = in.name;
  out->hardware_id = in.hardware_id;
  out->level = static_cast<std::int8_t>(in.level);
  out->message = in.message;
  out->rates_hz = ToLcmValues(in.rates_hz);
  out->num_rates = CountOf(out->rates_hz);
  out->latencies_ms = ToLcmValues(in.latencies_ms);
  out->num_latencies = CountOf(out->latencies_ms);
  out->dropped = ToLcmCounts(in.dropped);
  out->num_dropped = CountOf(out->dropped);
  out->rejected = ToLcmCounts(in.rejected);
  out->num_rejected = CountOf(out->rejected);
  out->values.resize(in.values.size());
  for (size_t i = 0; i < in.values.size(); ++i) {
    out->values[i].key = in.values[i].first;
    out->values[i].value = in.values[i].second;
  }
  out->num_values = CountOf(out->values);
}

Status FromLcm(const asu_lcm::health_t& in, NodeHealth* out) {
  if (in.level < 0 || in.level > 3) {
    return Status::Error("health_t '" + in.name + "': unknown level " + std::to_string(in.level));
  }
  out->stamp_s = in.stamp_s;
  out->name = in.name;
  out->hardware_id = in.hardware_id;
  out->level = static_cast<HealthLevel>(in.level);
  out->message = in.message;
  out->rates_hz = FromLcmValues(in.rates_hz);
  out->latencies_ms = FromLcmValues(in.latencies_ms);
  out->dropped = FromLcmCounts(in.dropped);
  out->rejected = FromLcmCounts(in.rejected);
  out->values.clear();
  for (const asu_lcm::key_value_t& kv : in.values) out->values.emplace_back(kv.key, kv.value);
  return Status::Ok();
}

void ToLcm(const FusionStats& in, std::int64_t utime, asu_lcm::fusion_status_t* out) {
  out->utime = utime;
  out->stamp_s = in.stamp_s;
  out->frames_integrated = in.frames_integrated;
  out->frames_dropped = in.frames_dropped;
  out->pixels_skipped_last = in.pixels_skipped_last;
  out->num_blocks = in.num_blocks;
  out->max_blocks = in.max_blocks;
  out->changed_blocks_last = in.changed_blocks_last;
  out->integrate_ms_last = in.integrate_ms_last;
  out->last_error = in.last_error;
}

Status FromLcm(const asu_lcm::fusion_status_t& in, FusionStats* out) {
  out->stamp_s = in.stamp_s;
  out->frames_integrated = in.frames_integrated;
  out->frames_dropped = in.frames_dropped;
  out->pixels_skipped_last = in.pixels_skipped_last;
  out->num_blocks = in.num_blocks;
  out->max_blocks = in.max_blocks;
  out->changed_blocks_last = in.changed_blocks_last;
  out->integrate_ms_last = in.integrate_ms_last;
  out->last_error = in.last_error;
  return Status::Ok();
}

void ToLcm(const OccupancyStats& in, std::int64_t utime, asu_lcm::occupancy_status_t* out) {
  out->utime = utime;
  out->stamp_s = in.stamp_s;
  out->frames_inserted = in.frames_inserted;
  out->frames_dropped = in.frames_dropped;
  out->num_occupied = in.num_occupied;
  out->num_free = in.num_free;
  out->num_frontier = in.num_frontier;
  out->total_entropy_nats = in.total_entropy_nats;
  out->mean_entropy_nats = in.mean_entropy_nats;
  out->insert_ms_last = in.insert_ms_last;
  out->last_error = in.last_error;
}

Status FromLcm(const asu_lcm::occupancy_status_t& in, OccupancyStats* out) {
  out->stamp_s = in.stamp_s;
  out->frames_inserted = in.frames_inserted;
  out->frames_dropped = in.frames_dropped;
  out->num_occupied = in.num_occupied;
  out->num_free = in.num_free;
  out->num_frontier = in.num_frontier;
  out->total_entropy_nats = in.total_entropy_nats;
  out->mean_entropy_nats = in.mean_entropy_nats;
  out->insert_ms_last = in.insert_ms_last;
  out->last_error = in.last_error;
  return Status::Ok();
}

void ToLcm(const SemanticStats& in, std::int64_t utime, asu_lcm::semantic_status_t* out) {
  out->utime = utime;
  out->stamp_s = in.stamp_s;
  out->update_count = in.update_count;
  out->tsdf_messages = in.tsdf_messages;
  out->rejected_messages = in.rejected_messages;
  out->rejected_blocks = in.rejected_blocks;
  out->blocks_total = in.blocks_total;
  out->blocks_recomputed = in.blocks_recomputed;
  out->blocks_pending = in.blocks_pending;
  out->changes_gated = in.changes_gated;
  out->changes_gated_total = in.changes_gated_total;
  out->surface_voxels = in.surface_voxels;
  out->voxels_per_class.assign(in.voxels_per_class.begin(), in.voxels_per_class.end());
  out->num_classes = CountOf(out->voxels_per_class);
  out->total_entropy_nats = in.total_entropy_nats;
  out->latency_ms = in.latency_ms;
  out->network_ms = in.network_ms;
  out->total_ms = in.total_ms;
  out->num_objects = in.num_objects;
}

Status FromLcm(const asu_lcm::semantic_status_t& in, SemanticStats* out) {
  out->stamp_s = in.stamp_s;
  out->update_count = in.update_count;
  out->tsdf_messages = in.tsdf_messages;
  out->rejected_messages = in.rejected_messages;
  out->rejected_blocks = in.rejected_blocks;
  out->blocks_total = in.blocks_total;
  out->blocks_recomputed = in.blocks_recomputed;
  out->blocks_pending = in.blocks_pending;
  out->changes_gated = in.changes_gated;
  out->changes_gated_total = in.changes_gated_total;
  out->surface_voxels = in.surface_voxels;
  out->voxels_per_class.assign(in.voxels_per_class.begin(), in.voxels_per_class.end());
  out->total_entropy_nats = in.total_entropy_nats;
  out->latency_ms = in.latency_ms;
  out->network_ms = in.network_ms;
  out->total_ms = in.total_ms;
  out->num_objects = in.num_objects;
  return Status::Ok();
}

void ToLcm(const ObjectList& in, std::int64_t utime, asu_lcm::objects_t* out) {
  out->utime = utime;
  out->stamp_s = in.stamp_s;
  out->frame_id = in.frame_id;
  out->objects.resize(in.objects.size());
  for (size_t i = 0; i < in.objects.size(); ++i) {
    const SceneObject& o = in.objects[i];
    asu_lcm::object_t& l = out->objects[i];
    l.id = o.id;
    l.class_id = o.class_id;
    l.class_name = o.class_name;
    l.confidence = o.confidence;
    l.num_voxels = o.num_voxels;
    for (int k = 0; k < 3; ++k) {
      l.box_min_m[k] = o.box_min_m[k];
      l.box_max_m[k] = o.box_max_m[k];
      l.centroid_m[k] = o.centroid_m[k];
    }
  }
  out->num_objects = CountOf(out->objects);
}

Status FromLcm(const asu_lcm::objects_t& in, ObjectList* out) {
  out->stamp_s = in.stamp_s;
  out->frame_id = in.frame_id;
  out->objects.resize(in.objects.size());
  for (size_t i = 0; i < in.objects.size(); ++i) {
    const asu_lcm::object_t& l = in.objects[i];
    SceneObject& o = out->objects[i];
    o.id = l.id;
    o.class_id = l.class_id;
    o.class_name = l.class_name;
    o.confidence = l.confidence;
    o.num_voxels = l.num_voxels;
    for (int k = 0; k < 3; ++k) {
      o.box_min_m[k] = l.box_min_m[k];
      o.box_max_m[k] = l.box_max_m[k];
      o.centroid_m[k] = l.centroid_m[k];
    }
  }
  return Status::Ok();
}

void ToLcm(const Grid2d& in, std::int64_t utime, asu_lcm::grid_t* out) {
  out->utime = utime;
  out->stamp_s = in.stamp_s;
  out->frame_id = in.frame_id;
  out->resolution_m = in.resolution_m;
  out->origin_x_m = in.origin_x_m;
  out->origin_y_m = in.origin_y_m;
  out->origin_yaw_rad = in.origin_yaw_rad;
  out->width = in.width;
  out->height = in.height;
  out->run_lengths.clear();
  out->run_values.clear();
  for (std::int8_t v : in.cells) {
    if (!out->run_values.empty() && out->run_values.back() == v) {
      ++out->run_lengths.back();
    } else {
      out->run_values.push_back(v);
      out->run_lengths.push_back(1);
    }
  }
  out->num_runs = CountOf(out->run_values);
}

Status FromLcm(const asu_lcm::grid_t& in, Grid2d* out) {
  if (in.width < 0 || in.height < 0) {
    return Status::Error("grid_t: negative size " + std::to_string(in.width) + "x" +
                         std::to_string(in.height));
  }
  const std::int64_t expected = static_cast<std::int64_t>(in.width) * in.height;
  std::int64_t total = 0;
  for (std::int32_t n : in.run_lengths) {
    if (n <= 0) return Status::Error("grid_t: run of length " + std::to_string(n));
    total += n;
    if (total > expected) break;
  }
  if (total != expected) {
    return Status::Error("grid_t: runs hold " + std::to_string(total) + " cells, " +
                         std::to_string(in.width) + "x" + std::to_string(in.height) + " expected");
  }
  out->stamp_s = in.stamp_s;
  out->frame_id = in.frame_id;
  out->resolution_m = in.resolution_m;
  out->origin_x_m = in.origin_x_m;
  out->origin_y_m = in.origin_y_m;
  out->origin_yaw_rad = in.origin_yaw_rad;
  out->width = in.width;
  out->height = in.height;
  out->cells.clear();
  out->cells.reserve(static_cast<size_t>(expected));
  for (size_t i = 0; i < in.run_lengths.size(); ++i) {
    out->cells.insert(out->cells.end(), static_cast<size_t>(in.run_lengths[i]), in.run_values[i]);
  }
  return Status::Ok();
}

}  // namespace asu::telemetry
