// Metrics along one benchmark run (one row of metrics.csv per sample): distance, time, coverage and
// labelling against the ground truth (asu_sim CoverageEvaluator), entropy, compute per stage.
// ROS-free. Columns whose values come from the wall clock (time_s, which adds the planning wait,
// and the *_ms compute columns) differ between executions; every other column is deterministic.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "asu_bench/exploration_loop.h"
#include "asu_sim/coverage_eval.h"

namespace asu::bench {

// What the loop reports at one moment (plain data: tests build it by hand).
struct LoopSnapshot {
  double sim_time_s = 0.0;
  double distance_m = 0.0;
  double planning_wait_ms = 0.0;  // wall ms of replanning so far
  double geometric_entropy_nats = 0.0;
  double semantic_entropy_nats = 0.0;
  double entropy_nats = 0.0;      // alpha * semantic + beta * geometric (the planner's weights)
  unsigned nbv_reached = 0;
  std::uint32_t collisions = 0;
  std::string planner_state;
  LoopStepTimes times;            // cumulative wall ms per stage
};

struct MetricsRow {
  int sample = 0;
  LoopSnapshot loop;
  sim::CoverageScore score;
  double timeS() const { return loop.sim_time_s + loop.planning_wait_ms / 1000.0; }
};

// Reads the loop (entropy from the planner's information grid, unweighted per kind and with the
// default weights for the total, the same for every method).
LoopSnapshot Snapshot(const ExplorationLoop& loop);

// Keeps the evaluator in step with the semantic map: call update() after loop steps, score() to
// sample. Only blocks the semantic map recomputed are re-read.
class LabelTracker {
 public:
  LabelTracker(const sim::GroundTruthGrid& gt, const sim::CoverageConfig& config);
  void update(const semantic::SemanticMap& map, const std::vector<BlockIndex>& updated);
  // One block's labels directly (what update() does per block; tests label by hand).
  Status setLabels(const BlockIndex& block, const sim::CoverageEvaluator::BlockLabels& labels) {
    return eval_.setBlock(block, labels);
  }
  sim::CoverageScore score() const { return eval_.score(); }
  const sim::CoverageEvaluator& evaluator() const { return eval_; }

 private:
  sim::CoverageEvaluator eval_;
};

std::string MetricsCsvHeader();
// One line (no newline). Numbers are written with enough digits to round-trip.
std::string MetricsCsvRow(const std::string& scene, const std::string& method, const MetricsRow& r);

}  // namespace asu::bench
