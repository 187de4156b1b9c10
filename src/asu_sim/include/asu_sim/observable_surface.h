// The part of the ground-truth surface a robot can observe at all: voxels that its camera sees
// from some pose it can reach. Outer faces of exterior walls, the undersides of floors, the tops
// of ceilings, faces pressed against walls are ground-truth surface too, but no exploration can
// observe them; coverage is measured against the observable part.
//
// Poses: every reachable free cell (navigability.h, robot radius + margin, the start's component)
// on a grid of position_step_m, the camera at the robot's camera height, turned through
// pan_steps azimuths; images rendered noise-free at a reduced resolution with the camera's field
// of view and depth range. A ground-truth voxel is observable when a rendered surface point falls
// in it or, where the point's voxel holds no ground truth, in its nearest 26-neighbour with one.
#pragma once

#include "asu_core/status.h"
#include "asu_sim/ground_truth.h"
#include "asu_sim/robot_physics.h"
#include "asu_sim/renderer.h"
#include "asu_sim/scene.h"

namespace asu::sim {

struct ObservableConfig {
  double position_step_m = 0.4;
  int pan_steps = 12;
  int image_downscale = 4;        // 640 x 480 -> 160 x 120, same field of view
  double robot_margin_m = 0.05;   // free cells keep robot radius + this from obstacles
  Status validate() const;
};

struct ObservableStats {
  std::size_t poses = 0;
  std::size_t observable = 0, unobservable = 0;
};

// The observable subset of gt (same order). robot and render describe the camera.
GroundTruthGrid ObservableGroundTruth(const Scene& scene, const GroundTruthGrid& gt,
                                      const RobotConfig& robot, const RenderConfig& render,
                                      const ObservableConfig& config,
                                      ObservableStats* stats = nullptr);

}  // namespace asu::sim
