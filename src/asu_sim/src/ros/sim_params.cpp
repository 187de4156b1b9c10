#include "asu_sim/ros/sim_params.h"

#include <cmath>

namespace asu::sim {
namespace {

// Reads an optional parameter; an existing parameter of the wrong type is an error.
template <typename T>
bool Read(const ros::NodeHandle& nh, const std::string& name, T* value, std::string* error) {
  if (!nh.hasParam(name)) return true;
  if (nh.getParam(name, *value)) return true;
  *error = "parameter ~" + name + " has the wrong type";
  return false;
}

bool ReadUint64(const ros::NodeHandle& nh, const std::string& name, std::uint64_t* value,
                std::string* error) {
  int v = static_cast<int>(*value);
  if (!Read(nh, name, &v, error)) return false;
  if (v < 0) {
    *error = "parameter ~" + name + " must be >= 0";
    return false;
  }
  *value = static_cast<std::uint64_t>(v);
  return true;
}

}  // namespace

Status LoadSimNodeParams(const ros::NodeHandle& nh, SimNodeParams* p) {
  std::string e;
  RobotConfig& robot = p->sim.robot;
  RenderConfig& render = p->sim.render;
  OdometryNoiseConfig& odom = p->sim.odometry;
  std::string noise_model = DepthNoiseModelName(render.noise.model);
  const bool ok =
      Read(nh, "scene_file", &p->scene_file, &e) && Read(nh, "seed", &p->seed, &e) &&
      Read(nh, "target_floor_area_m2", &p->target_floor_area_m2, &e) &&
      Read(nh, "class_map", &p->class_map, &e) &&
      Read(nh, "real_time_factor", &p->real_time_factor, &e) &&
      Read(nh, "odom_rate_hz", &p->odom_rate_hz, &e) &&
      Read(nh, "clock_step_s", &p->clock_step_s, &e) &&
      Read(nh, "camera_rate_hz", &p->sim.camera_rate_hz, &e) &&
      Read(nh, "max_linear_speed_mps", &robot.max_linear_speed_mps, &e) &&
      Read(nh, "max_angular_speed_radps", &robot.max_angular_speed_radps, &e) &&
      Read(nh, "max_pan_speed_radps", &robot.max_pan_speed_radps, &e) &&
      Read(nh, "camera_height_m", &robot.camera_height_m, &e) &&
      Read(nh, "body_radius_m", &robot.body_radius_m, &e) &&
      Read(nh, "physics_step_s", &robot.physics_step_s, &e) &&
      Read(nh, "friction_mu", &robot.friction_mu, &e) &&
      Read(nh, "width_px", &render.camera.width_px, &e) &&
      Read(nh, "height_px", &render.camera.height_px, &e) &&
      Read(nh, "fx_px", &render.camera.fx_px, &e) && Read(nh, "fy_px", &render.camera.fy_px, &e) &&
      Read(nh, "cx_px", &render.camera.cx_px, &e) && Read(nh, "cy_px", &render.camera.cy_px, &e) &&
      Read(nh, "min_depth_m", &render.min_depth_m, &e) &&
      Read(nh, "max_depth_m", &render.max_depth_m, &e) &&
      Read(nh, "depth_noise_model", &noise_model, &e) &&
      Read(nh, "depth_noise_sigma_m", &render.noise.sigma_m, &e) &&
      Read(nh, "kinect_sigma_per_m2", &render.noise.kinect_sigma_per_m2, &e) &&
      ReadUint64(nh, "noise_seed", &render.noise.seed, &e) &&
      Read(nh, "odom_wheel_noise_fraction", &odom.wheel_noise_fraction, &e) &&
      Read(nh, "odom_yaw_drift_radps", &odom.yaw_drift_radps, &e) &&
      Read(nh, "odom_scale_error_fraction", &odom.scale_error_fraction, &e) &&
      ReadUint64(nh, "odom_seed", &odom.seed, &e) &&
      Read(nh, "map_frame", &p->map_frame, &e) && Read(nh, "odom_frame", &p->odom_frame, &e) &&
      Read(nh, "base_frame", &p->base_frame, &e) && Read(nh, "pan_frame", &p->pan_frame, &e) &&
      Read(nh, "optical_frame", &p->optical_frame, &e);
  if (!ok) return Status::Error(e);
  if (!DepthNoiseModelFromName(noise_model, &render.noise.model)) {
    return Status::Error("parameter ~depth_noise_model: unknown model '" + noise_model +
                         "' (none, gaussian, kinect)");
  }
  if (p->seed < 0) return Status::Error("parameter ~seed must be >= 0");
  if (!(p->real_time_factor >= 0.0) || !std::isfinite(p->real_time_factor)) {
    return Status::Error("parameter ~real_time_factor must be >= 0 (0 = as fast as possible)");
  }
  if (!(p->odom_rate_hz > 0.0 && p->odom_rate_hz <= 1000.0)) {
    return Status::Error("parameter ~odom_rate_hz must be in (0, 1000]");
  }
  if (!(p->clock_step_s >= robot.physics_step_s && p->clock_step_s <= 0.1)) {
    return Status::Error("parameter ~clock_step_s must be in [physics_step_s, 0.1]");
  }
  if (!(p->target_floor_area_m2 >= 0.0)) return Status::Error("parameter ~target_floor_area_m2 must be >= 0");
  for (const std::string* frame : {&p->map_frame, &p->odom_frame, &p->base_frame, &p->pan_frame,
                                   &p->optical_frame}) {
    if (frame->empty()) return Status::Error("frame parameters (~map_frame ...) must not be empty");
  }
  // Config field names are the parameter names: "robot.max_linear_speed_mps must ..." names
  // ~max_linear_speed_mps.
  if (Status s = p->sim.validate(); !s.ok()) return Status::Error("parameter: " + s.message());
  return Status::Ok();
}

}  // namespace asu::sim
