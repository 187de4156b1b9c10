// One benchmark run: loads (or generates) the scene, places the robot in the open, computes the
// observable ground truth, runs the whole loop with the method's planner until done or the time
// limit, samples the metrics, and writes <out>/runs/<run id>.csv and .json (the .json last: a run
// with its .json present is complete and is not run again). ROS-free.
#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "asu_bench/bench_options.h"
#include "asu_bench/run_metrics.h"
#include "asu_semantic/semantic_model.h"
#include "asu_sim/scene.h"

namespace asu::bench {

struct RunResult {
  std::vector<MetricsRow> rows;  // the samples, the last at the end of the run
  nlohmann::json summary;        // the .json file's content
};

// progress(sim_time_s) is called at every sample.
using ProgressFn = std::function<void(double sim_time_s)>;

// Loads the run's scene as the sweep does (generated house or file) and places its start.
Status LoadRunScene(const RunSpec& run, const BenchOptions& options, sim::Scene* scene);

// Runs one run on a loaded scene (model may be null: no semantic map, nothing is labelled).
RunResult ExecuteRun(const RunSpec& run, const BenchOptions& options, sim::Scene scene,
                     std::shared_ptr<semantic::SemanticModel> model, const ProgressFn& progress);

// Loads the scene and the model, executes, writes the run's files.
Status RunAndWrite(const RunSpec& run, const BenchOptions& options, const ProgressFn& progress);

std::string RunsDir(const BenchOptions& options);                  // <out>/runs
std::string RunCsvPath(const BenchOptions& options, const RunSpec& run);
std::string RunJsonPath(const BenchOptions& options, const RunSpec& run);
// A complete run of the same options is on disk (resuming a sweep skips it).
bool RunComplete(const BenchOptions& options, const RunSpec& run);

}  // namespace asu::bench
