// Hand-made telemetry records with distinct values in every field, for the round-trip tests.
#pragma once

#include "asu_telemetry/telemetry_types.h"

namespace asu::telemetry::test {

inline RobotPose Pose() {
  RobotPose p;
  p.stamp_s = 123.25;
  p.source = PoseSource::kGroundTruth;
  p.x_m = 1.5;
  p.y_m = -2.25;
  p.z_m = 0.0;
  p.yaw_rad = 0.75;
  p.pan_rad = -0.5;
  p.linear_mps = 0.25;
  p.angular_radps = -0.125;
  return p;
}

inline PlannerStatus Planner() {
  PlannerStatus p;
  p.stamp_s = 55.5;
  p.state = "moving";
  p.reason = "";
  p.total_entropy_nats = 4321.5;
  p.coverage_fraction = 0.625;
  p.stages = {{"entropy", 12.25}, {"vsf", 45.5}, {"astar", 8.0}};
  p.nbv_targets = 7;
  p.nbv_reached = 5;
  return p;
}

inline NodeHealth Health() {
  NodeHealth h;
  h.stamp_s = 77.0;
  h.name = "asu_fusion: integration";
  h.hardware_id = "none";
  h.level = HealthLevel::kWarn;
  h.message = "3 frames dropped since the last status";
  h.rates_hz = {{"frames", 30.0}, {"integrated", 29.5}};
  h.latencies_ms = {{"integrate", 2.5}};
  h.dropped = {{"no_transform", 3}};
  h.rejected = {{"bad_encoding", 1}};
  h.values = {{"max_blocks", "100000"}};
  return h;
}

inline FusionStats Fusion() {
  FusionStats f;
  f.stamp_s = 10.0;
  f.frames_integrated = 300;
  f.frames_dropped = 2;
  f.pixels_skipped_last = 1234;
  f.num_blocks = 2058;
  f.max_blocks = 100000;
  f.changed_blocks_last = 40;
  f.integrate_ms_last = 2.56;
  f.last_error = "no transform";
  return f;
}

inline OccupancyStats Occupancy() {
  OccupancyStats o;
  o.stamp_s = 11.0;
  o.frames_inserted = 299;
  o.frames_dropped = 3;
  o.num_occupied = 12345;
  o.num_free = 970467;
  o.num_frontier = 3210;
  o.total_entropy_nats = 1234.5;
  o.mean_entropy_nats = 0.25;
  o.insert_ms_last = 13.1;
  return o;
}

inline SemanticStats Semantic() {
  SemanticStats s;
  s.stamp_s = 12.0;
  s.update_count = 20;
  s.tsdf_messages = 300;
  s.rejected_messages = 1;
  s.rejected_blocks = 2;
  s.blocks_total = 500;
  s.blocks_recomputed = 40;
  s.blocks_pending = 3;
  s.changes_gated = 25;
  s.changes_gated_total = 700;
  s.surface_voxels = 1000;
  s.voxels_per_class.assign(17, 0);
  s.voxels_per_class[1] = 300;
  s.voxels_per_class[2] = 500;
  s.voxels_per_class[6] = 200;
  s.total_entropy_nats = 321.0;
  s.latency_ms = 80.0;
  s.network_ms = 60.0;
  s.total_ms = 75.0;
  s.num_objects = 2;
  return s;
}

inline SceneObject Object(int id, int class_id, const char* name, double x) {
  SceneObject o;
  o.id = id;
  o.class_id = class_id;
  o.class_name = name;
  o.confidence = 0.75f;
  o.num_voxels = 100 + id;
  o.box_min_m[0] = x;
  o.box_min_m[1] = 1.0;
  o.box_max_m[0] = x + 0.5;
  o.box_max_m[1] = 1.5;
  o.box_max_m[2] = 0.9;
  o.centroid_m[0] = x + 0.25;
  o.centroid_m[1] = 1.25;
  o.centroid_m[2] = 0.45;
  return o;
}

inline ObjectList Objects() {
  ObjectList l;
  l.stamp_s = 13.0;
  l.objects = {Object(1, 8, "table", 1.0), Object(2, 6, "chair", 2.0)};
  return l;
}

inline NbvTarget Nbv() {
  NbvTarget n;
  n.stamp_s = 14.0;
  n.x_m = 3.5;
  n.y_m = -1.0;
  n.z_m = 1.0;
  n.yaw_rad = -2.5;
  return n;
}

inline PlanSummary Plan() {
  PlanSummary p;
  p.stamp_s = 15.0;
  p.total_poses = 50;
  p.length_m = 4.5;
  p.poses = {{0.0, 0.0, 0.1}, {1.0, 1.0, 0.2}, {2.0, 2.0, 0.3}};
  return p;
}

inline Collision CollisionRecord() {
  Collision c;
  c.stamp_s = 16.0;
  c.x_m = 1.0;
  c.y_m = 2.0;
  c.z_m = 0.1;
  c.instance_id = 12;
  c.class_id = 6;
  c.object_name = "chair_2";
  c.total_collisions = 3;
  return c;
}

inline RefereeScore Referee() {
  RefereeScore r;
  r.stamp_s = 18.0;
  r.gt_voxels = 9000;
  r.observed_voxels = 8307;
  r.correct_voxels = 7001;
  r.observed_fraction = 8307.0 / 9000.0;
  r.correct_fraction = 7001.0 / 9000.0;
  r.voxel_accuracy = 7001.0 / 8307.0;
  r.labelled_voxels = 12345;
  r.objects_total = 9;
  r.objects_identified = 5;
  r.distance_m = 12.25;
  r.time_s = 301.5;
  r.collisions = 2;
  return r;
}

// A room: occupied border, free inside, an unknown strip on the right.
inline Grid2d Grid(int width, int height) {
  Grid2d g;
  g.stamp_s = 17.0;
  g.resolution_m = 0.05;
  g.origin_x_m = -1.0;
  g.origin_y_m = -2.0;
  g.width = width;
  g.height = height;
  g.cells.assign(static_cast<size_t>(width * height), 0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::int8_t& c = g.cells[static_cast<size_t>(y * width + x)];
      if (x >= width - 5)
        c = -1;
      else if (x == 0 || y == 0 || y == height - 1 || x == width - 6)
        c = 100;
    }
  }
  return g;
}

}  // namespace asu::telemetry::test
