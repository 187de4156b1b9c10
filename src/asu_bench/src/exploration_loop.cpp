#include "asu_bench/exploration_loop.h"

#include <algorithm>
#include <cmath>

#include "asu_core/timing.h"
#include "asu_occupancy/depth_frame.h"
#include "asu_planner/semantic_info.h"

namespace asu::bench {

Status LoopConfig::validate() const {
  if (Status s = sim.validate(); !s.ok()) return s;
  if (Status s = tsdf.validate(); !s.ok()) return s;
  if (Status s = occupancy.validate(); !s.ok()) return s;
  if (Status s = planner.validate(); !s.ok()) return s;
  if (Status s = semantic_map.validate(); !s.ok()) {
    return Status::Error("LoopConfig.semantic_map." + s.message());
  }
  if (!(physics_dt_s >= sim.robot.physics_step_s && physics_dt_s <= 0.1)) {
    return Status::Error("LoopConfig.physics_dt_s must be in [physics_step_s, 0.1]");
  }
  if (!(map_period_s > 0.0)) return Status::Error("LoopConfig.map_period_s must be > 0");
  if (!(semantic_period_s >= 0.0)) return Status::Error("LoopConfig.semantic_period_s must be >= 0");
  if (!(control_rate_hz > 0.0)) return Status::Error("LoopConfig.control_rate_hz must be > 0");
  return Status::Ok();
}

ExplorationLoop::ExplorationLoop(sim::Scene scene, const LoopConfig& config,
                                 std::shared_ptr<semantic::SemanticModel> model)
    : config_(config),
      sim_(std::move(scene), config.sim),
      volume_(config.tsdf),
      occupancy_(config.occupancy),
      planner_(config.planner) {
  if (model && config.semantic_period_s > 0.0) {
    semantic_ = std::make_unique<semantic::SemanticMap>(std::move(model),
                                                        config.semantic_map);
  }
  last_pose_ = sim_.robot().pose();
  next_map_s_ = next_semantic_s_ = next_control_s_ = sim_.timeS();
}

void ExplorationLoop::error(const std::string& what) {
  if (errors_.size() < 100) errors_.push_back(what);
}

void ExplorationLoop::onFrame(const sim::CameraFrame& frame) {
  ++frames_;
  const DepthImageView depth{frame.images.width_px, frame.images.height_px,
                             frame.images.depth_m.data()};
  const fusion::ColorImageView color{frame.images.width_px, frame.images.height_px,
                                     frame.images.rgb.data()};
  fusion::IntegrationResult result;
  Stopwatch w;
  if (Status s = integrator_.integrate(depth, &color, config_.sim.render.camera,
                                       frame.T_map_optical, &volume_, &result);
      s.ok()) {
    changed_blocks_.insert(changed_blocks_.end(), result.changed_blocks.begin(),
                           result.changed_blocks.end());
  }
  times_.fusion_ms += w.elapsedMs();
  w.restart();
  const occupancy::DepthFrame occ_frame{config_.sim.render.camera, depth};
  // A frame without a usable pixel (the camera at a wall) is valid data, not an error.
  (void)occupancy_.insertFrame(occ_frame, frame.T_map_optical);
  times_.occupancy_ms += w.elapsedMs();
}

void ExplorationLoop::pushGeometry() {
  Stopwatch w;
  const occupancy::CoarseInfoLayer& layer = occupancy_.infoLayer();
  for (const Eigen::Vector3i& c : occupancy_.takeChangedInfoCells()) {
    const occupancy::CoarseInfoLayer::Cell* cell = layer.find(c);
    if (cell) {
      planner_.setGeometryCell(c, cell->known, cell->occupied, cell->frontier,
                               cell->geometry_info_nats);
    } else {
      planner_.setGeometryCell(c, 0, 0, 0, 0.f);
    }
  }
  planner_.setObstacleGrid(occupancy_.obstacleGrid(), sim_.timeS());
  times_.planner_ms += w.elapsedMs();
}

void ExplorationLoop::pushSemantics() {
  if (!semantic_) return;
  Stopwatch w;
  std::sort(changed_blocks_.begin(), changed_blocks_.end(), fusion::BlockIndexLess());
  changed_blocks_.erase(std::unique(changed_blocks_.begin(), changed_blocks_.end()),
                        changed_blocks_.end());
  semantic_->markChanged(volume_, changed_blocks_);
  changed_blocks_.clear();
  semantic::SemanticUpdateStats stats;
  std::vector<BlockIndex> updated;
  if (Status s = semantic_->update(volume_, &stats, &updated); !s.ok()) {
    error("semantic update: " + s.message());
    return;
  }
  times_.semantic_ms += w.elapsedMs();
  w.restart();
  updated_semantic_.insert(updated.begin(), updated.end());
  for (const BlockIndex& b : updated) {
    const semantic::SemanticBlock* block = semantic_->findBlock(b);
    if (!block) {
      planner_.removeSemanticBlock(b);
      continue;
    }
    planner::SemanticBlockView view;
    view.index = block->index;
    view.block_size_voxels = kDefaultBlockSizeVoxels;
    view.num_classes = static_cast<int>(kNumClasses);
    view.num_voxels = block->numVoxels();
    view.voxels = block->voxels.data();
    view.prob = block->prob.data();
    view.prev_prob = block->prev_prob.data();
    view.has_prev = block->has_prev.data();
    planner_.setSemanticBlock(view);
  }
  times_.planner_ms += w.elapsedMs();
}

std::vector<BlockIndex> ExplorationLoop::takeUpdatedSemanticBlocks() {
  std::vector<BlockIndex> out(updated_semantic_.begin(), updated_semantic_.end());
  updated_semantic_.clear();
  std::sort(out.begin(), out.end(), fusion::BlockIndexLess());
  return out;
}

void ExplorationLoop::flushMapsToPlanner() {
  pushGeometry();
  pushSemantics();
}

bool ExplorationLoop::step() {
  if (planner_.finished()) return false;
  Stopwatch w;
  const sim::CameraFrame* frame = sim_.step(config_.physics_dt_s);
  times_.render_ms += w.elapsedMs();
  if (frame) onFrame(*frame);
  const Pose2d pose = sim_.robot().pose();
  const double moved = std::hypot(pose.x_m - last_pose_.x_m, pose.y_m - last_pose_.y_m);
  distance_m_ += moved;
  last_pose_ = pose;
  const double now = sim_.timeS();
  if (now + 1e-9 >= next_map_s_) {
    pushGeometry();
    next_map_s_ += config_.map_period_s;
  }
  if (config_.semantic_period_s > 0.0 && now + 1e-9 >= next_semantic_s_) {
    pushSemantics();
    next_semantic_s_ += config_.semantic_period_s;
  }
  if (now + 1e-9 >= next_control_s_) {
    next_control_s_ += 1.0 / config_.control_rate_hz;
    w.restart();
    const unsigned replans = planner_.status().replans;
    const planner::PlannerCommand cmd = planner_.step(pose, sim_.robot().panRad(), now);
    times_.planner_ms += w.elapsedMs();
    if (planner_.status().replans != replans) {
      replan_ms_.push_back(planner_.status().stages.totalMs());
      planning_wait_ms_ += replan_ms_.back();
    }
    sim_.robot().setCommand(cmd.linear_mps, cmd.angular_radps);
    sim_.robot().setPanTarget(cmd.pan_rad);
  }
  return !planner_.finished();
}

void ExplorationLoop::runUntil(double until_s) {
  while (sim_.timeS() < until_s && step()) {
  }
}

}  // namespace asu::bench
