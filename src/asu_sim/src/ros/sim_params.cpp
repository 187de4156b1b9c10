#include "asu_sim/ros/sim_params.h"

#include <cmath>

#include "asu_ros_common/ros/param_reader.h"

namespace asu::sim {

using ros_common::ReadCountParam;
using ros_common::ReadParam;

Status LoadSimNodeParams(const ros::NodeHandle& nh, SimNodeParams* p) {
  std::string e;
  RobotConfig& robot = p->sim.robot;
  RenderConfig& render = p->sim.render;
  OdometryNoiseConfig& odom = p->sim.odometry;
  std::string noise_model = DepthNoiseModelName(render.noise.model);
  std::string house_style = HouseStyleName(p->house.style);
  const bool ok =
      ReadParam(nh, "scene_file", &p->scene_file, &e) && ReadParam(nh, "seed", &p->seed, &e) &&
      ReadParam(nh, "target_floor_area_m2", &p->house.target_floor_area_m2, &e) &&
      ReadParam(nh, "start_clearance_m", &p->start_clearance_m, &e) &&
      ReadParam(nh, "min_rooms", &p->house.min_rooms, &e) &&
      ReadParam(nh, "max_rooms", &p->house.max_rooms, &e) &&
      ReadParam(nh, "min_floor_area_m2", &p->house.min_floor_area_m2, &e) &&
      ReadParam(nh, "max_floor_area_m2", &p->house.max_floor_area_m2, &e) &&
      ReadParam(nh, "house_style", &house_style, &e) &&
      ReadParam(nh, "class_map", &p->class_map, &e) &&
      ReadParam(nh, "real_time_factor", &p->real_time_factor, &e) &&
      ReadParam(nh, "odom_rate_hz", &p->odom_rate_hz, &e) &&
      ReadParam(nh, "clock_step_s", &p->clock_step_s, &e) &&
      ReadParam(nh, "camera_rate_hz", &p->sim.camera_rate_hz, &e) &&
      ReadParam(nh, "max_linear_speed_mps", &robot.max_linear_speed_mps, &e) &&
      ReadParam(nh, "max_angular_speed_radps", &robot.max_angular_speed_radps, &e) &&
      ReadParam(nh, "max_pan_speed_radps", &robot.max_pan_speed_radps, &e) &&
      ReadParam(nh, "camera_height_m", &robot.camera_height_m, &e) &&
      ReadParam(nh, "body_radius_m", &robot.body_radius_m, &e) &&
      ReadParam(nh, "physics_step_s", &robot.physics_step_s, &e) &&
      ReadParam(nh, "friction_mu", &robot.friction_mu, &e) &&
      ReadParam(nh, "width_px", &render.camera.width_px, &e) &&
      ReadParam(nh, "height_px", &render.camera.height_px, &e) &&
      ReadParam(nh, "fx_px", &render.camera.fx_px, &e) && ReadParam(nh, "fy_px", &render.camera.fy_px, &e) &&
      ReadParam(nh, "cx_px", &render.camera.cx_px, &e) && ReadParam(nh, "cy_px", &render.camera.cy_px, &e) &&
      ReadParam(nh, "min_depth_m", &render.min_depth_m, &e) &&
      ReadParam(nh, "max_depth_m", &render.max_depth_m, &e) &&
      ReadParam(nh, "depth_noise_model", &noise_model, &e) &&
      ReadParam(nh, "depth_noise_sigma_m", &render.noise.sigma_m, &e) &&
      ReadParam(nh, "kinect_sigma_per_m2", &render.noise.kinect_sigma_per_m2, &e) &&
      ReadCountParam(nh, "noise_seed", &render.noise.seed, &e) &&
      ReadParam(nh, "odom_wheel_noise_fraction", &odom.wheel_noise_fraction, &e) &&
      ReadParam(nh, "odom_yaw_drift_radps", &odom.yaw_drift_radps, &e) &&
      ReadParam(nh, "odom_scale_error_fraction", &odom.scale_error_fraction, &e) &&
      ReadCountParam(nh, "odom_seed", &odom.seed, &e) &&
      ReadParam(nh, "map_frame", &p->map_frame, &e) && ReadParam(nh, "odom_frame", &p->odom_frame, &e) &&
      ReadParam(nh, "base_frame", &p->base_frame, &e) && ReadParam(nh, "pan_frame", &p->pan_frame, &e) &&
      ReadParam(nh, "optical_frame", &p->optical_frame, &e);
  if (!ok) return Status::Error(e);
  if (!DepthNoiseModelFromName(noise_model, &render.noise.model)) {
    return Status::Error("parameter ~depth_noise_model: unknown model '" + noise_model +
                         "' (none, gaussian, kinect, kinect_v1)");
  }
  if (!HouseStyleFromName(house_style, &p->house.style)) {
    return Status::Error("parameter ~house_style: unknown style '" + house_style +
                         "' (classic, varied)");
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
  if (!(p->start_clearance_m == 0.0 ||
        (p->start_clearance_m >= p->sim.robot.body_radius_m && p->start_clearance_m <= 5.0))) {
    return Status::Error("parameter ~start_clearance_m must be 0 or in [body_radius_m, 5] m");
  }
  if (!(p->house.target_floor_area_m2 >= 0.0)) return Status::Error("parameter ~target_floor_area_m2 must be >= 0");
  if (Status s = p->house.validate(); !s.ok()) return Status::Error("parameter: " + s.message());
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
