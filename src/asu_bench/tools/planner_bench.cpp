// asu_planner_bench: the cost of one replanning (view scoring field update + NBV + A*) on seeded
// generated houses, with maps from a recorded point of an exploration: the whole loop
// (asu_bench/exploration_loop.h: ODE simulator, TSDF, OctoMap, the shipped semantic network, the
// planner) runs for --warmup sim seconds, then every --interval sim seconds one replanning is
// forced and timed (its field update covers every change since the previous one). Also times a
// full recompute of the field at each point (the peer of the incremental update).
//   asu_planner_bench [--seeds 1,2,3] [--area M2] [--warmup S] [--interval S] [--replans N]
//                     [--model FILE.onnx] [--json FILE]
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "asu_bench/exploration_loop.h"
#include "asu_core/timing.h"
#include "asu_semantic/semantic_model.h"
#include "asu_sim/scene_source.h"

namespace {

using namespace asu;

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
}

int Usage(std::ostream& out = std::cerr) {
  out << "usage: asu_planner_bench [--seeds 1,2,3] [--area M2] [--warmup S] [--interval S]"
               " [--replans N] [--model FILE.onnx] [--json FILE]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::uint32_t> seeds = {1, 2, 3};
  double area_m2 = 150.0, warmup_s = 60.0, interval_s = 5.0;
  int replans = 20;
  std::string model_path = ASU_BENCH_DEFAULT_MODEL, json_path;
  for (int i = 1; i < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "-h" || k == "--help") return Usage(std::cout), 0;
    if (i + 1 >= argc) return Usage();
    const std::string v = argv[i + 1];
    try {
      if (k == "--seeds") {
        seeds.clear();
        std::stringstream ss(v);
        std::string item;
        while (std::getline(ss, item, ',')) seeds.push_back(static_cast<std::uint32_t>(std::stoul(item)));
      } else if (k == "--area") area_m2 = std::stod(v);
      else if (k == "--warmup") warmup_s = std::stod(v);
      else if (k == "--interval") interval_s = std::stod(v);
      else if (k == "--replans") replans = std::stoi(v);
      else if (k == "--model") model_path = v;
      else if (k == "--json") json_path = v;
      else return Usage();
    } catch (const std::exception&) {
      std::cerr << "asu_planner_bench: bad value '" << v << "' for " << k << "\n";
      return 2;
    }
  }
  if (seeds.empty() || replans < 1 || !(interval_s > 0.0) || !(warmup_s >= 0.0)) return Usage();
  semantic::SemanticModelConfig model_config;
  model_config.path = model_path;
  model_config.num_threads = 1;
  std::unique_ptr<semantic::SemanticModel> loaded;
  if (Status s = semantic::SemanticModel::Load(model_config, &loaded); !s.ok()) {
    std::cerr << "asu_planner_bench: " << s.message() << "\n";
    return 1;
  }
  std::shared_ptr<semantic::SemanticModel> model(std::move(loaded));

  std::vector<double> total_ms, vsf_ms, nbv_ms, astar_ms, full_ms, rescored;
  nlohmann::json per_scene = nlohmann::json::array();
  for (std::uint32_t seed : seeds) {
    sim::SceneRequest request;
    request.seed = seed;
    request.house.target_floor_area_m2 = area_m2;
    sim::Scene scene;
    std::vector<std::string> report;
    if (Status s = sim::LoadSceneFromRequest(request, &scene, &report); !s.ok()) {
      std::cerr << "seed " << seed << ": " << s.message() << "\n";
      return 1;
    }
    const double floor_m2 = scene.floor_area_m2;
    bench::LoopConfig config;
    config.sim.render.noise.seed = seed;
    // Replanning only when forced (or when the target is reached): each timed field update
    // covers all the observations since the previous replanning.
    config.planner.replan_check_period_s = 1e6;
    config.planner.max_plan_age_s = 1e6;
    bench::ExplorationLoop loop(std::move(scene), config, model);
    Stopwatch wall;
    loop.runUntil(warmup_s);
    std::vector<double> scene_total;
    for (int r = 0; r < replans && !loop.planner().finished(); ++r) {
      loop.runUntil(loop.timeS() + interval_s);
      if (loop.planner().finished()) break;
      loop.flushMapsToPlanner();
      const Pose2d pose = loop.simulator().robot().pose();
      const double pan = loop.simulator().robot().panRad();
      loop.planner().replanNow(pose, pan, loop.timeS());
      const planner::StageTimes& t = loop.planner().status().stages;
      total_ms.push_back(t.totalMs());
      scene_total.push_back(t.totalMs());
      vsf_ms.push_back(t.vsf_ms);
      nbv_ms.push_back(t.nbv_ms);
      astar_ms.push_back(t.astar_ms);
      rescored.push_back(static_cast<double>(loop.planner().status().vsf.positions_rescored));
      // The peer: the whole field recomputed from scratch at the same point.
      planner::ViewScoringField fresh(config.planner.vsf);
      Stopwatch fw;
      fresh.recomputeAll(loop.planner().info(), loop.planner().safety());
      full_ms.push_back(fw.elapsedMs());
    }
    const auto& st = loop.planner().status();
    std::printf("seed %u (%.0f m2): %zu replans timed, median %.1f ms; sim %.0f s in %.0f s wall, "
                "%zu frames, %.1f m, %u NBVs, planner %s%s%s\n",
                seed, floor_m2, scene_total.size(), Median(scene_total), loop.timeS(),
                wall.elapsedMs() / 1000.0, loop.framesIntegrated(), loop.distanceM(),
                st.nbv_targets, planner::PlannerStateName(st.state), st.reason.empty() ? "" : ": ",
                st.reason.c_str());
    per_scene.push_back({{"seed", seed}, {"floor_area_m2", floor_m2},
                         {"replans", scene_total.size()}, {"nbv_ms_median", Median(scene_total)},
                         {"vsf_positions", st.vsf.positions_total},
                         {"distance_m", loop.distanceM()}, {"sim_time_s", loop.timeS()}});
  }
  nlohmann::json out = {
      {"nbv_ms_median", Median(total_ms)},
      {"nbv_ms_p95", Percentile(total_ms, 0.95)},
      {"vsf_update_ms_median", Median(vsf_ms)},
      {"nbv_select_ms_median", Median(nbv_ms)},
      {"astar_ms_median", Median(astar_ms)},
      {"astar_ms_p95", Percentile(astar_ms, 0.95)},
      {"vsf_full_recompute_ms_median", Median(full_ms)},
      {"vsf_positions_rescored_median", Median(rescored)},
      {"replans", total_ms.size()},
      {"area_m2", area_m2},
      {"warmup_s", warmup_s},
      {"interval_s", interval_s},
      {"scenes", per_scene}};
  std::printf("one replanning (field update + NBV + A*): median %.1f ms (p95 %.1f); field update "
              "%.1f ms (full recompute %.1f ms), NBV %.1f ms, A* %.1f ms (p95 %.1f)\n",
              Median(total_ms), Percentile(total_ms, 0.95), Median(vsf_ms), Median(full_ms),
              Median(nbv_ms), Median(astar_ms), Percentile(astar_ms, 0.95));
  if (!json_path.empty()) {
    std::ofstream f(json_path);
    f << out.dump(2) << "\n";
    if (!f) {
      std::cerr << "asu_planner_bench: cannot write " << json_path << "\n";
      return 1;
    }
  }
  return 0;
}
