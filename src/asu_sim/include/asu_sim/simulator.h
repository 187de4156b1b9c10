// The simulator core: one scene, the ODE robot, wheel odometry and the renderer stepped together
// in simulated time, with the camera rendered at a fixed rate. The ROS node and the benchmarks
// both drive this class; it never includes ROS.
#pragma once

#include <functional>
#include <memory>

#include "asu_core/status.h"
#include "asu_sim/renderer.h"
#include "asu_sim/robot_physics.h"
#include "asu_sim/scene.h"
#include "asu_sim/wheel_odometry.h"

namespace asu::sim {

class KinectSensor;

struct SimulatorConfig {
  RobotConfig robot;
  RenderConfig render;  // noise model kinect_v1: the renderer's frames pass through KinectSensor
  OdometryNoiseConfig odometry;
  double camera_rate_hz = 30.0;
  Status validate() const;
};

// Fixed transforms of the camera chain: base_link -> camera_pan_link (translation up by
// camera_height_m, rotation by pan about z) -> camera_optical_frame (optical rotation).
Isometry3d T_base_pan(const RobotConfig& robot, double pan_rad);
Isometry3d T_pan_optical();

struct CameraFrame {
  double stamp_s = 0.0;
  Isometry3d T_map_optical = Isometry3d::Identity();  // ground truth pose of the optical frame
  double pan_rad = 0.0;
  RenderedFrame images;
};

class Simulator {
 public:
  Simulator(Scene scene, const SimulatorConfig& config);
  ~Simulator();

  // Advances physics by dt_s. Returns the camera frame when a camera sample time was crossed,
  // else nullptr. The frame is owned by the simulator and valid until the next step/render call
  // (its buffers are reused: no allocation per frame).
  const CameraFrame* step(double dt_s);
  // Renders at the current state (no time advance); same ownership as step().
  const CameraFrame& renderNow();

  // Robot to the scene's start pose (or pose): at rest, collision count 0; time runs on.
  void reset();
  void reset(const Pose2d& pose);
  // Replaces the scene (renderer and physics rebuilt); the robot restarts at its start pose.
  void setScene(Scene scene);

  RobotPhysics& robot() { return *robot_; }
  const RobotPhysics& robot() const { return *robot_; }
  const WheelOdometry& odometry() const { return *odometry_; }
  const Scene& scene() const { return scene_; }
  const SimulatorConfig& config() const { return config_; }
  // Simulated time since construction (s); continues across setScene().
  double timeS() const { return time_offset_s_ + (robot_ ? robot_->timeS() : 0.0); }

 private:
  void rebuild();
  Scene scene_;
  SimulatorConfig config_;
  std::unique_ptr<RobotPhysics> robot_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<KinectSensor> kinect_;  // the kinect_v1 artefacts, else null
  std::unique_ptr<WheelOdometry> odometry_;
  CameraFrame frame_;
  double time_offset_s_ = 0.0;
  double next_camera_time_s_ = 0.0;
};

}  // namespace asu::sim
