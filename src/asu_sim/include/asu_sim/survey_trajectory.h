// A seeded survey trajectory through a scene's free space: the robot drives from waypoint to
// waypoint (random reachable cells a few metres apart, shortest 8-connected grid paths) with the
// camera panning in a slow sine. The fixed, repeatable workload of the mapping benchmarks.
#pragma once

#include <cstdint>
#include <vector>

#include "asu_core/status.h"
#include "asu_core/transform.h"
#include "asu_sim/robot_physics.h"
#include "asu_sim/scene.h"

namespace asu::sim {

struct SurveyConfig {
  int num_frames = 300;
  double step_m = 0.1;                 // distance driven between frames
  double pan_amplitude_rad = 1.0;
  double pan_period_frames = 60.0;
  double clearance_m = 0.35;           // kept from obstacles (the planner's safety margin)
  double min_waypoint_distance_m = 3.0;
  std::uint32_t seed = 1;
  Status validate() const;
};

struct SurveyPose {
  Pose2d base;             // base_link in map
  double pan_rad = 0.0;
  Isometry3d T_map_optical = Isometry3d::Identity();
};

// Fails when the start pose is not in free space or no waypoint is reachable.
Status MakeSurveyTrajectory(const Scene& scene, const RobotConfig& robot,
                            const SurveyConfig& config, std::vector<SurveyPose>* poses);

}  // namespace asu::sim
