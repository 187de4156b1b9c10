#include "asu_telemetry/run_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <tuple>

namespace asu::telemetry {

namespace {

// Distance along a pose sequence; steps longer than kMaxPoseStepM are skipped and counted.
double Distance(const std::vector<Logged<RobotPose>>& poses, int* jumps) {
  double d = 0.0;
  const RobotPose* prev = nullptr;
  for (const auto& p : poses) {
    const RobotPose& r = p.value;
    if (!std::isfinite(r.x_m) || !std::isfinite(r.y_m)) continue;
    if (prev) {
      const double step = std::hypot(r.x_m - prev->x_m, r.y_m - prev->y_m);
      if (step > kMaxPoseStepM) {
        ++*jumps;
      } else {
        d += step;
      }
    }
    prev = &r;
  }
  return d;
}

ChannelFigures ChannelStats(const std::string& name, const ChannelLog& c) {
  ChannelFigures f;
  f.name = name;
  f.type = c.type;
  f.messages = c.log_s.size();
  f.undecodable = c.undecodable;
  if (c.log_s.size() < 2) return f;
  // Positive intervals only: sources that share a channel (ASU_HEALTH) may send at one instant.
  std::vector<double> intervals;
  for (size_t i = 1; i < c.log_s.size(); ++i) {
    const double dt = c.log_s[i] - c.log_s[i - 1];
    if (dt > 0.0) intervals.push_back(dt);
    if (dt > f.max_gap_s) {
      f.max_gap_s = dt;
      f.max_gap_at_s = c.log_s[i - 1];
    }
  }
  const double span = c.log_s.back() - c.log_s.front();
  f.rate_hz = span > 0.0 ? static_cast<double>(c.log_s.size() - 1) / span : 0.0;
  const double threshold = std::max(1.0, 5.0 * Quantile(intervals, 0.5));
  for (double dt : intervals) f.gaps += dt > threshold ? 1 : 0;
  return f;
}

void SimRange(double stamp_s, double* lo, double* hi) {
  if (!std::isfinite(stamp_s) || stamp_s <= 0.0) return;
  *lo = std::min(*lo, stamp_s);
  *hi = std::max(*hi, stamp_s);
}

std::vector<StageFigures> Stages(const RunLog& log) {
  // Planner stages in order of first appearance, then the mapping nodes' per-frame times.
  std::vector<std::string> order;
  std::map<std::string, std::vector<double>> samples;
  for (const auto& p : log.planner) {
    for (const StageTime& s : p.value.stages) {
      if (!samples.count(s.name)) order.push_back(s.name);
      samples[s.name].push_back(s.ms);
    }
  }
  std::vector<StageFigures> out;
  for (const std::string& name : order) out.push_back({name, Summarize(samples[name])});
  auto add = [&out](const std::string& name, const std::vector<double>& v) {
    if (!v.empty()) out.push_back({name, Summarize(v)});
  };
  std::vector<double> v;
  for (const auto& f : log.fusion) v.push_back(f.value.integrate_ms_last);
  add("fusion integrate", v);
  v.clear();
  for (const auto& o : log.occupancy) v.push_back(o.value.insert_ms_last);
  add("occupancy insert", v);
  v.clear();
  for (const auto& s : log.semantic) v.push_back(s.value.total_ms);
  add("semantic update", v);
  return out;
}

std::vector<HealthFigures> Health(const RunLog& log) {
  std::map<std::string, HealthFigures> by_name;
  std::map<std::string, std::map<std::string, std::vector<double>>> rates, latencies;
  std::map<std::string, double> last_report_s;
  for (const auto& h : log.health) {
    const NodeHealth& r = h.value;
    HealthFigures& f = by_name[r.name];
    if (f.reports > 0) f.max_gap_s = std::max(f.max_gap_s, h.log_s - last_report_s[r.name]);
    last_report_s[r.name] = h.log_s;
    f.name = r.name;
    ++f.reports;
    if (r.level != HealthLevel::kStale && r.level > f.worst) f.worst = r.level;
    f.warn_reports += r.level == HealthLevel::kWarn ? 1 : 0;
    f.error_reports += r.level == HealthLevel::kError ? 1 : 0;
    f.last = r.level;
    f.last_message = r.message;
    f.dropped = r.dropped;
    f.rejected = r.rejected;
    for (const NamedValue& v : r.rates_hz) rates[r.name][v.name].push_back(v.value);
    for (const NamedValue& v : r.latencies_ms) latencies[r.name][v.name].push_back(v.value);
  }
  std::vector<HealthFigures> out;
  for (auto& [name, f] : by_name) {
    for (const auto& [key, v] : rates[name]) f.rates_hz.emplace_back(key, Summarize(v));
    for (const auto& [key, v] : latencies[name]) f.latencies_ms.emplace_back(key, Summarize(v));
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace

RunFigures AnalyzeRun(const RunLog& log) {
  RunFigures f;
  f.events = log.events;
  f.undecodable = log.undecodable;
  f.log_duration_s = log.end_log_s;

  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : log.poses) SimRange(p.value.stamp_s, &lo, &hi);
  for (const auto& p : log.ground_truth) SimRange(p.value.stamp_s, &lo, &hi);
  for (const auto& p : log.odoms) SimRange(p.value.stamp_s, &lo, &hi);
  for (const auto& p : log.planner) SimRange(p.value.stamp_s, &lo, &hi);
  for (const auto& p : log.fusion) SimRange(p.value.stamp_s, &lo, &hi);
  for (const auto& p : log.occupancy) SimRange(p.value.stamp_s, &lo, &hi);
  for (const auto& p : log.referee) SimRange(p.value.stamp_s, &lo, &hi);
  if (lo <= hi) {
    f.sim_start_s = lo;
    f.sim_end_s = hi;
    f.sim_duration_s = hi - lo;
  }

  if (!log.poses.empty()) {
    f.distance_source = "ASU_POSE, tf map -> base_link";
    f.distance_m = Distance(log.poses, &f.pose_jumps_skipped);
  } else if (!log.ground_truth.empty()) {
    f.distance_source = "ASU_GROUND_TRUTH";
    f.distance_m = Distance(log.ground_truth, &f.pose_jumps_skipped);
  } else if (!log.odoms.empty()) {
    f.distance_source = "ASU_ODOM";
    f.distance_m = Distance(log.odoms, &f.pose_jumps_skipped);
  } else {
    f.distance_source = "none (no pose channel in the log)";
  }
  if (!log.ground_truth.empty()) {
    int jumps = 0;
    f.ground_truth_distance_m = Distance(log.ground_truth, &jumps);
  }

  if (!log.planner.empty()) {
    const PlannerStatus& p = log.planner.back().value;
    f.has_planner = true;
    f.final_state = p.state;
    f.final_reason = p.reason;
    f.final_known_volume_fraction = p.coverage_fraction;
    f.final_remaining_information_nats = p.total_entropy_nats;
    f.nbv_targets = p.nbv_targets;
    f.nbv_reached = p.nbv_reached;
  }
  if (!log.referee.empty()) {
    f.has_referee = true;
    f.referee_samples = static_cast<int>(log.referee.size());
    f.referee = log.referee.back().value;
  }
  std::set<std::tuple<double, double, double>> targets;
  for (const auto& n : log.nbvs) targets.insert({n.value.x_m, n.value.y_m, n.value.yaw_rad});
  f.nbvs_logged = static_cast<int>(targets.size());
  if (log.last_path) f.last_path_length_m = log.last_path->value.length_m;
  for (const auto& c : log.collisions)
    f.collisions = std::max(f.collisions, c.value.total_collisions);

  f.stages = Stages(log);
  f.health = Health(log);
  for (const auto& [name, c] : log.channels) f.channels.push_back(ChannelStats(name, c));

  if (!log.fusion.empty()) {
    f.has_fusion = true;
    const FusionStats& s = log.fusion.back().value;
    f.fusion_blocks = s.num_blocks;
    f.fusion_frames = s.frames_integrated;
    f.fusion_dropped = s.frames_dropped;
  }
  if (!log.occupancy.empty()) {
    f.has_occupancy = true;
    const OccupancyStats& s = log.occupancy.back().value;
    f.occupied_voxels = s.num_occupied;
    f.free_voxels = s.num_free;
    f.frontier_voxels = s.num_frontier;
    f.occupancy_entropy_nats = s.total_entropy_nats;
  }
  if (!log.semantic.empty()) {
    f.has_semantic = true;
    const SemanticStats& s = log.semantic.back().value;
    f.labelled_voxels = s.surface_voxels;
    f.voxels_per_class = s.voxels_per_class;
    f.semantic_entropy_nats = s.total_entropy_nats;
    f.objects = s.num_objects;
  }
  if (log.last_objects) f.objects = static_cast<int>(log.last_objects->value.objects.size());
  return f;
}

}  // namespace asu::telemetry
