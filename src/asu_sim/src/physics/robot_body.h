// Private to the physics module: the ODE world of one robot (chassis, wheel hinges with motors,
// casters, the floor plane) and one physics step with its contacts.
#pragma once

#include <ode/ode.h>

#include <array>
#include <vector>

#include "asu_sim/robot_physics.h"
#include "scene_geoms.h"

namespace asu::sim::physics {

// A robot geom touching a scene object during the last step (one per geom pair).
struct SceneContact {
  const StaticObjectInfo* object = nullptr;
  Vector3d position_map_m = Vector3d::Zero();
};

class RobotBody {
 public:
  explicit RobotBody(const RobotConfig& config);  // config must validate()
  ~RobotBody();
  RobotBody(const RobotBody&) = delete;
  RobotBody& operator=(const RobotBody&) = delete;

  // Rebuilds the robot at rest at pose, standing on the floor: wheel angles and rates zero.
  void place(const Pose2d& pose);
  // Motor targets (rad/s, positive rolling forward).
  void setWheelRates(double left_radps, double right_radps);
  // One physics step of config.physics_step_s against the floor and static_space.
  void step(dSpaceID static_space);

  const std::vector<SceneContact>& sceneContacts() const { return scene_contacts_; }
  Isometry3d T_map_base() const;
  Vector3d baseVelocityMps() const;  // of the base_link point, in map
  double yawRateRadps() const;
  double wheelAngleRad(int wheel) const { return wheel_angle_rad_[wheel]; }  // 0 left, 1 right
  double wheelRateRadps(int wheel) const;

 private:
  static constexpr int kMaxContactsPerPair = 4;
  static void NearCallback(void* data, dGeomID o1, dGeomID o2);
  void destroy();
  void collideWithScene(dGeomID robot_geom, dGeomID scene_geom);
  // True when robot_geom already has a contact at this place this step; remembers it if not.
  bool isDuplicate(dGeomID robot_geom, const dContactGeom& contact);
  // Creates contact joints between robot_geom (on a body) and a static geom; returns the count.
  int addContacts(dGeomID robot_geom, dGeomID other, const dSurfaceParameters& surface,
                  const dContactGeom** first);

  RobotConfig config_;
  double base_to_centre_m_ = 0.0;  // base_link (floor) up to the chassis centre of mass
  double motor_max_torque_nm_ = 0.0;
  dSurfaceParameters grip_surface_{};   // wheels: Coulomb friction
  dSurfaceParameters slick_surface_{};  // chassis and casters: no friction

  dWorldID world_ = nullptr;
  dSpaceID robot_space_ = nullptr;  // chassis and wheels: what may touch scene objects
  dJointGroupID contact_group_ = nullptr;
  dGeomID floor_ = nullptr;
  dBodyID chassis_ = nullptr;
  std::array<dBodyID, 2> wheels_{};
  dGeomID chassis_geom_ = nullptr;
  std::array<dGeomID, 2> wheel_geoms_{};
  std::array<dGeomID, 2> caster_geoms_{};
  std::array<dJointID, 2> hinges_{};

  std::array<double, 2> wheel_rate_target_radps_{};
  std::array<double, 2> wheel_angle_rad_{};
  std::array<double, 2> last_hinge_angle_rad_{};
  std::vector<SceneContact> scene_contacts_;
  std::vector<dContactGeom> kept_contacts_;  // this step's contact joints, for de-duplication
  std::array<dContactGeom, kMaxContactsPerPair> contact_buffer_{};
};

}  // namespace asu::sim::physics
