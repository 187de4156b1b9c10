// The differential-drive robot simulated by ODE: a cylindrical body, two motorised wheel hinges,
// a caster sphere, friction, and collision with the scene's static geometry (primitives as ODE
// primitives, meshes as ODE trimeshes; the floor is a plane at z = 0). A 1-DoF camera pan joint
// on top of the body follows a target angle at a limited rate.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "asu_core/status.h"
#include "asu_core/transform.h"
#include "asu_sim/scene.h"

namespace asu::sim {

struct RobotConfig {
  double body_radius_m = 0.2;
  double body_height_m = 0.4;
  double body_mass_kg = 10.0;
  double wheel_radius_m = 0.05;
  double wheel_separation_m = 0.3;
  double max_linear_speed_mps = 0.3;
  double max_angular_speed_radps = 40.0 * 3.14159265358979323846 / 180.0;
  double max_pan_speed_radps = 40.0 * 3.14159265358979323846 / 180.0;
  double camera_height_m = 1.0;   // camera_pan_link above base_link (base_link on the floor)
  double friction_mu = 1.0;
  double physics_step_s = 0.005;
  Status validate() const;
};

struct CollisionEvent {
  double time_s = 0.0;                // simulated time when the contact started
  Vector3d position_map_m = Vector3d::Zero();
  InstanceId instance_id = 0;
  ClassId class_id = 0;
  std::string object_name;
};

class RobotPhysics {
 public:
  RobotPhysics(const Scene& scene, const RobotConfig& config, const Pose2d& start_pose);
  ~RobotPhysics();

  // Velocity command in base_link (m/s, rad/s); clamped to the limits. Non-finite values are
  // rejected (returns false, command unchanged).
  bool setCommand(double linear_mps, double angular_radps);
  // Pan target (rad, any value: wrapped); non-finite rejected.
  bool setPanTarget(double pan_rad);

  // Advances the simulation by dt_s (internally in steps of physics_step_s).
  void step(double dt_s);
  void reset(const Pose2d& pose);

  double timeS() const;
  Pose2d pose() const;                 // ground-truth planar pose of base_link in map
  Isometry3d T_map_base() const;       // full 3-D ground-truth pose of base_link
  double panRad() const;               // current pan angle
  Vector3d linearVelocityMps() const;  // base_link velocity in map
  double yawRateRadps() const;
  // Wheel angles since reset (rad), for odometry.
  double leftWheelAngleRad() const;
  double rightWheelAngleRad() const;

  std::uint32_t totalCollisions() const;
  // Collisions that started since the last call.
  std::vector<CollisionEvent> takeNewCollisions();
  const RobotConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asu::sim
