#include "asu_telemetry/synthetic_run.h"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cmath>

#include "asu_telemetry/channels.h"
#include "asu_telemetry/health_keys.h"
#include "asu_telemetry/message_codec.h"

namespace asu::telemetry {

namespace {

constexpr double kSimStartS = 100.0;  // the simulated clock when the log starts
constexpr double kSquarePeriodS = 40.0;
constexpr double kSpeedMps = 0.2;

struct Emitter {
  const SyntheticRunConfig& config;
  std::vector<SyntheticEvent>* events;
  void emit(Channel c, std::int64_t t_us, const Record& r) const {
    const std::int64_t utime = config.start_utime + t_us;
    events->push_back({utime, config.channel_prefix + ChannelSuffix(c), Encode(r, utime)});
  }
};

// Ticks of period_us from 0 to the end of the run, inclusive.
std::vector<std::int64_t> Ticks(const SyntheticRunConfig& c, double rate_hz) {
  const auto period_us = static_cast<std::int64_t>(std::llround(1e6 / rate_hz));
  const auto end_us = static_cast<std::int64_t>(std::llround(c.duration_s * 1e6));
  std::vector<std::int64_t> ticks;
  for (std::int64_t t = 0; t <= end_us; t += period_us) ticks.push_back(t);
  return ticks;
}

// Exact for whole microseconds that are whole or decimal seconds (a correctly rounded division).
double Seconds(std::int64_t t_us) { return static_cast<double>(t_us) / 1e6; }

// The square (1, 1) -> (3, 1) -> (3, 3) -> (1, 3), counter-clockwise, 10 s a side.
RobotPose SquarePose(double t_s, PoseSource source) {
  static constexpr double kCorners[4][2] = {{1, 1}, {3, 1}, {3, 3}, {1, 3}};
  const double phase = std::fmod(t_s, kSquarePeriodS);
  const int side = std::min(3, static_cast<int>(phase / 10.0));
  const double along_m = kSpeedMps * (phase - 10.0 * side);
  const double* a = kCorners[side];
  const double* b = kCorners[(side + 1) % 4];
  RobotPose p;
  p.stamp_s = kSimStartS + t_s;
  p.source = source;
  p.frame_id = source == PoseSource::kOdom ? "odom" : "map";
  p.x_m = a[0] + (b[0] - a[0]) * along_m / 2.0;
  p.y_m = a[1] + (b[1] - a[1]) * along_m / 2.0;
  p.yaw_rad = std::atan2(b[1] - a[1], b[0] - a[0]);
  p.pan_rad = 0.8 * std::sin(2.0 * M_PI * t_s / 8.0);
  if (source != PoseSource::kTf) {
    p.pan_rad = kUnknown;
    p.linear_mps = kSpeedMps;
    p.angular_radps = 0.0;
  }
  if (source == PoseSource::kOdom) p.x_m += 0.01 * t_s;  // drift
  return p;
}

void Poses(const Emitter& e) {
  const SyntheticRunConfig& c = e.config;
  for (std::int64_t t : Ticks(c, c.pose_rate_hz)) {
    const double s = Seconds(t);
    if (s > c.pose_gap_start_s && s < c.pose_gap_end_s) continue;
    e.emit(Channel::kPose, t, SquarePose(s, PoseSource::kTf));
  }
  for (std::int64_t t : Ticks(c, c.odom_rate_hz)) {
    e.emit(Channel::kOdom, t, SquarePose(Seconds(t), PoseSource::kOdom));
    e.emit(Channel::kGroundTruth, t, SquarePose(Seconds(t), PoseSource::kGroundTruth));
  }
}

void Planner(const Emitter& e) {
  const std::vector<std::int64_t> ticks = Ticks(e.config, 1.0);
  for (size_t k = 0; k < ticks.size(); ++k) {
    const int i = static_cast<int>(k);
    const double t = Seconds(ticks[k]);
    const double progress_s = std::min(t, kSquarePeriodS);
    PlannerStatus p;
    p.stamp_s = kSimStartS + t;
    p.total_entropy_nats = 1000.0 - 21.5 * progress_s;
    p.coverage_fraction = 0.1 + 0.02 * progress_s;
    p.stages = {{"entropy", 2.0 + i % 5},
                {"vsf", 10.0 + i % 10},
                {"nbv", 1.0},
                {"astar", 5.0 + 0.5 * (i % 4)}};
    p.nbv_targets = i / 8 + 1;
    p.nbv_reached = i / 8;
    if (k + 1 == ticks.size()) {
      p.state = "done";
      p.reason = "remaining information 140.0 nats is below the threshold 150.0 nats";
    } else {
      p.state = t < 5.0 ? "initial_scan" : "moving";
    }
    e.emit(Channel::kPlanner, ticks[k], p);
    if (i % 8 != 0) continue;
    const int n = i / 8;
    NbvTarget nbv;
    nbv.stamp_s = p.stamp_s;
    nbv.x_m = 1.5 + 0.3 * n;
    nbv.y_m = 1.0 + 0.4 * n;
    nbv.z_m = 1.0;
    nbv.yaw_rad = std::remainder(n * M_PI / 2.0, 2.0 * M_PI);
    e.emit(Channel::kNbv, ticks[k], nbv);
    const RobotPose from = SquarePose(t, PoseSource::kTf);
    PlanSummary plan;
    plan.stamp_s = p.stamp_s;
    plan.total_poses = 11;
    plan.length_m = std::hypot(nbv.x_m - from.x_m, nbv.y_m - from.y_m);
    for (int j = 0; j <= 10; ++j) {
      plan.poses.push_back({from.x_m + (nbv.x_m - from.x_m) * j / 10.0,
                            from.y_m + (nbv.y_m - from.y_m) * j / 10.0, nbv.yaw_rad});
    }
    e.emit(Channel::kPath, ticks[k], plan);
  }
}

NodeHealth Health(const std::string& name, double t, HealthLevel level,
                  const std::string& message) {
  NodeHealth h;
  h.stamp_s = kSimStartS + t;
  h.name = name;
  h.hardware_id = "none";
  h.level = level;
  h.message = message;
  return h;
}

void HealthReports(const Emitter& e) {
  const std::vector<std::int64_t> ticks = Ticks(e.config, 0.5);
  for (size_t k = 0; k < ticks.size(); ++k) {
    const double t = Seconds(ticks[k]);
    const bool sim_warn = t == 16.0;
    NodeHealth sim =
        Health("asu_sim: simulator", t, sim_warn ? HealthLevel::kWarn : HealthLevel::kOk,
               sim_warn ? "2 non-finite commands ignored since the last status"
                        : "simulating at 1.00x real time (1.00x requested)");
    sim.rates_hz = {{"cmd_vel", 10.0}, {"pan_cmd", 10.0}};
    sim.latencies_ms = {{"step", 1.5}};
    sim.rejected = {{"non_finite_cmd_vel", t >= 16.0 ? 2 : 0}, {"non_finite_pan_cmd", 0}};
    sim.values = {{"real_time_factor", "1"}, {"sim_time_s", FormatHealthNumber(kSimStartS + t)}};
    e.emit(Channel::kHealth, ticks[k], sim);

    const bool fusion_warn = t == 10.0 || t == 30.0;
    NodeHealth fusion = Health(
        "asu_fusion: integration", t, fusion_warn ? HealthLevel::kWarn : HealthLevel::kOk,
        t == 10.0   ? "1 frames dropped or rejected since the last status; last: bad encoding"
        : t == 30.0 ? "3 frames dropped or rejected since the last status; last: no transform"
                    : "integrating");
    fusion.rates_hz = {{"frames", 30.0}, {"integrated", t >= 10.0 ? 29.5 : 30.0}};
    fusion.latencies_ms = {{"frame_age", 40.0}, {"integrate", 2.5 + 0.5 * (k % 3)}};
    fusion.dropped = {{"no_transform", t >= 30.0 ? 3 : 0}};
    fusion.rejected = {{"bad_encoding", t >= 10.0 ? 1 : 0}, {"size_mismatch", 0}};
    e.emit(Channel::kHealth, ticks[k], fusion);

    NodeHealth occupancy = Health("asu_occupancy: insertion", t, HealthLevel::kOk, "inserting");
    occupancy.rates_hz = {{"frames", 30.0}, {"inserted", 30.0}};
    occupancy.latencies_ms = {{"frame_age", 45.0}, {"insert", 13.0}};
    occupancy.dropped = {{"stale_frame", 0}, {"no_transform", 0}};
    occupancy.rejected = {{"bad_image", 0}};
    e.emit(Channel::kHealth, ticks[k], occupancy);
  }
}

void MapStatus(const Emitter& e) {
  const std::vector<std::int64_t> ticks = Ticks(e.config, 1.0);
  for (size_t k = 0; k < ticks.size(); ++k) {
    const int i = static_cast<int>(k);
    const double t = Seconds(ticks[k]);
    FusionStats f;
    f.stamp_s = kSimStartS + t;
    f.frames_integrated = 30 * i;
    f.frames_dropped = (t >= 10.0 ? 1 : 0) + (t >= 30.0 ? 3 : 0);
    f.num_blocks = 50 * i;
    f.max_blocks = 100000;
    f.changed_blocks_last = 40;
    f.integrate_ms_last = 2.5 + 0.5 * (i % 3);
    e.emit(Channel::kFusion, ticks[k], f);
    OccupancyStats o;
    o.stamp_s = f.stamp_s;
    o.frames_inserted = 30 * i;
    o.num_occupied = 100 * i;
    o.num_free = 2000 * i;
    o.num_frontier = std::max(0, 300 - 5 * i);
    o.total_entropy_nats = 500.0 - 10.0 * std::min(t, kSquarePeriodS);
    o.mean_entropy_nats = 0.5;
    o.insert_ms_last = 13.0 + i % 2;
    e.emit(Channel::kOccupancy, ticks[k], o);
    if (t < 2.0) continue;
    SemanticStats s;
    s.stamp_s = f.stamp_s;
    s.update_count = i - 1;
    s.tsdf_messages = 30 * i;
    s.blocks_total = 40 * i;
    s.surface_voxels = 80 * i;
    s.voxels_per_class.assign(17, 0);
    s.voxels_per_class[1] = 32 * i;  // wall
    s.voxels_per_class[2] = 24 * i;  // floor
    s.voxels_per_class[4] = 8 * i;   // door
    s.voxels_per_class[6] = 8 * i;   // chair
    s.voxels_per_class[8] = 8 * i;   // table
    s.total_entropy_nats = 300.0 - 6.0 * std::min(t, kSquarePeriodS);
    s.total_ms = 50.0 + i % 5;
    s.num_objects = 2;
    e.emit(Channel::kSemantic, ticks[k], s);
  }
}

SceneObject Box(int id, int class_id, const char* name, double x0, double y0, double x1, double y1,
                double z1) {
  SceneObject o;
  o.id = id;
  o.class_id = class_id;
  o.class_name = name;
  o.confidence = 0.8f;
  o.num_voxels = 200;
  o.box_min_m[0] = x0;
  o.box_min_m[1] = y0;
  o.box_max_m[0] = x1;
  o.box_max_m[1] = y1;
  o.box_max_m[2] = z1;
  o.centroid_m[0] = 0.5 * (x0 + x1);
  o.centroid_m[1] = 0.5 * (y0 + y1);
  o.centroid_m[2] = 0.5 * z1;
  return o;
}

void ObjectsAndGrid(const Emitter& e) {
  const std::vector<SceneObject> objects = {Box(1, 8, "table", 1.7, 1.6, 2.3, 2.4, 0.75),
                                            Box(2, 6, "chair", 2.5, 2.0, 2.9, 2.4, 0.9)};
  for (std::int64_t t : Ticks(e.config, 0.2)) {
    ObjectList list;
    list.stamp_s = kSimStartS + Seconds(t);
    list.objects = objects;
    e.emit(Channel::kObjects, t, list);
  }
  for (std::int64_t t : Ticks(e.config, 0.1)) {
    Grid2d g;
    g.stamp_s = kSimStartS + Seconds(t);
    g.resolution_m = 0.05;
    g.width = g.height = 100;
    g.cells.assign(100 * 100, -1);
    const int explored = std::min(100, 20 + static_cast<int>(2.0 * Seconds(t)));
    for (int y = 0; y < 100; ++y) {
      for (int x = 0; x < explored; ++x) {
        const double cx = (x + 0.5) * 0.05, cy = (y + 0.5) * 0.05;
        bool occupied = x == 0 || y == 0 || x == 99 || y == 99;
        for (const SceneObject& o : objects) {
          occupied |= cx >= o.box_min_m[0] && cx <= o.box_max_m[0] && cy >= o.box_min_m[1] &&
                      cy <= o.box_max_m[1];
        }
        g.cells[y * 100 + x] = occupied ? 100 : 0;
      }
    }
    e.emit(Channel::kGrid, t, g);
  }
  if (e.config.duration_s >= 25.0) {
    Collision c;
    c.stamp_s = kSimStartS + 25.0;
    c.x_m = 2.0;
    c.y_m = 3.2;
    c.z_m = 0.1;
    c.instance_id = 12;
    c.class_id = 11;
    c.object_name = "bookshelf_4";
    c.total_collisions = 1;
    e.emit(Channel::kCollision, 25000000, c);
  }
}

// The referee at 1 Hz: of 4000 observable voxels 75 i are observed and 60 i labelled correctly
// (accuracy 0.8), one object of 5 identified every 10 s, the distance of the square driven.
void Referee(const Emitter& e) {
  if (!e.config.referee) return;
  for (std::int64_t tick : Ticks(e.config, 1.0)) {
    const double t = Seconds(tick);
    const auto i = static_cast<std::int64_t>(std::llround(std::min(t, kSquarePeriodS)));
    RefereeScore r;
    r.stamp_s = kSimStartS + t;
    r.gt_voxels = 4000;
    r.observed_voxels = 75 * i;
    r.correct_voxels = 60 * i;
    r.observed_fraction = static_cast<double>(r.observed_voxels) / r.gt_voxels;
    r.correct_fraction = static_cast<double>(r.correct_voxels) / r.gt_voxels;
    r.voxel_accuracy = i > 0 ? static_cast<double>(r.correct_voxels) / r.observed_voxels : 0.0;
    r.labelled_voxels = 80 * i;
    r.objects_total = 5;
    r.objects_identified = static_cast<int>(i / 10);
    r.distance_m = kSpeedMps * static_cast<double>(i);
    r.time_s = t;
    r.collisions = t >= 25.0 ? 1 : 0;
    e.emit(Channel::kReferee, tick, r);
  }
}

}  // namespace

std::vector<SyntheticEvent> MakeSyntheticRun(const SyntheticRunConfig& config) {
  std::vector<SyntheticEvent> events;
  const Emitter e{config, &events};
  Poses(e);
  Planner(e);
  HealthReports(e);
  MapStatus(e);
  ObjectsAndGrid(e);
  Referee(e);
  std::stable_sort(
      events.begin(), events.end(),
      [](const SyntheticEvent& a, const SyntheticEvent& b) { return a.utime < b.utime; });
  return events;
}

Status WriteSyntheticRun(const SyntheticRunConfig& config, const std::string& path) {
  if (!(config.duration_s > 0.0) || !(config.pose_rate_hz > 0.0) || !(config.odom_rate_hz > 0.0)) {
    return Status::Error("synthetic run: duration and rates must be positive");
  }
  lcm::LogFile file(path, "w");
  if (!file.good()) return Status::Error("cannot write '" + path + "'");
  for (SyntheticEvent& ev : MakeSyntheticRun(config)) {
    lcm::LogEvent le;
    le.eventnum = 0;  // the writer numbers events itself
    le.timestamp = ev.utime;
    le.channel = ev.channel;
    le.datalen = static_cast<std::int32_t>(ev.data.size());
    le.data = ev.data.data();
    if (file.writeEvent(&le) != 0) return Status::Error("write failed on '" + path + "'");
  }
  return Status::Ok();
}

}  // namespace asu::telemetry
