// The exploration benchmark's sweep: which scenes, which methods, which runs a shard executes, and
// the options every run of one sweep shares (the paper's Section 4 experiments). ROS-free.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "asu_core/status.h"
#include "asu_planner/exploration_planner.h"
#include "asu_semantic/semantic_map.h"

namespace asu::bench {

// Ours (combined entropy, field-guided path, pan camera) and the baselines, each changing one thing.
// kOursTour (ours_tour): ours with the planner's nbv_strategy tour (issue #21); only when named in
// --methods, not in AllMethods, so that the default sweep stays as it was.
enum class Method { kOurs, kOccupancyOnly, kSemanticOnly, kNearestFrontier, kDijkstra, kFixedForward,
                    kOursTour };
const std::vector<Method>& AllMethods();  // in report order (without the opt-in ours_tour)
const char* MethodName(Method m);         // ours, occupancy_only, ..., fixed_forward
bool MethodFromName(const std::string& name, Method* m);
// `ours` with the one change the method makes (objective, path mode or camera mode).
planner::ExplorationConfig PlannerConfigFor(Method m, const planner::ExplorationConfig& ours);

struct SceneSpec {
  std::string id;           // house_s<seed> or the file's stem
  bool generated = true;    // false: a scene file or Gazebo world
  std::uint32_t seed = 0;   // generated houses
  std::string path;         // files
};

struct RunSpec {
  SceneSpec scene;
  Method method = Method::kOurs;
  std::string id() const;  // <scene id>__<method>
};

struct BenchOptions {
  int scenes = 20;                    // generated houses, seeds seed .. seed + scenes - 1
  std::uint32_t seed = 1;
  double min_area_m2 = 100.0, max_area_m2 = 250.0;
  std::vector<std::string> scene_files;  // scene files (.yaml) and Gazebo worlds (.world)
  std::string default_world;          // added when the file exists ("" = none): the bookstore
  std::vector<Method> methods = AllMethods();
  double max_sim_time_s = 1800.0;     // a run ends when the planner is done or at this time
  double sample_period_s = 5.0;       // one metrics row per this much simulated time
  double camera_rate_hz = 10.0;       // see the README: a third of the sim node's 30 Hz
  double semantic_period_s = 1.0;     // the semantic node's update timer in the sweep
  // The semantic map's change gate, the node's default (semantic_map.h).
  double relabel_min_input_change = semantic::kNodeRelabelMinInputChange;
  double start_clearance_m = 1.0;     // the robot starts this far from obstacles (as the demo)
  std::string model_path;             // the semantic network (ONNX)
  std::string out_dir = "asu_bench_results";
  int jobs = 1;                       // runs in parallel (one process each)
  int shard_index = 1, shard_count = 1;  // --shard i/n: runs k with k mod n == i - 1
  bool plots = true;                  // run the report (tables and plots) at the end
  std::string command;                // the command line, for the report
  std::string repo_root;              // paths in run files are relative to it (PortablePath)
  std::string run_only;               // --run ID: this one run only (how --jobs starts its workers)
  Status validate() const;            // names the option
};

// Parses the command line (without the program name). On error, returns it naming the option.
Status ParseBenchArgs(const std::vector<std::string>& args, BenchOptions* options);
std::string BenchUsage();

// A path as the runs and the report write it: an absolute path under repo_root (or under its
// parent, where the shared worlds live) relative to repo_root, so that committed reports name no
// folder of the machine that made them; any other path as given.
std::string PortablePath(const std::string& path, const std::string& repo_root);
// The command line written into the runs and the report: "asu_bench" and the arguments, each
// through PortablePath, without a worker's "--run ID".
std::string PortableCommandLine(const std::vector<std::string>& args, const std::string& repo_root);

std::vector<SceneSpec> SceneSet(const BenchOptions& options);    // generated first, then files
std::vector<RunSpec> AllRuns(const BenchOptions& options);       // scene-major, method order
std::vector<RunSpec> ShardRuns(const BenchOptions& options);     // this shard's share of AllRuns
// What every run of one sweep must share (written to each run file; the report checks it; a
// complete run with the same options is not run again).
nlohmann::json OptionsJson(const BenchOptions& options);

}  // namespace asu::bench
