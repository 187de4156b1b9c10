#include "asu_sim/simulator.h"

#include <cmath>
#include <utility>

#include "asu_sim/kinect_sensor.h"

namespace asu::sim {

Status SimulatorConfig::validate() const {
  if (Status s = robot.validate(); !s.ok()) return Status::Error("robot." + s.message());
  if (Status s = render.validate(); !s.ok()) return Status::Error("render." + s.message());
  if (Status s = odometry.validate(); !s.ok()) return Status::Error("odometry." + s.message());
  if (!(camera_rate_hz > 0.0 && camera_rate_hz <= 1000.0)) {
    return Status::Error("camera_rate_hz must be in (0, 1000]");
  }
  return Status::Ok();
}

Isometry3d T_base_pan(const RobotConfig& robot, double pan_rad) {
  return MakeIsometryRpy(Vector3d(0.0, 0.0, robot.camera_height_m), 0.0, 0.0, pan_rad);
}

Isometry3d T_pan_optical() { return OpticalFromBodyRotation(); }

Simulator::Simulator(Scene scene, const SimulatorConfig& config)
    : scene_(std::move(scene)), config_(config) {
  rebuild();
}

Simulator::~Simulator() = default;

void Simulator::rebuild() {
  // Simulated time never runs backwards: a new robot starts at the time the old one reached.
  time_offset_s_ = timeS();
  robot_ = std::make_unique<RobotPhysics>(scene_, config_.robot, scene_.start_pose);
  renderer_ = std::make_unique<Renderer>(scene_, RendererConfigFor(config_.render));
  kinect_ = MakeKinectSensor(config_.render);
  odometry_ = std::make_unique<WheelOdometry>(config_.robot.wheel_radius_m,
                                              config_.robot.wheel_separation_m, config_.odometry);
  odometry_->reset(scene_.start_pose, robot_->leftWheelAngleRad(), robot_->rightWheelAngleRad());
  next_camera_time_s_ = timeS();
}

const CameraFrame* Simulator::step(double dt_s) {
  robot_->step(dt_s);
  const double now_s = timeS();
  odometry_->update(now_s, robot_->leftWheelAngleRad(), robot_->rightWheelAngleRad());
  // A small tolerance absorbs the rounding of the fixed physics step.
  if (now_s + 1e-9 < next_camera_time_s_) return nullptr;
  const double period_s = 1.0 / config_.camera_rate_hz;
  while (next_camera_time_s_ <= now_s + 1e-9) next_camera_time_s_ += period_s;
  return &renderNow();
}

const CameraFrame& Simulator::renderNow() {
  frame_.stamp_s = timeS();
  frame_.pan_rad = robot_->panRad();
  frame_.T_map_optical =
      robot_->T_map_base() * T_base_pan(config_.robot, frame_.pan_rad) * T_pan_optical();
  renderer_->render(frame_.T_map_optical, &frame_.images);
  if (kinect_) kinect_->apply(config_.render.camera, &frame_.images);
  return frame_;
}

void Simulator::reset() { reset(scene_.start_pose); }

void Simulator::reset(const Pose2d& pose) {
  const double now_s = timeS();
  robot_->reset(pose);
  time_offset_s_ = now_s - robot_->timeS();  // whether or not the robot restarts its clock
  odometry_->reset(pose, robot_->leftWheelAngleRad(), robot_->rightWheelAngleRad());
}

void Simulator::setScene(Scene scene) {
  scene_ = std::move(scene);
  rebuild();
}

}  // namespace asu::sim
