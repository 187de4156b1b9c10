// asu_telemetry_bench [--json FILE] [--hours H] [--with-plots]: the telemetry's costs on fixed,
// deterministic workloads (Release build):
//  - per message on the bridge's LCM side: encode (struct -> LCM bytes) and the whole publish path
//    (encode, rate limiter, LCM memq:// publish) for each record type, median of 2000 runs;
//  - the report on a long log: a synthetic run of H hours (default 1) written as an LCM log, then
//    read + analysed + series exported (and, with --with-plots, the whole asu_report with PNGs).
// The ROS side of the bridge (deserialising the ROS message, ros_conversions) is not included.
#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "asu_telemetry/log_reader.h"
#include "asu_telemetry/report_tool.h"
#include "asu_telemetry/report_writer.h"
#include "asu_telemetry/run_analysis.h"
#include "asu_telemetry/stats.h"
#include "asu_telemetry/synthetic_run.h"
#include "asu_telemetry/telemetry_publisher.h"

namespace {

using namespace asu::telemetry;
using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// A representative record per channel kind: a 300 x 300 grid (a 15 m house at 0.05 m), 200 path
// poses, a health status with 10 keys.
std::vector<std::pair<std::string, std::pair<Channel, Record>>> Workload() {
  RobotPose pose;
  pose.x_m = 1.0;
  PlannerStatus planner;
  planner.state = "moving";
  planner.stages = {{"entropy", 1}, {"vsf", 2}, {"nbv", 3}, {"astar", 4}};
  NodeHealth health;
  health.name = "asu_fusion: integration";
  health.rates_hz = {{"frames", 30}, {"integrated", 30}};
  health.latencies_ms = {{"frame_age", 40}, {"integrate", 2.5}};
  health.rejected = {{"bad_camera_info", 0},
                     {"size_mismatch", 0},
                     {"bad_encoding", 1},
                     {"no_valid_depth", 0},
                     {"integration_failed", 0}};
  health.dropped = {{"no_transform", 3}};
  PlanSummary path;
  for (int i = 0; i < 200; ++i) path.poses.push_back({0.05 * i, 0.02 * i, 0.01 * i});
  Grid2d grid;
  grid.width = grid.height = 300;
  grid.cells.assign(300 * 300, -1);
  for (int y = 20; y < 280; ++y) {
    for (int x = 20; x < 280; ++x) {
      grid.cells[y * 300 + x] = (x == 20 || y == 20 || x == 279 || y == 279 || x == 150) ? 100 : 0;
    }
  }
  SemanticStats semantic;
  semantic.voxels_per_class.assign(17, 1000);
  return {{"pose_t", {Channel::kPose, pose}},
          {"planner_status_t", {Channel::kPlanner, planner}},
          {"health_t", {Channel::kHealth, health}},
          {"semantic_status_t", {Channel::kSemantic, semantic}},
          {"path_t (200 poses)", {Channel::kPath, path}},
          {"grid_t (300x300)", {Channel::kGrid, grid}}};
}

nlohmann::json BenchMessages() {
  nlohmann::json out = nlohmann::json::object();
  PublisherConfig config;
  for (Channel c : kAllChannels) config.channels.maxRateHz(c) = 1e9;  // measure, do not limit
  TelemetryPublisher pub(config, std::make_unique<LcmLink>("memq://"));
  pub.start(0.0);
  constexpr int kRuns = 2000;
  for (const auto& [name, item] : Workload()) {
    const auto& [channel, record] = item;
    std::vector<double> encode_us, publish_us;
    size_t bytes = 0;
    for (int i = 0; i < kRuns; ++i) {
      const auto t0 = Clock::now();
      bytes = Encode(record, i).size();
      const auto t1 = Clock::now();
      pub.publish(channel, record, i, static_cast<double>(i));
      const auto t2 = Clock::now();
      encode_us.push_back(Ms(t0, t1) * 1e3);
      publish_us.push_back(Ms(t1, t2) * 1e3);
    }
    const Summary e = Summarize(encode_us), p = Summarize(publish_us);
    out[name] = {{"bytes", bytes},
                 {"encode_us_median", e.median},
                 {"publish_us_median", p.median},
                 {"publish_us_p95", p.p95}};
    std::printf("  %-20s %7zu bytes  encode %8.2f us  publish %8.2f us (p95 %.2f)\n", name.c_str(),
                bytes, e.median, p.median, p.p95);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string json_path;
  double hours = 1.0;
  bool with_plots = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json" && i + 1 < argc) {
      json_path = argv[++i];
    } else if (a == "--hours" && i + 1 < argc) {
      hours = std::atof(argv[++i]);
    } else if (a == "--with-plots") {
      with_plots = true;
    } else if (a == "-h" || a == "--help") {
      std::printf("usage: asu_telemetry_bench [--json FILE] [--hours H] [--with-plots]\n");
      return 0;
    } else {
      std::fprintf(stderr, "usage: asu_telemetry_bench [--json FILE] [--hours H] [--with-plots]\n");
      return 2;
    }
  }
  nlohmann::json j;
  std::printf("asu_telemetry_bench: per message (median of 2000, memq://)\n");
  j["messages"] = BenchMessages();

  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("asu_telemetry_bench_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string log_path = (dir / "long.lcmlog").string();
  SyntheticRunConfig run;
  run.duration_s = hours * 3600.0;
  auto t0 = Clock::now();
  if (asu::Status s = WriteSyntheticRun(run, log_path); !s.ok()) {
    std::fprintf(stderr, "asu_telemetry_bench: %s\n", s.message().c_str());
    return 1;
  }
  const double write_ms = Ms(t0, Clock::now());
  t0 = Clock::now();
  RunLog log;
  ReadLcmLog(log_path, &log);
  const auto t1 = Clock::now();
  const RunFigures figures = AnalyzeRun(log);
  const auto t2 = Clock::now();
  const std::string series = SeriesJson(log).dump();
  const auto t3 = Clock::now();
  const double mb = static_cast<double>(fs::file_size(log_path)) / 1e6;
  j["report"] = {{"log_hours", hours},
                 {"log_mb", mb},
                 {"log_events", log.events},
                 {"write_log_s", write_ms / 1e3},
                 {"read_s", Ms(t0, t1) / 1e3},
                 {"analyze_s", Ms(t1, t2) / 1e3},
                 {"series_json_s", Ms(t2, t3) / 1e3},
                 {"report_analysis_s", Ms(t0, t3) / 1e3},
                 {"distance_m", figures.distance_m}};
  std::printf(
      "asu_telemetry_bench: %.1f h log, %.1f MB, %llu events: read %.3f s, analyse %.3f s, "
      "series %.3f s\n",
      hours, mb, static_cast<unsigned long long>(log.events), Ms(t0, t1) / 1e3, Ms(t1, t2) / 1e3,
      Ms(t2, t3) / 1e3);
  if (with_plots) {
    ReportOptions o;
    o.log_path = log_path;
    o.out_dir = (dir / "report").string();
    ReportResult r;
    t0 = Clock::now();
    WriteReport(o, &r);
    const double s = Ms(t0, Clock::now()) / 1e3;
    j["report"]["full_report_s"] = s;
    j["report"]["plots"] = r.plots_written;
    std::printf("asu_telemetry_bench: whole asu_report with %d plots: %.2f s%s\n", r.plots_written,
                s, r.plot_error.empty() ? "" : (" (" + r.plot_error + ")").c_str());
  }
  fs::remove_all(dir);
  if (!json_path.empty()) {
    std::ofstream(json_path) << j.dump(1) << "\n";
    std::printf("asu_telemetry_bench: wrote %s\n", json_path.c_str());
  }
  return 0;
}
