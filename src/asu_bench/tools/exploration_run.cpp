// asu_exploration_run: one exploration of one scene by the whole loop in one process (no ROS),
// with progress lines and the final score against the ground truth.
//   asu_exploration_run [--seed N] [--scene FILE] [--rooms N] [--min-area M2] [--max-area M2]
//                       [--area M2] [--max-sim-time S] [--objective NAME] [--path NAME]
//                       [--camera NAME] [--no-semantic] [--start-clearance M] [--json FILE]
//                       [--camera-rate HZ] [--semantic-period S] [--nbv-log]
// --nbv-log: a line per new target (where from, its gain = V + I, score, travel distance, the
// best gain any reachable view had and the run's peak of it) and,
// when the next one is chosen, what the field says of the previous view now (how much of the
// gain the robot really collected).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "asu_bench/exploration_loop.h"
#include "asu_bench/run_metrics.h"
#include "asu_core/timing.h"
#include "asu_semantic/semantic_model.h"
#include "asu_sim/ground_truth.h"
#include "asu_sim/navigability.h"
#include "asu_sim/observable_surface.h"
#include "asu_sim/scene_source.h"

namespace {

using namespace asu;

sim::CoverageScore Score(const bench::ExplorationLoop& loop, const sim::GroundTruthGrid& gt) {
  bench::LabelTracker labels(gt, sim::CoverageConfig());
  if (const semantic::SemanticMap* map = loop.semanticMap()) labels.update(*map, map->blockIndices());
  return labels.score();
}

// --nbv-log: one line per new target, and what the field says of the previous one when the next
// is chosen.
class NbvLog {
 public:
  void update(const bench::ExplorationLoop& loop) {
    const planner::ExplorationPlanner& planner = loop.planner();
    if (planner.status().nbv_targets == targets_seen_) return;
    targets_seen_ = planner.status().nbv_targets;
    const planner::ViewScoringField& field = planner.field();
    if (last_) {
      std::printf("  left   gain %.1f -> %.1f  V %.0f -> %.0f  after %.1f m %.1f s\n", last_->gain,
                  field.gain(last_->position, last_->bin), last_frontier_,
                  field.frontierVisibility(last_->position, last_->bin),
                  loop.distanceM() - last_distance_m_, loop.timeS() - last_time_s_);
    }
    last_ = planner.target();
    if (last_) {
      const Pose2d p = loop.simulator().robot().pose();
      last_frontier_ = field.frontierVisibility(last_->position, last_->bin);
      last_distance_m_ = loop.distanceM();
      last_time_s_ = loop.timeS();
      const double frontier_gain = planner.config().vsf.frontier_weight * last_frontier_;
      std::printf("t=%6.1f %6.1f m  nbv %u at (%.1f, %.1f) az %4.0f deg from (%.1f, %.1f): "
                  "gain %.1f (V %.0f, I %.1f) score %.1f travel %.1f m; best reachable gain "
                  "%.1f, peak %.1f\n",
                  loop.timeS(), loop.distanceM(), targets_seen_, last_->x_m, last_->y_m,
                  last_->azimuth_rad * 180.0 / M_PI, p.x_m, p.y_m, last_->gain, last_frontier_,
                  last_->gain - frontier_gain, last_->score,
                  planner.travel().distanceM(last_->x_m, last_->y_m),
                  planner.status().max_view_gain_nats, planner.status().peak_view_gain_nats);
    }
    std::fflush(stdout);
  }

 private:
  std::uint32_t targets_seen_ = 0;
  std::optional<planner::ViewCandidate> last_;
  double last_frontier_ = 0.0, last_distance_m_ = 0.0, last_time_s_ = 0.0;
};

int Usage(std::ostream& out = std::cerr) {
  out << "usage: asu_exploration_run [--seed N] [--scene FILE] [--rooms N] [--min-area M2]"
               " [--max-area M2] [--area M2] [--max-sim-time S] [--objective NAME] [--path NAME]"
               " [--camera NAME] [--no-semantic] [--start-clearance M] [--json FILE]"
               " [--camera-rate HZ] [--semantic-period S] [--nbv-log]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  sim::SceneRequest request;
  double max_sim_time_s = 900.0;
  double start_clearance_m = 1.0;  // as scripts/demo.sh places the robot
  bool use_semantic = true;
  std::optional<NbvLog> nbv_log;
  std::string json_path;
  bench::LoopConfig config;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "-h" || k == "--help") return Usage(std::cout), 0;
    if (k == "--nbv-log") {
      nbv_log.emplace();
      continue;
    }
    if (k == "--no-semantic") {
      use_semantic = false;
      continue;
    }
    if (i + 1 >= argc) return Usage();
    const std::string v = argv[++i];
    try {
      if (k == "--seed") request.seed = static_cast<std::uint32_t>(std::stoul(v));
      else if (k == "--scene") request.path = v;
      else if (k == "--rooms") request.house.min_rooms = request.house.max_rooms = std::stoi(v);
      else if (k == "--min-area") request.house.min_floor_area_m2 = std::stod(v);
      else if (k == "--max-area") request.house.max_floor_area_m2 = std::stod(v);
      else if (k == "--area") request.house.target_floor_area_m2 = std::stod(v);
      else if (k == "--max-sim-time") max_sim_time_s = std::stod(v);
      else if (k == "--start-clearance") start_clearance_m = std::stod(v);
      else if (k == "--json") json_path = v;
      else if (k == "--camera-rate") config.sim.camera_rate_hz = std::stod(v);
      else if (k == "--semantic-period") config.semantic_period_s = std::stod(v);
      else if (k == "--objective") {
        if (!planner::ObjectiveFromName(v, &config.planner.objective)) return Usage();
      } else if (k == "--path") {
        if (!planner::PathModeFromName(v, &config.planner.lattice.path_mode)) return Usage();
      } else if (k == "--camera") {
        if (!planner::CameraModeFromName(v, &config.planner.lattice.camera_mode)) return Usage();
      } else {
        return Usage();
      }
    } catch (const std::exception&) {
      return Usage();
    }
  }
  config.sim.render.noise.seed = request.seed;
  if (Status s = config.validate(); !s.ok()) {
    std::cerr << s.message() << "\n";
    return 2;
  }
  sim::Scene scene;
  std::vector<std::string> report;
  if (Status s = sim::LoadSceneFromRequest(request, &scene, &report); !s.ok()) {
    std::cerr << s.message() << "\n";
    return 1;
  }
  if (start_clearance_m > 0.0) {
    if (Status s = sim::PlaceStartInTheOpen(start_clearance_m, config.sim.robot.body_radius_m,
                                            config.sim.robot.camera_height_m, &scene);
        !s.ok()) {
      std::cerr << "--start-clearance: " << s.message() << "\n";
      return 1;
    }
  }
  // Scored against the observable surface, as the referee does (asu_sim/observable_surface.h).
  sim::ObservableStats observable;
  const sim::GroundTruthGrid gt =
      sim::ObservableGroundTruth(scene, sim::ComputeGroundTruth(scene), config.sim.robot,
                                 config.sim.render, sim::ObservableConfig(), &observable);
  std::printf("scene %s: %.1f m2, %zu objects, %zu observable ground-truth voxels (%zu not)\n",
              scene.name.c_str(), scene.floor_area_m2, scene.objects.size(), gt.voxels.size(),
              observable.unobservable);
  std::shared_ptr<semantic::SemanticModel> model;
  if (use_semantic) {
    semantic::SemanticModelConfig mc;
    mc.path = ASU_BENCH_DEFAULT_MODEL;
    mc.num_threads = 1;
    std::unique_ptr<semantic::SemanticModel> m;
    if (Status s = semantic::SemanticModel::Load(mc, &m); !s.ok()) {
      std::cerr << s.message() << "\n";
      return 1;
    }
    model = std::move(m);
  }
  bench::ExplorationLoop loop(std::move(scene), config, model);
  Stopwatch wall;
  double next_print = 0.0;
  std::uint32_t collisions_seen = 0;
  while (loop.timeS() < max_sim_time_s && loop.step()) {
    if (loop.simulator().robot().totalCollisions() != collisions_seen) {
      collisions_seen = loop.simulator().robot().totalCollisions();
      const Pose2d p = loop.simulator().robot().pose();
      std::printf("t=%6.1f s  collision %u at (%.2f, %.2f) yaw %.2f, state %s\n", loop.timeS(),
                  collisions_seen, p.x_m, p.y_m, p.yaw_rad,
                  planner::PlannerStateName(loop.planner().state()));
    }
    if (nbv_log) nbv_log->update(loop);
    if (loop.timeS() >= next_print) {
      const auto& st = loop.planner().status();
      const auto& target = loop.planner().target();
      std::printf("t=%6.1f s  %-12s info %9.1f  known %9.0f  nbv %u/%u  gain %.1f score %.1f  "
                  "%.1f m  (wall %.0f s)\n",
                  loop.timeS(), planner::PlannerStateName(st.state), st.total_information_nats,
                  st.known_voxels, st.nbv_reached, st.nbv_targets, target ? target->gain : 0.0,
                  target ? target->score : 0.0, loop.distanceM(), wall.elapsedMs() / 1000.0);
      std::fflush(stdout);
      next_print += 20.0;
    }
  }
  const auto& st = loop.planner().status();
  const sim::CoverageScore score = Score(loop, gt);
  const std::uint32_t collisions = loop.simulator().robot().totalCollisions();
  std::printf("end t=%.1f s: planner %s (%s); %.1f m; observed %.3f correct %.3f accuracy %.3f; "
              "objects %u/%u; collisions %u; wall %.0f s\n",
              loop.timeS(), planner::PlannerStateName(st.state), st.reason.c_str(), loop.distanceM(),
              score.observedFraction(), score.correctFraction(), score.accuracy(),
              score.objects_identified, score.objects_total, collisions, wall.elapsedMs() / 1000.0);
  const bench::LoopStepTimes& tm = loop.times();
  std::printf("wall ms: render+physics %.0f fusion %.0f occupancy %.0f semantic %.0f planner %.0f"
              " (%zu frames)\n", tm.render_ms, tm.fusion_ms, tm.occupancy_ms, tm.semantic_ms,
              tm.planner_ms, loop.framesIntegrated());
  for (const std::string& e : loop.errors()) std::printf("error: %s\n", e.c_str());
  if (!json_path.empty()) {
    nlohmann::json j = {{"sim_time_s", loop.timeS()}, {"state", planner::PlannerStateName(st.state)},
                        {"reason", st.reason}, {"distance_m", loop.distanceM()},
                        {"observed_fraction", score.observedFraction()},
                        {"correct_fraction", score.correctFraction()},
                        {"voxel_accuracy", score.accuracy()}, {"collisions", collisions},
                        {"nbv_targets", st.nbv_targets}, {"nbv_reached", st.nbv_reached}};
    std::ofstream(json_path) << j.dump(2) << "\n";
  }
  return 0;
}
