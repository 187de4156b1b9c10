#include "robot_body.h"

#include <cmath>

namespace asu::sim::physics {

namespace {

constexpr double kGravityMps2 = 9.81;
// The motors are sized to bring the robot from rest to max_linear_speed_mps in about this time,
// well within what wheel friction can transmit, so the wheels roll instead of slipping and the
// odometry sees what the robot does.
constexpr double kSpinUpTimeS = 0.1;
// Contact stiffness and damping: stiff enough that the robot sinks a fraction of a millimetre
// into the floor and stops within a millimetre of a wall, critically damped for the load one
// support carries so contacts neither bounce nor ring.
constexpr double kContactStiffnessNpm = 1e5;
// A little allowed penetration keeps resting contacts touching from step to step.
constexpr double kContactSurfaceLayerM = 1e-4;
// Bounds the velocity ODE uses to undo penetration, so a start inside an object pushes the
// robot out gently instead of launching it.
constexpr double kMaxCorrectingVelMps = 1.0;
// A touch of softness on the hinges and motors (ODE's double-precision default is 1e-10): with
// both motors saturated while the wheels grip at their friction bounds, the stiffer default
// drives ODE's LCP solver into degenerate pivots ("LCP internal error, s <= 0").
constexpr double kJointCfm = 1e-7;
// Contacts of one robot geom closer than this, with normals within about 2.5 degrees, are one.
constexpr double kDuplicateDistanceM = 0.002;
constexpr double kDuplicateNormalDot = 0.999;

dSurfaceParameters MakeSurface(double mu, double step_s, double supported_mass_kg) {
  const double kd = 2.0 * std::sqrt(kContactStiffnessNpm * supported_mass_kg);
  const double denominator = step_s * kContactStiffnessNpm + kd;
  dSurfaceParameters surface{};
  surface.mode = dContactSoftERP | dContactSoftCFM;
  if (mu > 0.0) surface.mode |= dContactApprox1;  // friction bounded by mu times the normal force
  surface.mu = mu;
  surface.soft_erp = step_s * kContactStiffnessNpm / denominator;
  surface.soft_cfm = 1.0 / denominator;
  return surface;
}

void SetBodyPose(dBodyID body, const Vector3d& position_m, double yaw_rad) {
  dBodySetPosition(body, position_m.x(), position_m.y(), position_m.z());
  dMatrix3 R;
  dRFromAxisAndAngle(R, 0.0, 0.0, 1.0, yaw_rad);
  dBodySetRotation(body, R);
}

}  // namespace

RobotBody::RobotBody(const RobotConfig& config) : config_(config) {
  EnsureOdeInitialised();
  base_to_centre_m_ = config_.ground_clearance_m + 0.5 * config_.body_height_m;
  const double total_mass_kg = config_.body_mass_kg + 2.0 * config_.wheel_mass_kg;
  const double spin_up_accel_mps2 = config_.max_linear_speed_mps / kSpinUpTimeS;
  motor_max_torque_nm_ = 0.5 * total_mass_kg * spin_up_accel_mps2 * config_.wheel_radius_m;
  // Two wheels and two casters share the weight.
  const double supported_mass_kg = 0.25 * total_mass_kg;
  grip_surface_ = MakeSurface(config_.friction_mu, config_.physics_step_s, supported_mass_kg);
  slick_surface_ = MakeSurface(0.0, config_.physics_step_s, supported_mass_kg);
}

RobotBody::~RobotBody() { destroy(); }

void RobotBody::destroy() {
  // Geoms first (they refer to bodies), then contacts, then the world with bodies and joints.
  if (robot_space_ != nullptr) dSpaceDestroy(robot_space_);  // destroys chassis and wheel geoms
  for (dGeomID& caster : caster_geoms_) {
    if (caster != nullptr) dGeomDestroy(caster);
    caster = nullptr;
  }
  if (floor_ != nullptr) dGeomDestroy(floor_);
  if (contact_group_ != nullptr) dJointGroupDestroy(contact_group_);
  if (world_ != nullptr) dWorldDestroy(world_);
  robot_space_ = nullptr;
  floor_ = nullptr;
  contact_group_ = nullptr;
  world_ = nullptr;
  chassis_ = nullptr;
  chassis_geom_ = nullptr;
  wheels_ = {};
  wheel_geoms_ = {};
  hinges_ = {};
}

void RobotBody::place(const Pose2d& pose) {
  // A fresh world: the robot after a reset is in exactly the state of a newly built one.
  destroy();
  world_ = dWorldCreate();
  dWorldSetGravity(world_, 0.0, 0.0, -kGravityMps2);
  dWorldSetCFM(world_, kJointCfm);
  dWorldSetContactSurfaceLayer(world_, kContactSurfaceLayerM);
  dWorldSetContactMaxCorrectingVel(world_, kMaxCorrectingVelMps);
  robot_space_ = dSimpleSpaceCreate(nullptr);
  dSpaceSetCleanup(robot_space_, 1);
  contact_group_ = dJointGroupCreate(0);
  floor_ = dCreatePlane(nullptr, 0.0, 0.0, 1.0, 0.0);

  const Isometry3d T_map_base = IsometryFromPose2d(pose);
  chassis_ = dBodyCreate(world_);
  dMass mass;
  dMassSetCylinderTotal(&mass, config_.body_mass_kg, 3, config_.body_radius_m,
                        config_.body_height_m);
  dBodySetMass(chassis_, &mass);
  SetBodyPose(chassis_, T_map_base * Vector3d(0.0, 0.0, base_to_centre_m_), pose.yaw_rad);
  chassis_geom_ = dCreateCylinder(robot_space_, config_.body_radius_m, config_.body_height_m);
  dGeomSetBody(chassis_geom_, chassis_);

  // Casters are part of the chassis body and only ever meet the floor: they sit under it.
  const double caster_x_m = config_.body_radius_m - config_.caster_radius_m;
  for (int i = 0; i < 2; ++i) {
    caster_geoms_[i] = dCreateSphere(nullptr, config_.caster_radius_m);
    dGeomSetBody(caster_geoms_[i], chassis_);
    dGeomSetOffsetPosition(caster_geoms_[i], i == 0 ? caster_x_m : -caster_x_m, 0.0,
                           config_.caster_radius_m - base_to_centre_m_);
  }

  const Vector3d axis_map = T_map_base.linear() * Vector3d::UnitY();
  for (int i = 0; i < 2; ++i) {
    const double side = i == 0 ? 1.0 : -1.0;  // left wheel at +y
    const Vector3d centre_map =
        T_map_base * Vector3d(0.0, side * 0.5 * config_.wheel_separation_m, config_.wheel_radius_m);
    wheels_[i] = dBodyCreate(world_);
    dMassSetSphereTotal(&mass, config_.wheel_mass_kg, config_.wheel_radius_m);
    dBodySetMass(wheels_[i], &mass);
    SetBodyPose(wheels_[i], centre_map, pose.yaw_rad);
    wheel_geoms_[i] = dCreateSphere(robot_space_, config_.wheel_radius_m);
    dGeomSetBody(wheel_geoms_[i], wheels_[i]);
    // Wheel first: the hinge angle and rate are then the wheel's relative to the chassis about
    // +y, positive when rolling forward.
    hinges_[i] = dJointCreateHinge(world_, nullptr);
    dJointAttach(hinges_[i], wheels_[i], chassis_);
    dJointSetHingeAnchor(hinges_[i], centre_map.x(), centre_map.y(), centre_map.z());
    dJointSetHingeAxis(hinges_[i], axis_map.x(), axis_map.y(), axis_map.z());
    dJointSetHingeParam(hinges_[i], dParamFMax, motor_max_torque_nm_);
    dJointSetHingeParam(hinges_[i], dParamVel, 0.0);
  }
  wheel_rate_target_radps_ = {};
  wheel_angle_rad_ = {};
  last_hinge_angle_rad_ = {dJointGetHingeAngle(hinges_[0]), dJointGetHingeAngle(hinges_[1])};
  scene_contacts_.clear();
}

void RobotBody::setWheelRates(double left_radps, double right_radps) {
  wheel_rate_target_radps_ = {left_radps, right_radps};
}

int RobotBody::addContacts(dGeomID robot_geom, dGeomID other, const dSurfaceParameters& surface,
                           const dContactGeom** first) {
  dContactGeom* contacts = contact_buffer_.data();
  const int n = dCollide(robot_geom, other, kMaxContactsPerPair, contacts, sizeof(dContactGeom));
  dBodyID robot_body = dGeomGetBody(robot_geom);
  for (int i = 0; i < n; ++i) {
    if (isDuplicate(robot_geom, contacts[i])) continue;
    dContact contact;
    contact.surface = surface;
    contact.geom = contacts[i];
    dJointID joint = dJointCreateContact(world_, contact_group_, &contact);
    dJointAttach(joint, robot_body, dGeomGetBody(other));
  }
  if (first != nullptr) *first = contacts;
  return n;
}

bool RobotBody::isDuplicate(dGeomID robot_geom, const dContactGeom& contact) {
  // Objects that touch or overlap (a cabinet against a wall) give the robot the same contact
  // twice; the repeated constraint makes ODE's LCP solver degenerate, and it adds nothing.
  for (const dContactGeom& kept : kept_contacts_) {
    if (kept.g1 != robot_geom) continue;
    const Vector3d dp(kept.pos[0] - contact.pos[0], kept.pos[1] - contact.pos[1],
                      kept.pos[2] - contact.pos[2]);
    const double normal_dot = kept.normal[0] * contact.normal[0] +
                              kept.normal[1] * contact.normal[1] +
                              kept.normal[2] * contact.normal[2];
    if (dp.squaredNorm() < kDuplicateDistanceM * kDuplicateDistanceM &&
        normal_dot > kDuplicateNormalDot) {
      return true;
    }
  }
  kept_contacts_.push_back(contact);
  kept_contacts_.back().g1 = robot_geom;
  return false;
}

void RobotBody::collideWithScene(dGeomID robot_geom, dGeomID scene_geom) {
  const bool is_wheel = robot_geom == wheel_geoms_[0] || robot_geom == wheel_geoms_[1];
  const dContactGeom* first = nullptr;
  const int n =
      addContacts(robot_geom, scene_geom, is_wheel ? grip_surface_ : slick_surface_, &first);
  if (n == 0) return;
  const auto* object = static_cast<const StaticObjectInfo*>(dGeomGetData(scene_geom));
  scene_contacts_.push_back(
      SceneContact{object, Vector3d(first[0].pos[0], first[0].pos[1], first[0].pos[2])});
}

void RobotBody::NearCallback(void* data, dGeomID o1, dGeomID o2) {
  auto* self = static_cast<RobotBody*>(data);
  // Only robot-versus-scene pairs reach here; the robot's geoms are the ones on a body.
  if (dGeomGetBody(o1) != nullptr) {
    self->collideWithScene(o1, o2);
  } else {
    self->collideWithScene(o2, o1);
  }
}

void RobotBody::step(dSpaceID static_space) {
  for (int i = 0; i < 2; ++i) {
    dJointSetHingeParam(hinges_[i], dParamVel, wheel_rate_target_radps_[i]);
  }
  scene_contacts_.clear();
  kept_contacts_.clear();
  addContacts(chassis_geom_, floor_, slick_surface_, nullptr);
  for (dGeomID wheel : wheel_geoms_) addContacts(wheel, floor_, grip_surface_, nullptr);
  for (dGeomID caster : caster_geoms_) addContacts(caster, floor_, slick_surface_, nullptr);
  dSpaceCollide2(reinterpret_cast<dGeomID>(robot_space_), reinterpret_cast<dGeomID>(static_space),
                 this, &RobotBody::NearCallback);
  dWorldStep(world_, config_.physics_step_s);
  dJointGroupEmpty(contact_group_);
  for (int i = 0; i < 2; ++i) {
    const double angle_rad = dJointGetHingeAngle(hinges_[i]);
    // ODE reports the hinge angle wrapped; a wheel turns far less than half a turn per step.
    wheel_angle_rad_[i] += WrapAngle(angle_rad - last_hinge_angle_rad_[i]);
    last_hinge_angle_rad_[i] = angle_rad;
  }
}

Isometry3d RobotBody::T_map_base() const {
  const dReal* p = dBodyGetPosition(chassis_);
  const dReal* R = dBodyGetRotation(chassis_);
  Isometry3d T_map_chassis = Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) T_map_chassis.linear()(i, j) = R[i * 4 + j];
  }
  T_map_chassis.translation() = Vector3d(p[0], p[1], p[2]);
  return T_map_chassis * Eigen::Translation3d(0.0, 0.0, -base_to_centre_m_);
}

Vector3d RobotBody::baseVelocityMps() const {
  const Vector3d base_map = T_map_base().translation();
  dVector3 v;
  dBodyGetPointVel(chassis_, base_map.x(), base_map.y(), base_map.z(), v);
  return Vector3d(v[0], v[1], v[2]);
}

double RobotBody::yawRateRadps() const { return dBodyGetAngularVel(chassis_)[2]; }

double RobotBody::wheelRateRadps(int wheel) const {
  return dJointGetHingeAngleRate(hinges_[wheel]);
}

}  // namespace asu::sim::physics
