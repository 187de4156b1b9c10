// The differential-drive robot simulated by ODE: a cylindrical body, two motorised wheel hinges,
// frictionless caster spheres at the front and the back, friction, and collision with the scene's
// static geometry (primitives as ODE primitives, meshes as ODE trimeshes; floor and ceiling
// objects are left out, the floor is a plane at z = 0). A 1-DoF camera pan joint on top of the
// body follows a target angle at a limited rate (kinematic, no ODE body).
//
// ODE's trimesh collider keeps process-wide caches here (Debian builds ODE without per-thread
// collision data): step robots of one process from one thread at a time.
#pragma once

#include <cstddef>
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
  double ground_clearance_m = 0.02;  // floor to the bottom of the chassis cylinder
  double wheel_radius_m = 0.05;
  double wheel_mass_kg = 0.5;
  double wheel_separation_m = 0.3;
  double caster_radius_m = 0.025;  // frictionless casters at the front and the back
  double max_linear_speed_mps = 0.3;
  double max_angular_speed_radps = 40.0 * 3.14159265358979323846 / 180.0;
  // Surface speed a wheel motor can reach; commands needing more are scaled down together,
  // keeping the curvature of the path.
  double max_wheel_speed_mps = 0.45;
  double max_pan_speed_radps = 40.0 * 3.14159265358979323846 / 180.0;
  double camera_height_m = 1.0;  // camera_pan_link above base_link (base_link on the floor)
  double friction_mu = 1.0;      // wheel/floor Coulomb friction
  double physics_step_s = 0.005;
  Status validate() const;
};

// A contact of the chassis or a wheel with a scene object. One event per contact episode: a
// contact that pauses for less than a quarter second (the robot rocking against a wall) is the
// same collision.
struct CollisionEvent {
  double time_s = 0.0;  // simulated time when the contact started
  Vector3d position_map_m = Vector3d::Zero();
  InstanceId instance_id = 0;
  ClassId class_id = 0;
  std::string object_name;
};

class RobotPhysics {
 public:
  // Throws std::invalid_argument when config does not validate() or start_pose is not finite
  // (settings are checked at start-up; scene data errors only drop the bad parts).
  RobotPhysics(const Scene& scene, const RobotConfig& config, const Pose2d& start_pose);
  ~RobotPhysics();

  // Velocity command in base_link (m/s, rad/s); clamped to the limits. Non-finite values are
  // rejected (returns false, command unchanged).
  bool setCommand(double linear_mps, double angular_radps);
  // Pan target (rad, any value: wrapped); non-finite rejected.
  bool setPanTarget(double pan_rad);

  // Advances the simulation by dt_s in whole steps of physics_step_s; the remainder is kept for
  // the next call, so simulated time never drifts from the sum of the dt_s given. Non-finite or
  // negative dt_s is ignored.
  void step(double dt_s);
  // Robot at pose, at rest, with zero command, wheel angles, pan and collision count. Time runs on.
  // A non-finite pose is rejected (returns false, nothing changed).
  bool reset(const Pose2d& pose);

  double timeS() const;                // a whole number of physics steps
  Pose2d pose() const;                 // ground-truth planar pose of base_link in map
  Isometry3d T_map_base() const;       // full 3-D ground-truth pose of base_link
  double panRad() const;               // current pan angle
  Vector3d linearVelocityMps() const;  // base_link velocity in map
  double yawRateRadps() const;
  // Wheel angles since reset (rad, positive rolling forward), for odometry.
  double leftWheelAngleRad() const;
  double rightWheelAngleRad() const;
  double leftWheelRateRadps() const;
  double rightWheelRateRadps() const;
  // The command in force after clamping.
  double commandLinearMps() const;
  double commandAngularRadps() const;
  double panTargetRad() const;
  // Static geoms built from the scene, and parts left out because their data was unusable.
  std::size_t numStaticGeoms() const;
  std::size_t numSkippedParts() const;

  std::uint32_t totalCollisions() const;
  // Collisions that started since the last call.
  std::vector<CollisionEvent> takeNewCollisions();
  const RobotConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asu::sim
