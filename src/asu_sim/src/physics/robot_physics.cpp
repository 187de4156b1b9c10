#include "asu_sim/robot_physics.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "robot_body.h"
#include "scene_geoms.h"

namespace asu::sim {

namespace {

Status CheckPositive(const char* name, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    return Status::Error(std::string(name) + " must be finite and > 0, got " +
                         std::to_string(value));
  }
  return Status::Ok();
}

// A contact that pauses for less than this is the same collision: a robot pushing against a
// wall rocks on its soft contacts and may lose touch for a step or two.
constexpr double kContactReleaseS = 0.25;

}  // namespace

Status RobotConfig::validate() const {
  const std::pair<const char*, double> positive[] = {
      {"body_radius_m", body_radius_m},
      {"body_height_m", body_height_m},
      {"body_mass_kg", body_mass_kg},
      {"wheel_radius_m", wheel_radius_m},
      {"wheel_mass_kg", wheel_mass_kg},
      {"wheel_separation_m", wheel_separation_m},
      {"caster_radius_m", caster_radius_m},
      {"max_linear_speed_mps", max_linear_speed_mps},
      {"max_angular_speed_radps", max_angular_speed_radps},
      {"max_wheel_speed_mps", max_wheel_speed_mps},
      {"max_pan_speed_radps", max_pan_speed_radps},
      {"camera_height_m", camera_height_m},
      {"friction_mu", friction_mu},
      {"physics_step_s", physics_step_s},
  };
  for (const auto& [name, value] : positive) {
    Status status = CheckPositive(name, value);
    if (!status.ok()) return status;
  }
  if (!std::isfinite(ground_clearance_m) || ground_clearance_m < 0.0) {
    return Status::Error("ground_clearance_m must be finite and >= 0");
  }
  if (physics_step_s > 0.05) {
    return Status::Error("physics_step_s must be in (0, 0.05], got " +
                         std::to_string(physics_step_s));
  }
  if (caster_radius_m >= body_radius_m) {
    return Status::Error("caster_radius_m must be smaller than body_radius_m");
  }
  return Status::Ok();
}

struct RobotPhysics::Impl {
  Impl(const Scene& scene, const RobotConfig& robot_config)
      : config(robot_config), statics(scene), body(robot_config) {}

  void singleStep();
  void recordCollisions(double contact_time_s);

  RobotConfig config;
  physics::StaticSceneGeoms statics;
  physics::RobotBody body;

  std::int64_t step_count = 0;
  double remainder_s = 0.0;
  double command_linear_mps = 0.0;
  double command_angular_radps = 0.0;
  double pan_rad = 0.0;
  double pan_target_rad = 0.0;

  std::uint32_t total_collisions = 0;
  std::vector<CollisionEvent> new_collisions;
  // Last time each object (by scene index) was touched, for one event per contact episode.
  std::map<std::size_t, double> last_contact_time_s;
};

void RobotPhysics::Impl::singleStep() {
  const double h = config.physics_step_s;
  const double t_s = static_cast<double>(step_count) * h;
  const double pan_step =
      std::clamp(WrapAngle(pan_target_rad - pan_rad), -config.max_pan_speed_radps * h,
                 config.max_pan_speed_radps * h);
  pan_rad = WrapAngle(pan_rad + pan_step);
  body.step(statics.space());
  ++step_count;
  recordCollisions(t_s);
}

void RobotPhysics::Impl::recordCollisions(double contact_time_s) {
  for (const physics::SceneContact& contact : body.sceneContacts()) {
    const physics::StaticObjectInfo& object = *contact.object;
    auto it = last_contact_time_s.find(object.object_index);
    const bool is_new =
        it == last_contact_time_s.end() || contact_time_s - it->second > kContactReleaseS;
    if (is_new) {
      CollisionEvent event;
      event.time_s = contact_time_s;
      event.position_map_m = contact.position_map_m;
      event.instance_id = object.instance_id;
      event.class_id = object.class_id;
      event.object_name = object.name;
      new_collisions.push_back(std::move(event));
      ++total_collisions;
    }
    last_contact_time_s[object.object_index] = contact_time_s;
  }
}

RobotPhysics::RobotPhysics(const Scene& scene, const RobotConfig& config,
                           const Pose2d& start_pose) {
  // A bad setting is the caller's to catch with validate() at start-up; ODE would abort on it.
  const Status status = config.validate();
  if (!status.ok()) throw std::invalid_argument("RobotPhysics: " + status.message());
  impl_ = std::make_unique<Impl>(scene, config);
  if (!reset(start_pose)) throw std::invalid_argument("RobotPhysics: start_pose is not finite");
}

RobotPhysics::~RobotPhysics() = default;

bool RobotPhysics::setCommand(double linear_mps, double angular_radps) {
  if (!std::isfinite(linear_mps) || !std::isfinite(angular_radps)) return false;
  const RobotConfig& c = impl_->config;
  const double v = std::clamp(linear_mps, -c.max_linear_speed_mps, c.max_linear_speed_mps);
  const double w = std::clamp(angular_radps, -c.max_angular_speed_radps, c.max_angular_speed_radps);
  // Differential-drive inverse kinematics (left wheel at +y); both wheels are scaled together
  // when one would exceed its motor's speed, so the robot still follows the same arc.
  double left_mps = v - 0.5 * c.wheel_separation_m * w;
  double right_mps = v + 0.5 * c.wheel_separation_m * w;
  const double fastest_mps = std::max(std::abs(left_mps), std::abs(right_mps));
  if (fastest_mps > c.max_wheel_speed_mps) {
    const double scale = c.max_wheel_speed_mps / fastest_mps;
    left_mps *= scale;
    right_mps *= scale;
  }
  impl_->command_linear_mps = 0.5 * (left_mps + right_mps);
  impl_->command_angular_radps = (right_mps - left_mps) / c.wheel_separation_m;
  impl_->body.setWheelRates(left_mps / c.wheel_radius_m, right_mps / c.wheel_radius_m);
  return true;
}

bool RobotPhysics::setPanTarget(double pan_rad) {
  if (!std::isfinite(pan_rad)) return false;
  impl_->pan_target_rad = WrapAngle(pan_rad);
  return true;
}

void RobotPhysics::step(double dt_s) {
  if (!std::isfinite(dt_s) || dt_s <= 0.0) return;
  const double h = impl_->config.physics_step_s;
  impl_->remainder_s += dt_s;
  // The tolerance keeps a dt that is a whole number of steps from losing one to rounding.
  const auto num_steps = static_cast<std::int64_t>(std::floor(impl_->remainder_s / h + 1e-6));
  for (std::int64_t i = 0; i < num_steps; ++i) impl_->singleStep();
  impl_->remainder_s -= static_cast<double>(num_steps) * h;
}

bool RobotPhysics::reset(const Pose2d& pose) {
  if (!std::isfinite(pose.x_m) || !std::isfinite(pose.y_m) || !std::isfinite(pose.yaw_rad)) {
    return false;
  }
  impl_->body.place(pose);
  impl_->command_linear_mps = 0.0;
  impl_->command_angular_radps = 0.0;
  impl_->pan_rad = 0.0;
  impl_->pan_target_rad = 0.0;
  impl_->total_collisions = 0;
  impl_->new_collisions.clear();
  impl_->last_contact_time_s.clear();
  return true;
}

double RobotPhysics::timeS() const {
  return static_cast<double>(impl_->step_count) * impl_->config.physics_step_s;
}

Pose2d RobotPhysics::pose() const {
  const Isometry3d T = impl_->body.T_map_base();
  return Pose2d{T.translation().x(), T.translation().y(), YawOf(T)};
}

Isometry3d RobotPhysics::T_map_base() const { return impl_->body.T_map_base(); }
double RobotPhysics::panRad() const { return impl_->pan_rad; }
Vector3d RobotPhysics::linearVelocityMps() const { return impl_->body.baseVelocityMps(); }
double RobotPhysics::yawRateRadps() const { return impl_->body.yawRateRadps(); }
double RobotPhysics::leftWheelAngleRad() const { return impl_->body.wheelAngleRad(0); }
double RobotPhysics::rightWheelAngleRad() const { return impl_->body.wheelAngleRad(1); }
double RobotPhysics::leftWheelRateRadps() const { return impl_->body.wheelRateRadps(0); }
double RobotPhysics::rightWheelRateRadps() const { return impl_->body.wheelRateRadps(1); }
double RobotPhysics::commandLinearMps() const { return impl_->command_linear_mps; }
double RobotPhysics::commandAngularRadps() const { return impl_->command_angular_radps; }
double RobotPhysics::panTargetRad() const { return impl_->pan_target_rad; }
std::size_t RobotPhysics::numStaticGeoms() const { return impl_->statics.numGeoms(); }
std::size_t RobotPhysics::numSkippedParts() const { return impl_->statics.numSkippedParts(); }
std::uint32_t RobotPhysics::totalCollisions() const { return impl_->total_collisions; }

std::vector<CollisionEvent> RobotPhysics::takeNewCollisions() {
  std::vector<CollisionEvent> events;
  events.swap(impl_->new_collisions);
  return events;
}

const RobotConfig& RobotPhysics::config() const { return impl_->config; }

}  // namespace asu::sim
