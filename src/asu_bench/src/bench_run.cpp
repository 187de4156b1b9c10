#include "asu_bench/bench_run.h"

#include <filesystem>
#include <fstream>

#include "asu_core/timing.h"
#include "asu_sim/ground_truth.h"
#include "asu_sim/navigability.h"
#include "asu_sim/observable_surface.h"
#include "asu_sim/scene_source.h"

namespace asu::bench {

namespace fs = std::filesystem;

namespace {

// Writes next to the target and renames: a reader never sees half a file.
Status WriteAtomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return Status::Error("cannot write " + tmp);
    out << content;
    if (!out.flush()) return Status::Error("cannot write " + tmp);
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) return Status::Error("cannot rename " + tmp + ": " + ec.message());
  return Status::Ok();
}

LoopConfig LoopConfigFor(const RunSpec& run, const BenchOptions& o) {
  LoopConfig c;
  c.sim.camera_rate_hz = o.camera_rate_hz;
  c.sim.render.noise.seed = run.scene.generated ? run.scene.seed : o.seed;
  c.semantic_period_s = o.semantic_period_s;
  c.semantic_map.relabel_min_input_change = o.relabel_min_input_change;
  c.planner = PlannerConfigFor(run.method, planner::ExplorationConfig());
  return c;
}

nlohmann::json RowJson(const MetricsRow& r) {
  const sim::CoverageScore& s = r.score;
  return {{"sim_time_s", r.loop.sim_time_s},
          {"time_s", r.timeS()},
          {"distance_m", r.loop.distance_m},
          {"observed_voxels", s.observed_voxels},
          {"correct_voxels", s.correct_voxels},
          {"labelled_voxels", s.labelled_voxels},
          {"gt_voxels", s.gt_voxels},
          {"voxel_accuracy", s.accuracy()},
          {"objects_identified", s.objects_identified},
          {"objects_total", s.objects_total},
          {"entropy_nats", r.loop.entropy_nats},
          {"nbv_reached", r.loop.nbv_reached},
          {"collisions", r.loop.collisions}};
}

}  // namespace

Status LoadRunScene(const RunSpec& run, const BenchOptions& o, sim::Scene* scene) {
  sim::SceneRequest request;
  if (run.scene.generated) {
    request.seed = run.scene.seed;
    request.house.min_floor_area_m2 = o.min_area_m2;
    request.house.max_floor_area_m2 = o.max_area_m2;
  } else {
    request.path = run.scene.path;
  }
  std::vector<std::string> report;
  if (Status s = sim::LoadSceneFromRequest(request, scene, &report); !s.ok()) {
    return Status::Error(run.scene.id + ": " + s.message());
  }
  if (o.start_clearance_m > 0.0) {
    const sim::RobotConfig robot;
    if (Status s = sim::PlaceStartInTheOpen(o.start_clearance_m, robot.body_radius_m,
                                            robot.camera_height_m, scene);
        !s.ok()) {
      return Status::Error(run.scene.id + ": --start-clearance: " + s.message());
    }
  }
  return Status::Ok();
}

RunResult ExecuteRun(const RunSpec& run, const BenchOptions& o, sim::Scene scene,
                     std::shared_ptr<semantic::SemanticModel> model, const ProgressFn& progress) {
  Stopwatch wall;
  const LoopConfig config = LoopConfigFor(run, o);
  // Scored against the surface the camera can see from some reachable pose, as the referee does.
  sim::ObservableStats observable;
  const sim::GroundTruthGrid gt =
      sim::ObservableGroundTruth(scene, sim::ComputeGroundTruth(scene), config.sim.robot,
                                 config.sim.render, sim::ObservableConfig(), &observable);
  const std::string scene_name = scene.name;
  const double floor_area_m2 = scene.floor_area_m2;
  LabelTracker labels(gt, sim::CoverageConfig());
  ExplorationLoop loop(std::move(scene), config, std::move(model));

  RunResult result;
  auto sample = [&]() {
    if (const semantic::SemanticMap* map = loop.semanticMap()) {
      labels.update(*map, loop.takeUpdatedSemanticBlocks());
    }
    MetricsRow row;
    row.sample = static_cast<int>(result.rows.size());
    row.loop = Snapshot(loop);
    row.score = labels.score();
    result.rows.push_back(row);
    if (progress) progress(row.loop.sim_time_s);
  };
  sample();
  double next_sample_s = o.sample_period_s;
  while (loop.timeS() < o.max_sim_time_s && loop.step()) {
    if (loop.timeS() + 1e-9 >= next_sample_s) {
      sample();
      next_sample_s += o.sample_period_s;
    }
  }
  if (result.rows.back().loop.sim_time_s != loop.timeS()) sample();

  const planner::PlannerStatusReport& st = loop.planner().status();
  std::string end_state = loop.planner().finished() ? planner::PlannerStateName(st.state)
                                                    : std::string("time_limit");
  const planner::ExplorationConfig& pc = loop.planner().config();
  const LoopStepTimes& t = loop.times();
  nlohmann::json j;
  j["run_id"] = run.id();
  j["scene"] = run.scene.id;
  j["scene_kind"] = run.scene.generated ? "generated" : "file";
  j["scene_name"] = scene_name;
  j["scene_seed"] = run.scene.seed;
  j["scene_path"] = PortablePath(run.scene.path, o.repo_root);
  j["floor_area_m2"] = floor_area_m2;
  j["objects_total"] = result.rows.back().score.objects_total;
  j["gt_voxels"] = gt.voxels.size();
  j["unobservable_gt_voxels"] = observable.unobservable;
  j["method"] = MethodName(run.method);
  j["objective"] = planner::ObjectiveName(pc.objective);
  j["path_mode"] = planner::PathModeName(pc.lattice.path_mode);
  j["camera_mode"] = planner::CameraModeName(pc.lattice.camera_mode);
  j["end"] = {{"state", end_state}, {"reason", st.reason}, {"sim_time_s", loop.timeS()}};
  j["final"] = RowJson(result.rows.back());
  j["replan_ms"] = loop.replanMs();
  j["frames"] = loop.framesIntegrated();
  j["stage_ms"] = {{"render", t.render_ms}, {"fusion", t.fusion_ms}, {"occupancy", t.occupancy_ms},
                   {"semantic", t.semantic_ms}, {"planner", t.planner_ms}};
  j["errors"] = loop.errors();
  j["wall_s"] = wall.elapsedMs() / 1000.0;
  j["options"] = OptionsJson(o);
  j["command"] = o.command;
  nlohmann::json expected = nlohmann::json::array();
  for (const RunSpec& r : AllRuns(o)) expected.push_back(r.id());
  j["expected_runs"] = expected;
  result.summary = j;
  return result;
}

std::string RunsDir(const BenchOptions& o) { return (fs::path(o.out_dir) / "runs").string(); }
std::string RunCsvPath(const BenchOptions& o, const RunSpec& run) {
  return (fs::path(RunsDir(o)) / (run.id() + ".csv")).string();
}
std::string RunJsonPath(const BenchOptions& o, const RunSpec& run) {
  return (fs::path(RunsDir(o)) / (run.id() + ".json")).string();
}

bool RunComplete(const BenchOptions& o, const RunSpec& run) {
  std::ifstream in(RunJsonPath(o, run));
  if (!in || !fs::is_regular_file(RunCsvPath(o, run))) return false;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    return j.at("options") == OptionsJson(o);
  } catch (const std::exception&) {
    return false;  // a damaged file: run it again
  }
}

Status RunAndWrite(const RunSpec& run, const BenchOptions& o, const ProgressFn& progress) {
  sim::Scene scene;
  if (Status s = LoadRunScene(run, o, &scene); !s.ok()) return s;
  semantic::SemanticModelConfig mc;
  mc.path = o.model_path;
  mc.num_threads = 1;  // one core per run: --jobs spreads runs over the cores
  std::unique_ptr<semantic::SemanticModel> model;
  if (Status s = semantic::SemanticModel::Load(mc, &model); !s.ok()) {
    return Status::Error("--model: " + s.message());
  }
  const RunResult result = ExecuteRun(run, o, std::move(scene), std::move(model), progress);
  std::error_code ec;
  fs::create_directories(RunsDir(o), ec);
  if (ec) return Status::Error("cannot create " + RunsDir(o) + ": " + ec.message());
  std::string csv = MetricsCsvHeader() + "\n";
  for (const MetricsRow& r : result.rows) {
    csv += MetricsCsvRow(run.scene.id, MethodName(run.method), r) + "\n";
  }
  if (Status s = WriteAtomically(RunCsvPath(o, run), csv); !s.ok()) return s;
  return WriteAtomically(RunJsonPath(o, run), result.summary.dump(1) + "\n");
}

}  // namespace asu::bench
