// report.json and series.json (report_writer.h).
#include <cmath>
#include <map>

#include "asu_core/class_catalog.h"
#include "asu_telemetry/health_keys.h"
#include "asu_telemetry/report_writer.h"

namespace asu::telemetry {

namespace {

using nlohmann::json;

json SummaryJson(const Summary& s) {
  return {{"count", s.count},
          {"median_ms", s.median},
          {"p95_ms", s.p95},
          {"max_ms", s.max},
          {"mean_ms", s.mean}};
}

json CountsJson(const std::vector<NamedCount>& counts) {
  json j = json::object();
  for (const NamedCount& c : counts) j[c.name] = c.count;
  return j;
}

// JSON has no NaN: curves keep only finite points.
void AppendPoint(json* xs, json* ys, double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  xs->push_back(x);
  ys->push_back(y);
}

json PoseSeries(const std::vector<Logged<RobotPose>>& poses) {
  json j = {{"t_s", json::array()}, {"x_m", json::array()}, {"y_m", json::array()}};
  for (const auto& p : poses) {
    if (!std::isfinite(p.value.x_m) || !std::isfinite(p.value.y_m)) continue;
    j["t_s"].push_back(p.value.stamp_s);
    j["x_m"].push_back(p.value.x_m);
    j["y_m"].push_back(p.value.y_m);
  }
  return j;
}

// Every score whose figures are all finite, so the curves share their x values.
json RefereeSeries(const std::vector<Logged<RefereeScore>>& scores) {
  json j = {{"t_s", json::array()},
            {"distance_m", json::array()},
            {"observed_fraction", json::array()},
            {"correct_fraction", json::array()},
            {"voxel_accuracy", json::array()},
            {"objects_identified", json::array()},
            {"objects_total", json::array()}};
  for (const auto& s : scores) {
    const RefereeScore& r = s.value;
    if (!std::isfinite(r.stamp_s) || !std::isfinite(r.distance_m) ||
        !std::isfinite(r.observed_fraction) || !std::isfinite(r.correct_fraction) ||
        !std::isfinite(r.voxel_accuracy)) {
      continue;
    }
    j["t_s"].push_back(r.stamp_s);
    j["distance_m"].push_back(r.distance_m);
    j["observed_fraction"].push_back(r.observed_fraction);
    j["correct_fraction"].push_back(r.correct_fraction);
    j["voxel_accuracy"].push_back(r.voxel_accuracy);
    j["objects_identified"].push_back(r.objects_identified);
    j["objects_total"].push_back(r.objects_total);
  }
  return j;
}

json ClassRgb(int class_id) {
  if (class_id < 0 || class_id >= kNumClasses) return json::array({128, 128, 128});
  const auto& rgb = ClassInfoOf(static_cast<ClassId>(class_id)).rgb;
  return json::array({rgb[0], rgb[1], rgb[2]});
}

}  // namespace

json FiguresJson(const RunFigures& f) {
  json j;
  // 2: the referee's score ("referee", "progress_source") and the planner's figures under names
  // that say what they are; the version 1 keys final_coverage_fraction and final_entropy_nats
  // are kept with the same values for older readers.
  j["report_version"] = kReportJsonVersion;
  j["events"] = f.events;
  j["undecodable"] = f.undecodable;
  j["log_duration_s"] = f.log_duration_s;
  j["sim_start_s"] = f.sim_start_s;
  j["sim_end_s"] = f.sim_end_s;
  j["sim_duration_s"] = f.sim_duration_s;
  j["distance_source"] = f.distance_source;
  j["distance_m"] = f.distance_m;
  j["ground_truth_distance_m"] = f.ground_truth_distance_m;
  j["pose_jumps_skipped"] = f.pose_jumps_skipped;
  j["progress_source"] = f.has_referee ? "referee" : (f.has_planner ? "planner" : "none");
  j["referee"] = {{"present", f.has_referee}, {"samples", f.referee_samples}};
  if (f.has_referee) {
    const RefereeScore& r = f.referee;
    j["referee"]["final"] = {{"observed_fraction", r.observed_fraction},
                             {"correct_fraction", r.correct_fraction},
                             {"voxel_accuracy", r.voxel_accuracy},
                             {"objects_identified", r.objects_identified},
                             {"objects_total", r.objects_total},
                             {"gt_voxels", r.gt_voxels},
                             {"observed_voxels", r.observed_voxels},
                             {"correct_voxels", r.correct_voxels},
                             {"labelled_voxels", r.labelled_voxels},
                             {"distance_m", r.distance_m},
                             {"time_s", r.time_s},
                             {"stamp_s", r.stamp_s},
                             {"collisions", r.collisions}};
  }
  j["planner"] = {{"present", f.has_planner},
                  {"final_state", f.final_state},
                  {"final_reason", f.final_reason},
                  {"final_known_volume_fraction", f.final_known_volume_fraction},
                  {"final_remaining_information_nats", f.final_remaining_information_nats},
                  {"final_coverage_fraction", f.final_known_volume_fraction},  // version 1 name
                  {"final_entropy_nats", f.final_remaining_information_nats},  // version 1 name
                  {"nbv_targets", f.nbv_targets},
                  {"nbv_reached", f.nbv_reached},
                  {"nbvs_logged", f.nbvs_logged},
                  {"last_path_length_m", f.last_path_length_m}};
  j["collisions"] = f.collisions;
  j["stages"] = json::object();
  for (const StageFigures& s : f.stages) j["stages"][s.name] = SummaryJson(s.ms);
  j["health"] = json::object();
  for (const HealthFigures& h : f.health) {
    json hj = {{"reports", h.reports},
               {"worst_level", HealthLevelName(h.worst)},
               {"last_level", HealthLevelName(h.last)},
               {"warn_reports", h.warn_reports},
               {"error_reports", h.error_reports},
               {"last_message", h.last_message},
               {"max_gap_s", h.max_gap_s},
               {"dropped", CountsJson(h.dropped)},
               {"rejected", CountsJson(h.rejected)}};
    for (const auto& [name, s] : h.rates_hz) {
      hj["rates_hz"][name] = {{"median_hz", s.median}, {"mean_hz", s.mean}, {"max_hz", s.max}};
    }
    for (const auto& [name, s] : h.latencies_ms) hj["latencies_ms"][name] = SummaryJson(s);
    j["health"][h.name] = hj;
  }
  j["channels"] = json::object();
  for (const ChannelFigures& c : f.channels) {
    j["channels"][c.name] = {
        {"type", c.type},       {"messages", c.messages},   {"undecodable", c.undecodable},
        {"rate_hz", c.rate_hz}, {"max_gap_s", c.max_gap_s}, {"max_gap_at_s", c.max_gap_at_s},
        {"gaps", c.gaps}};
  }
  j["map"] = {{"has_fusion", f.has_fusion},
              {"has_occupancy", f.has_occupancy},
              {"has_semantic", f.has_semantic},
              {"fusion_blocks", f.fusion_blocks},
              {"fusion_frames_integrated", f.fusion_frames},
              {"fusion_frames_dropped", f.fusion_dropped},
              {"occupied_voxels", f.occupied_voxels},
              {"free_voxels", f.free_voxels},
              {"frontier_voxels", f.frontier_voxels},
              {"occupancy_entropy_nats", f.occupancy_entropy_nats},
              {"labelled_voxels", f.labelled_voxels},
              {"semantic_entropy_nats", f.semantic_entropy_nats},
              {"objects", f.objects}};
  json per_class = json::object();
  for (size_t i = 0; i < f.voxels_per_class.size(); ++i) {
    per_class[ClassName(static_cast<ClassId>(i))] = f.voxels_per_class[i];
  }
  j["map"]["labelled_voxels_per_class"] = per_class;
  return j;
}

json SeriesJson(const RunLog& log) {
  json j;
  j["pose"] = PoseSeries(log.poses);
  j["ground_truth"] = PoseSeries(log.ground_truth);
  j["odom"] = PoseSeries(log.odoms);

  json known = {{"t_s", json::array()}, {"fraction", json::array()}};
  json entropy = {{"t_s", json::array()}, {"nats", json::array()}};
  for (const auto& p : log.planner) {
    AppendPoint(&known["t_s"], &known["fraction"], p.value.stamp_s, p.value.coverage_fraction);
    AppendPoint(&entropy["t_s"], &entropy["nats"], p.value.stamp_s, p.value.total_entropy_nats);
  }
  j["known_volume"] = known;
  j["planner_entropy"] = entropy;
  j["referee"] = RefereeSeries(log.referee);
  json occ = {{"t_s", json::array()}, {"nats", json::array()}};
  for (const auto& o : log.occupancy) {
    AppendPoint(&occ["t_s"], &occ["nats"], o.value.stamp_s, o.value.total_entropy_nats);
  }
  j["occupancy_entropy"] = occ;
  json sem = {{"t_s", json::array()}, {"nats", json::array()}};
  for (const auto& s : log.semantic) {
    AppendPoint(&sem["t_s"], &sem["nats"], s.value.stamp_s, s.value.total_entropy_nats);
  }
  j["semantic_entropy"] = sem;

  // Stage samples in the order they first appear.
  json stages = json::array();
  std::map<std::string, size_t> index;
  for (const auto& p : log.planner) {
    for (const StageTime& s : p.value.stages) {
      if (!index.count(s.name)) {
        index[s.name] = stages.size();
        stages.push_back({{"name", s.name}, {"ms", json::array()}});
      }
      if (std::isfinite(s.ms)) stages[index[s.name]]["ms"].push_back(s.ms);
    }
  }
  auto add_stage = [&stages](const std::string& name, json ms) {
    if (!ms.empty()) stages.push_back({{"name", name}, {"ms", std::move(ms)}});
  };
  json ms = json::array();
  for (const auto& f : log.fusion) {
    if (std::isfinite(f.value.integrate_ms_last)) ms.push_back(f.value.integrate_ms_last);
  }
  add_stage("fusion integrate", ms);
  ms = json::array();
  for (const auto& o : log.occupancy) {
    if (std::isfinite(o.value.insert_ms_last)) ms.push_back(o.value.insert_ms_last);
  }
  add_stage("occupancy insert", ms);
  ms = json::array();
  for (const auto& s : log.semantic) {
    if (std::isfinite(s.value.total_ms)) ms.push_back(s.value.total_ms);
  }
  add_stage("semantic update", ms);
  j["stages"] = stages;

  j["channels"] = json::array();
  for (const auto& [name, c] : log.channels) {
    j["channels"].push_back({{"name", name}, {"log_t_s", c.log_s}});
  }
  j["log_duration_s"] = log.end_log_s;

  j["nbvs"] = json::array();
  for (const auto& n : log.nbvs) {
    j["nbvs"].push_back({{"x_m", n.value.x_m}, {"y_m", n.value.y_m}, {"yaw_rad", n.value.yaw_rad}});
  }
  j["path"] = nullptr;
  if (log.last_path) {
    json path = {{"x_m", json::array()}, {"y_m", json::array()}};
    for (const PathPoint& p : log.last_path->value.poses) {
      AppendPoint(&path["x_m"], &path["y_m"], p.x_m, p.y_m);
    }
    j["path"] = path;
  }
  j["grid"] = nullptr;
  if (log.last_grid) {
    const Grid2d& g = log.last_grid->value;
    j["grid"] = {{"resolution_m", g.resolution_m},
                 {"origin_x_m", g.origin_x_m},
                 {"origin_y_m", g.origin_y_m},
                 {"width", g.width},
                 {"height", g.height},
                 {"cells", g.cells}};
  }
  j["objects"] = json::array();
  if (log.last_objects) {
    for (const SceneObject& o : log.last_objects->value.objects) {
      j["objects"].push_back({{"id", o.id},
                              {"class_id", o.class_id},
                              {"class_name", o.class_name},
                              {"rgb", ClassRgb(o.class_id)},
                              {"box_min_m", {o.box_min_m[0], o.box_min_m[1], o.box_min_m[2]}},
                              {"box_max_m", {o.box_max_m[0], o.box_max_m[1], o.box_max_m[2]}}});
    }
  }
  j["collisions"] = json::array();
  for (const auto& c : log.collisions) {
    j["collisions"].push_back(
        {{"x_m", c.value.x_m}, {"y_m", c.value.y_m}, {"object_name", c.value.object_name}});
  }
  j["classes"] = json::array();
  for (const ClassInfo& c : ClassCatalog()) {
    j["classes"].push_back({{"id", c.id}, {"name", c.name}, {"rgb", ClassRgb(c.id)}});
  }
  return j;
}

}  // namespace asu::telemetry
