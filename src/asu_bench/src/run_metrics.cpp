#include "asu_bench/run_metrics.h"

#include <cstdio>

namespace asu::bench {

namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string Ms(double v) {  // wall-clock columns: microsecond resolution is plenty
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f", v);
  return buf;
}

}  // namespace

LoopSnapshot Snapshot(const ExplorationLoop& loop) {
  LoopSnapshot s;
  s.sim_time_s = loop.timeS();
  s.distance_m = loop.distanceM();
  s.planning_wait_ms = loop.planningWaitMs();
  const planner::InfoGrid& info = loop.planner().info();
  planner::InfoWeights geometric, semantic;
  geometric.alpha = 0.0;
  geometric.beta = 1.0;
  semantic.alpha = 1.0;
  semantic.beta = 0.0;
  s.geometric_entropy_nats = info.totalKnownInformation(geometric);
  s.semantic_entropy_nats = info.totalKnownInformation(semantic);
  const planner::InfoWeights paper;  // alpha 1.0, beta 0.3
  s.entropy_nats = paper.alpha * s.semantic_entropy_nats + paper.beta * s.geometric_entropy_nats;
  s.nbv_reached = loop.planner().status().nbv_reached;
  s.collisions = loop.simulator().robot().totalCollisions();
  s.planner_state = planner::PlannerStateName(loop.planner().state());
  s.times = loop.times();
  return s;
}

LabelTracker::LabelTracker(const sim::GroundTruthGrid& gt, const sim::CoverageConfig& config)
    : eval_(gt, config) {}

void LabelTracker::update(const semantic::SemanticMap& map, const std::vector<BlockIndex>& updated) {
  sim::CoverageEvaluator::BlockLabels labels;
  for (const BlockIndex& b : updated) {
    const semantic::SemanticBlock* block = map.findBlock(b);
    if (!block) {
      eval_.removeBlock(b);
      continue;
    }
    labels.clear();
    for (std::size_t i = 0; i < block->numVoxels(); ++i) {
      labels.emplace_back(block->voxels[i], block->label[i]);
    }
    (void)eval_.setBlock(b, labels);  // the semantic map's own blocks are always well-formed
  }
}

std::string MetricsCsvHeader() {
  return "scene,method,sample,sim_time_s,time_s,distance_m,observed_voxels,correct_voxels,"
         "labelled_voxels,gt_voxels,voxel_accuracy,objects_identified,objects_total,entropy_nats,"
         "geometric_entropy_nats,semantic_entropy_nats,nbv_reached,collisions,planner_state,"
         "render_ms,fusion_ms,occupancy_ms,semantic_ms,planner_ms,planning_wait_ms";
}

std::string MetricsCsvRow(const std::string& scene, const std::string& method, const MetricsRow& r) {
  const LoopSnapshot& l = r.loop;
  const sim::CoverageScore& s = r.score;
  char t[32];
  std::snprintf(t, sizeof(t), "%.6f", r.timeS());  // the planning wait is wall-clock (ms resolution)
  std::string row = scene + "," + method + "," + std::to_string(r.sample) + "," +
                    Num(l.sim_time_s) + "," + t;
  row += "," + Num(l.distance_m) + "," + std::to_string(s.observed_voxels) + "," +
         std::to_string(s.correct_voxels) + "," + std::to_string(s.labelled_voxels) + "," +
         std::to_string(s.gt_voxels) + "," + Num(s.accuracy()) + "," +
         std::to_string(s.objects_identified) + "," + std::to_string(s.objects_total) + "," +
         Num(l.entropy_nats) + "," + Num(l.geometric_entropy_nats) + "," +
         Num(l.semantic_entropy_nats) + "," + std::to_string(l.nbv_reached) + "," +
         std::to_string(l.collisions) + "," + l.planner_state + "," + Ms(l.times.render_ms) + "," +
         Ms(l.times.fusion_ms) + "," + Ms(l.times.occupancy_ms) + "," + Ms(l.times.semantic_ms) +
         "," + Ms(l.times.planner_ms) + "," + Ms(l.planning_wait_ms);
  return row;
}

}  // namespace asu::bench
