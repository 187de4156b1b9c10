// The whole loop of the ROS nodes in one process, on the same cores, in simulated time: the ODE
// simulator renders RGB-D at camera_rate_hz; every frame is fused into the TSDF and inserted into
// the OctoMap; every map_period_s the planner gets the changed information cells and a new 2-D
// obstacle map (the occupancy node's 2 Hz); every semantic_period_s the semantic map re-labels
// the changed blocks (the semantic node's update timer) and the planner gets them; the planner
// steps at control_rate_hz and its command drives the robot and the camera. Deterministic: the
// same scene, configs and seeds give the same run, bit for bit (one thread).
#pragma once

#include <memory>
#include <unordered_set>
#include <vector>

#include "asu_core/status.h"
#include "asu_core/voxel_grid.h"
#include "asu_fusion/tsdf_integrator.h"
#include "asu_fusion/tsdf_volume.h"
#include "asu_occupancy/occupancy_map.h"
#include "asu_planner/exploration_planner.h"
#include "asu_semantic/semantic_map.h"
#include "asu_sim/simulator.h"

namespace asu::bench {

struct LoopConfig {
  sim::SimulatorConfig sim;
  fusion::TsdfConfig tsdf;
  occupancy::OccupancyConfig occupancy;
  planner::ExplorationConfig planner;
  // The semantic node's change gate by default (asu_semantic ~relabel_min_input_change).
  semantic::SemanticMapConfig semantic_map = semantic::NodeSemanticMapConfig();
  double physics_dt_s = 0.01;       // one loop iteration (the sim node's clock step)
  double map_period_s = 0.5;        // occupancy layers to the planner
  double semantic_period_s = 0.5;   // semantic updates (0 = no semantic map)
  double control_rate_hz = 10.0;    // planner steps
  Status validate() const;
};

struct LoopStepTimes {  // wall ms spent per stage since construction
  double render_ms = 0.0, fusion_ms = 0.0, occupancy_ms = 0.0, semantic_ms = 0.0, planner_ms = 0.0;
};

class ExplorationLoop {
 public:
  // model may be null (no semantics: the semantic term is zero).
  ExplorationLoop(sim::Scene scene, const LoopConfig& config,
                  std::shared_ptr<semantic::SemanticModel> model);

  // Advances one physics step (and whatever falls due in it). Errors are data errors of a stage
  // (reported once, the loop goes on); returns false when the planner has finished.
  bool step();
  // Steps until the planner finishes or the simulated time reaches until_s.
  void runUntil(double until_s);

  double timeS() const { return sim_.timeS(); }
  double distanceM() const { return distance_m_; }
  const sim::Simulator& simulator() const { return sim_; }
  const fusion::TsdfVolume& volume() const { return volume_; }
  const occupancy::OccupancyMap& occupancy() const { return occupancy_; }
  const semantic::SemanticMap* semanticMap() const { return semantic_.get(); }
  planner::ExplorationPlanner& planner() { return planner_; }
  const planner::ExplorationPlanner& planner() const { return planner_; }
  const LoopStepTimes& times() const { return times_; }
  std::size_t framesIntegrated() const { return frames_; }
  const std::vector<std::string>& errors() const { return errors_; }
  // Wall ms of each replanning (field update + NBV + A*) and their sum: the time a robot with
  // this computer waits for its plans (the paper's "time" counts it; the simulated clock does not).
  const std::vector<double>& replanMs() const { return replan_ms_; }
  double planningWaitMs() const { return planning_wait_ms_; }
  // Semantic blocks recomputed or removed since the last call (sorted, unique).
  std::vector<BlockIndex> takeUpdatedSemanticBlocks();
  // Pushes pending map changes to the planner now (for benchmarks that time the planner alone).
  void flushMapsToPlanner();

 private:
  void onFrame(const sim::CameraFrame& frame);
  void pushGeometry();
  void pushSemantics();
  void error(const std::string& what);

  LoopConfig config_;
  sim::Simulator sim_;
  fusion::TsdfVolume volume_;
  fusion::TsdfIntegrator integrator_;
  occupancy::OccupancyMap occupancy_;
  std::unique_ptr<semantic::SemanticMap> semantic_;
  planner::ExplorationPlanner planner_;
  std::vector<BlockIndex> changed_blocks_;  // TSDF blocks changed since the last semantic update
  double next_map_s_ = 0.0, next_semantic_s_ = 0.0, next_control_s_ = 0.0;
  double distance_m_ = 0.0;
  Pose2d last_pose_;
  std::size_t frames_ = 0;
  LoopStepTimes times_;
  std::vector<std::string> errors_;
  std::vector<double> replan_ms_;
  double planning_wait_ms_ = 0.0;
  // A set: bounded by the map's size whether or not anybody takes it.
  std::unordered_set<BlockIndex, IndexHash> updated_semantic_;
};

}  // namespace asu::bench
