#include "asu_planner/ros/planner_params.h"

#include <cmath>

#include "asu_ros_common/ros/param_reader.h"

namespace asu::planner {

using ros_common::ReadCountParam;
using ros_common::ReadParam;

namespace {

template <typename Enum>
Status ReadEnum(const ros::NodeHandle& nh, const std::string& name, const char* choices,
                bool (*from_name)(const std::string&, Enum*), Enum* value) {
  std::string text;
  std::string e;
  if (!ReadParam(nh, name, &text, &e)) return Status::Error(e);
  if (text.empty()) return Status::Ok();
  if (!from_name(text, value)) {
    return Status::Error("parameter ~" + name + ": unknown value '" + text + "' (" + choices + ")");
  }
  return Status::Ok();
}

}  // namespace

Status LoadPlannerNodeParams(const ros::NodeHandle& nh, PlannerNodeParams* p) {
  ExplorationConfig& c = p->planner;
  std::string e;
  const bool ok =
      ReadParam(nh, "alpha", &c.weights.alpha, &e) && ReadParam(nh, "beta", &c.weights.beta, &e) &&
      ReadParam(nh, "unknown_voxel_info_nats", &c.weights.unknown_voxel_info_nats, &e) &&
      ReadParam(nh, "vsf_cell_m", &c.vsf.cell_m, &e) &&
      ReadParam(nh, "azimuth_bins", &c.vsf.azimuth_bins, &e) &&
      ReadParam(nh, "camera_height_m", &c.vsf.camera_height_m, &e) &&
      ReadParam(nh, "horizontal_fov_rad", &c.vsf.horizontal_fov_rad, &e) &&
      ReadParam(nh, "vertical_fov_rad", &c.vsf.vertical_fov_rad, &e) &&
      ReadParam(nh, "min_range_m", &c.vsf.min_range_m, &e) &&
      ReadParam(nh, "max_range_m", &c.vsf.max_range_m, &e) &&
      ReadParam(nh, "min_z_m", &c.vsf.min_z_m, &e) && ReadParam(nh, "max_z_m", &c.vsf.max_z_m, &e) &&
      ReadParam(nh, "opaque_min_occupied", &c.vsf.opaque_min_occupied, &e) &&
      ReadParam(nh, "azimuth_step_rad", &c.vsf.azimuth_step_rad, &e) &&
      ReadParam(nh, "elevation_rays", &c.vsf.elevation_rays, &e) &&
      ReadParam(nh, "frontier_weight", &c.vsf.frontier_weight, &e) &&
      ReadParam(nh, "movement_sigma_m", &c.vsf.movement_sigma_m, &e) &&
      ReadParam(nh, "view_clearance_m", &c.safety.view_clearance_m, &e) &&
      ReadParam(nh, "robot_radius_m", &c.safety.robot_radius_m, &e) &&
      ReadParam(nh, "path_margin_m", &c.safety.path_margin_m, &e) &&
      ReadParam(nh, "obstacle_sigma_m", &c.safety.obstacle_sigma_m, &e) &&
      ReadParam(nh, "known_radius_m", &c.safety.known_radius_m, &e) &&
      ReadParam(nh, "min_view_score", &c.nbv.min_view_score, &e) &&
      ReadParam(nh, "min_frontier_cells", &c.nbv.min_frontier_cells, &e) &&
      ReadParam(nh, "frontier_reach_m", &c.nbv.frontier_reach_m, &e) &&
      ReadParam(nh, "blacklist_radius_m", &c.nbv.blacklist_radius_m, &e) &&
      ReadParam(nh, "min_goal_distance_m", &c.nbv.min_goal_distance_m, &e) &&
      ReadParam(nh, "tour_region_m", &c.tour.region_m, &e) &&
      ReadParam(nh, "tour_gain_fraction", &c.tour.gain_fraction, &e) &&
      ReadParam(nh, "tour_max_clusters", &c.tour.max_clusters, &e) &&
      ReadParam(nh, "lattice_cell_m", &c.lattice.cell_m, &e) &&
      ReadParam(nh, "eta", &c.lattice.eta, &e) &&
      ReadParam(nh, "field_weight", &c.lattice.field_weight, &e) &&
      ReadParam(nh, "max_linear_speed_mps", &c.lattice.max_linear_speed_mps, &e) &&
      ReadParam(nh, "max_camera_rate_radps", &c.lattice.max_camera_rate_radps, &e) &&
      ReadCountParam(nh, "max_expansions", &c.lattice.max_expansions, &e) &&
      ReadParam(nh, "max_angular_speed_radps", &c.follower.max_angular_speed_radps, &e) &&
      ReadParam(nh, "lookahead_m", &c.follower.lookahead_m, &e) &&
      ReadParam(nh, "goal_tolerance_m", &c.follower.goal_tolerance_m, &e) &&
      ReadParam(nh, "azimuth_tolerance_rad", &c.follower.azimuth_tolerance_rad, &e) &&
      ReadParam(nh, "stuck_window_s", &c.follower.stuck_window_s, &e) &&
      ReadParam(nh, "stuck_progress_m", &c.follower.stuck_progress_m, &e) &&
      ReadParam(nh, "recovery_backoff_m", &c.follower.recovery_backoff_m, &e) &&
      ReadParam(nh, "recovery_timeout_s", &c.follower.recovery_timeout_s, &e) &&
      ReadParam(nh, "initial_scan_rad", &c.initial_scan_rad, &e) &&
      ReadParam(nh, "stop_information", &c.stop_information, &e) &&
      ReadParam(nh, "stall_window_s", &c.stall_window_s, &e) &&
      ReadParam(nh, "stall_fraction", &c.stall_fraction, &e) &&
      ReadParam(nh, "low_gain_fraction", &c.low_gain_fraction, &e) &&
      ReadParam(nh, "worthless_fraction", &c.worthless_fraction, &e) &&
      ReadParam(nh, "max_plan_age_s", &c.max_plan_age_s, &e) &&
      ReadParam(nh, "replan_check_period_s", &c.replan_check_period_s, &e) &&
      ReadParam(nh, "max_failed_plans", &c.max_failed_plans, &e) &&
      ReadParam(nh, "map_timeout_s", &c.map_timeout_s, &e) &&
      ReadParam(nh, "start_free_radius_m", &c.start_free_radius_m, &e) &&
      ReadParam(nh, "control_rate_hz", &p->control_rate_hz, &e) &&
      ReadParam(nh, "tf_timeout_s", &p->tf_timeout_s, &e) &&
      ReadParam(nh, "vsf_publish_min_period_s", &p->vsf_publish_min_period_s, &e) &&
      ReadParam(nh, "map_frame", &p->map_frame, &e) &&
      ReadParam(nh, "base_frame", &p->base_frame, &e) &&
      ReadParam(nh, "pan_frame", &p->pan_frame, &e);
  if (!ok) return Status::Error(e);
  // The follower's linear limit is the lattice's (one robot).
  c.follower.max_linear_speed_mps = c.lattice.max_linear_speed_mps;
  if (Status s = ReadEnum(nh, "objective", "combined, occupancy_only, semantic_only, nearest_frontier",
                          &ObjectiveFromName, &c.objective);
      !s.ok()) {
    return s;
  }
  if (Status s = ReadEnum(nh, "nbv_strategy", "greedy, tour", &NbvPolicyFromName, &c.nbv_strategy);
      !s.ok()) {
    return s;
  }
  if (Status s = ReadEnum(nh, "path", "field_guided, dijkstra", &PathModeFromName, &c.lattice.path_mode);
      !s.ok()) {
    return s;
  }
  if (Status s = ReadEnum(nh, "camera", "pan, fixed_forward", &CameraModeFromName, &c.lattice.camera_mode);
      !s.ok()) {
    return s;
  }
  if (Status s = ReadEnum(nh, "movement_form", "multiply, divide, none", &MovementFormFromName,
                          &c.vsf.movement);
      !s.ok()) {
    return s;
  }
  // Parameters whose names differ from their config fields are checked here, by name.
  if (!(c.vsf.cell_m >= 0.1 && c.vsf.cell_m <= 2.0)) {
    return Status::Error("parameter ~vsf_cell_m must be in [0.1, 2] m");
  }
  if (!(c.lattice.cell_m >= 0.05 && c.lattice.cell_m <= c.vsf.cell_m)) {
    return Status::Error("parameter ~lattice_cell_m must be in [0.05 m, ~vsf_cell_m]");
  }
  if (!(c.tour.region_m > 0.0 && c.tour.region_m <= 20.0)) {
    return Status::Error("parameter ~tour_region_m must be in (0, 20] m");
  }
  if (!(c.tour.gain_fraction >= 0.0 && c.tour.gain_fraction <= 1.0)) {
    return Status::Error("parameter ~tour_gain_fraction must be in [0, 1]");
  }
  if (c.tour.max_clusters < 1 || c.tour.max_clusters > 200) {
    return Status::Error("parameter ~tour_max_clusters must be in [1, 200]");
  }
  c.lattice.azimuth_bins = c.vsf.azimuth_bins;
  c.follower.camera_mode = c.lattice.camera_mode;
  // The core configs name their fields; the parameter names are the field names.
  if (Status s = c.validate(); !s.ok()) return Status::Error("parameter: " + s.message());
  if (!(p->control_rate_hz > 0.0 && p->control_rate_hz <= 100.0)) {
    return Status::Error("parameter ~control_rate_hz must be in (0, 100]");
  }
  if (!(p->tf_timeout_s > 0.0)) return Status::Error("parameter ~tf_timeout_s must be > 0");
  if (!(p->vsf_publish_min_period_s >= 0.0)) {
    return Status::Error("parameter ~vsf_publish_min_period_s must be >= 0");
  }
  for (const std::string* f : {&p->map_frame, &p->base_frame, &p->pan_frame}) {
    if (f->empty()) return Status::Error("frame parameters (~map_frame, ~base_frame, ~pan_frame) must not be empty");
  }
  return Status::Ok();
}

}  // namespace asu::planner
