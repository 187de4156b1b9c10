#include "asu_recordings/ros/player_params.h"

#include <sstream>
#include <string>
#include <vector>

#include "asu_ros_common/ros/param_reader.h"

namespace asu::recordings {

using ros_common::ReadParam;

namespace {

// ~T_map_world as a list of 7 numbers, or as one string "x y z qx qy qz qw": roscpp's command
// line (`_T_map_world:=...`) cannot make lists, so rosrun users and map_recording.sh give the
// string.
bool ReadPoseParam(const ros::NodeHandle& nh, const std::string& name, std::vector<double>* out,
                   std::string* error) {
  std::string text;
  if (nh.hasParam(name) && nh.getParam(name, text)) {
    std::istringstream ss(text);
    std::vector<double> values;
    double x = 0.0;
    while (ss >> x) values.push_back(x);
    std::string rest;
    ss.clear();
    if (ss >> rest) {
      *error = "parameter ~" + name + ": not a number: " + rest + " (give 'x y z qx qy qz qw')";
      return false;
    }
    *out = values;
    return true;
  }
  return ReadParam(nh, name, out, error);
}

}  // namespace

Status LoadPlayerParams(const ros::NodeHandle& nh, PlayerConfig* p) {
  std::string e;
  FloorFitConfig& f = p->floor;
  RecordingConfig& r = p->recording;
  WallAlignmentConfig& w = p->walls;
  int seed = static_cast<int>(f.seed);
  const bool ok = ReadParam(nh, "dir", &p->directory, &e) &&
                  ReadParam(nh, "format", &p->format, &e) && ReadParam(nh, "rate", &p->rate, &e) &&
                  ReadParam(nh, "depth_encoding", &p->depth_encoding, &e) &&
                  ReadParam(nh, "camera", &p->camera, &e) &&
                  ReadParam(nh, "fx_px", &p->fx_px, &e) && ReadParam(nh, "fy_px", &p->fy_px, &e) &&
                  ReadParam(nh, "cx_px", &p->cx_px, &e) && ReadParam(nh, "cy_px", &p->cy_px, &e) &&
                  ReadParam(nh, "depth_units_per_m", &r.depth_units_per_m, &e) &&
                  ReadParam(nh, "frame_rate_hz", &r.frame_rate_hz, &e) &&
                  ReadParam(nh, "max_association_dt_s", &r.max_association_dt_s, &e) &&
                  ReadParam(nh, "max_pose_gap_s", &r.max_pose_gap_s, &e) &&
                  ReadPoseParam(nh, "T_map_world", &p->T_map_world, &e) &&
                  ReadParam(nh, "fit_floor", &p->fit_floor, &e) &&
                  ReadParam(nh, "require_floor", &p->require_floor, &e) &&
                  ReadParam(nh, "floor_frames", &f.num_frames, &e) &&
                  ReadParam(nh, "floor_frame_stride", &f.frame_stride, &e) &&
                  ReadParam(nh, "floor_inlier_distance_m", &f.inlier_distance_m, &e) &&
                  ReadParam(nh, "floor_max_tilt_deg", &f.max_tilt_deg, &e) &&
                  ReadParam(nh, "floor_min_camera_height_m", &f.min_camera_height_m, &e) &&
                  ReadParam(nh, "floor_min_inlier_fraction", &f.min_inlier_fraction, &e) &&
                  ReadParam(nh, "floor_seed", &seed, &e) &&
                  ReadParam(nh, "align_walls", &p->align_walls, &e) &&
                  ReadParam(nh, "wall_max_tilt_deg", &w.max_tilt_deg, &e) &&
                  ReadParam(nh, "wall_window_deg", &w.window_deg, &e) &&
                  ReadParam(nh, "wall_min_normals", &w.min_normals, &e) &&
                  ReadParam(nh, "wall_min_support", &w.min_support, &e) &&
                  ReadParam(nh, "wall_patch_radius_m", &w.patch_radius_m, &e) &&
                  ReadParam(nh, "wall_max_curvature", &w.max_curvature, &e) &&
                  ReadParam(nh, "map_frame", &p->map_frame, &e) &&
                  ReadParam(nh, "camera_frame", &p->camera_frame, &e) &&
                  ReadParam(nh, "start_frame", &p->start_frame, &e) &&
                  ReadParam(nh, "max_frames", &p->max_frames, &e) &&
                  ReadParam(nh, "clock_step_s", &p->clock_step_s, &e) &&
                  ReadParam(nh, "lead_in_s", &p->lead_in_s, &e) &&
                  ReadParam(nh, "min_subscribers", &p->min_subscribers, &e) &&
                  ReadParam(nh, "wait_for_subscribers_s", &p->wait_for_subscribers_s, &e) &&
                  ReadParam(nh, "hold_clock_at_end", &p->hold_clock_at_end, &e) &&
                  ReadParam(nh, "info_path", &p->info_path, &e);
  if (!ok) return Status::Error(e);
  if (seed < 0) return Status::Error("parameter ~floor_seed must be >= 0");
  f.seed = static_cast<std::uint32_t>(seed);
  return p->validate();
}

Status ParsePlayerArgs(const std::vector<std::string>& args, PlayerConfig* p,
                       std::string* bag_path) {
  auto number = [](const std::string& name, const std::string& v, double* out) {
    std::istringstream ss(v);
    std::string rest;
    if (!(ss >> *out) || (ss >> rest)) return Status::Error(name + ": not a number: " + v);
    return Status::Ok();
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    auto value = [&]() { return args[++i]; };
    double x = 0.0;
    Status s = Status::Ok();
    if (a == "--no-floor-fit") {
      p->fit_floor = false;
    } else if (a == "--no-wall-alignment") {
      p->align_walls = false;
    } else if (a == "--require-floor") {
      p->require_floor = true;
    } else if (a.rfind("--", 0) == 0 && !has_value) {
      return Status::Error(a + " needs a value");
    } else if (a == "--bag") {
      *bag_path = value();
    } else if (a == "--info") {
      p->info_path = value();
    } else if (a == "--format") {
      p->format = value();
    } else if (a == "--depth-encoding") {
      p->depth_encoding = value();
    } else if (a == "--camera") {
      p->camera = value();
    } else if (a == "--fx" || a == "--fy" || a == "--cx" || a == "--cy") {
      s = number(a, value(), &x);
      double* field = a == "--fx"   ? &p->fx_px
                      : a == "--fy" ? &p->fy_px
                      : a == "--cx" ? &p->cx_px
                                    : &p->cy_px;
      *field = x;
    } else if (a == "--max-frames" || a == "--start-frame") {
      s = number(a, value(), &x);
      (a == "--max-frames" ? p->max_frames : p->start_frame) = static_cast<int>(x);
    } else if (a == "--frame-rate") {
      s = number(a, value(), &p->recording.frame_rate_hz);
    } else if (a == "--depth-units-per-m") {
      s = number(a, value(), &p->recording.depth_units_per_m);
    } else if (a == "--T-map-world") {
      std::istringstream ss(value());
      p->T_map_world.clear();
      while (ss >> x) p->T_map_world.push_back(x);
    } else if (a.rfind("--", 0) == 0) {
      return Status::Error("unknown option " + a);
    } else if (p->directory.empty()) {
      p->directory = a;
    } else {
      return Status::Error("one recording folder expected, got a second: " + a);
    }
    if (!s.ok()) return s;
  }
  if (bag_path->empty()) return Status::Error("--bag OUT.bag is required in command-line mode");
  return p->validate();
}

}  // namespace asu::recordings
