#include "asu_recordings/player_config.h"

#include <filesystem>

#include "asu_recordings/intrinsics_io.h"

#include <iomanip>
#include <sstream>

namespace asu::recordings {
namespace {

// Reads the first frame that opens (its images set the size) and, when the map frame is to be
// fitted, num_frames posed frames spread frame_stride apart from the first posed frame on (closer
// on a short recording), into the floor's and the walls' samples: a level camera sees the floor
// only far off, so the views of several places are needed.
Status FirstFrames(const PlayerConfig& config, const PreparedRecording& p, FloorSamples* samples,
                   WallSamples* walls, cv::Size* size) {
  const bool wanted = config.fit_floor && config.T_map_world.empty();
  const bool want_walls = wanted && config.align_walls;
  std::string last_error;
  *size = cv::Size(0, 0);
  std::size_t i = p.first;
  RgbdFrame frame;
  // The first readable frame, and (when wanted) the first posed one.
  for (; i < p.end && i - p.first < 300; ++i) {
    if (Status s = p.reader->read(i, &frame); !s.ok()) {
      last_error = s.message();
      continue;
    }
    if (size->width == 0) *size = frame.depth_m.size();
    if (!wanted || frame.has_pose) break;
  }
  if (size->width == 0) {
    return Status::Error("no frame of the recording could be read; the last error: " + last_error);
  }
  if (!wanted || i >= p.end || !frame.has_pose) return Status::Ok();
  const FloorFitConfig& f = config.floor;
  const std::size_t stride =
      std::max<std::size_t>(1, std::min<std::size_t>(f.frame_stride, (p.end - i) / f.num_frames));
  for (int k = 0; k < f.num_frames; ++k) {
    const std::size_t slot = i + k * stride;
    // The slot's first posed frame (the first slot's is read already).
    bool have = k == 0;
    for (std::size_t j = slot; !have && j < std::min(p.end, slot + stride); ++j) {
      have = p.reader->read(j, &frame).ok() && frame.has_pose;
    }
    if (!have) continue;
    samples->add(frame, p.camera, f);
    if (want_walls) walls->add(frame, p.camera, config.walls);
  }
  return Status::Ok();
}

}  // namespace

Status PlayerConfig::validate() const {
  if (directory.empty())
    return Status::Error("parameter ~dir is required (the recording's folder)");
  RecordingFormat f;
  if (format != "auto" && !ParseFormat(format, &f)) {
    return Status::Error("parameter ~format: unknown '" + format +
                         "' (auto, tum, redwood, 7scenes)");
  }
  if (!(rate > 0.0)) return Status::Error("parameter ~rate must be > 0");
  if (depth_encoding != "32FC1" && depth_encoding != "16UC1") {
    return Status::Error("parameter ~depth_encoding must be 32FC1 or 16UC1");
  }
  PinholeCamera c;
  if (!CameraPreset(camera, RecordingFormat::kTum, &c)) {
    return Status::Error("parameter ~camera: unknown preset '" + camera +
                         "' (default, kinect, tum_fr1, tum_fr2, tum_fr3, icl_nuim, 7scenes)");
  }
  for (double v : {fx_px, fy_px, cx_px, cy_px}) {
    if (!(v >= 0.0)) return Status::Error("parameters ~fx_px ~fy_px ~cx_px ~cy_px must be >= 0");
  }
  if (Status s = recording.validate(); !s.ok()) return Status::Error("parameter ~" + s.message());
  if (!T_map_world.empty() && T_map_world.size() != 7) {
    return Status::Error("parameter ~T_map_world must be 7 numbers: x y z qx qy qz qw");
  }
  if (T_map_world.size() == 7 &&
      Eigen::Vector4d(T_map_world[3], T_map_world[4], T_map_world[5], T_map_world[6]).norm() <
          1e-6) {
    return Status::Error("parameter ~T_map_world: zero quaternion");
  }
  if (Status s = floor.validate(); !s.ok()) return Status::Error("parameter ~" + s.message());
  if (Status s = walls.validate(); !s.ok()) return Status::Error("parameter ~" + s.message());
  if (map_frame.empty() || camera_frame.empty() || map_frame == camera_frame) {
    return Status::Error("parameters ~map_frame and ~camera_frame must be two non-empty names");
  }
  if (start_frame < 0) return Status::Error("parameter ~start_frame must be >= 0");
  if (max_frames < 0) return Status::Error("parameter ~max_frames must be >= 0 (0 = all)");
  if (!(clock_step_s > 0.0 && clock_step_s <= 1.0)) {
    return Status::Error("parameter ~clock_step_s must be in (0, 1]");
  }
  if (!(lead_in_s >= 0.0)) return Status::Error("parameter ~lead_in_s must be >= 0");
  if (min_subscribers < 0) return Status::Error("parameter ~min_subscribers must be >= 0");
  if (!(wait_for_subscribers_s >= 0.0)) {
    return Status::Error("parameter ~wait_for_subscribers_s must be >= 0");
  }
  return Status::Ok();
}

std::string PlaybackCounts::summary() const {
  std::ostringstream ss;
  ss << published << " of " << total << " frames published";
  if (without_pose > 0) ss << ", " << without_pose << " skipped without a pose";
  if (unreadable > 0)
    ss << ", " << unreadable << " skipped unreadable (last: " << last_error << ")";
  return ss.str();
}

std::string PreparedRecordingJson(const PreparedRecording& p) {
  auto quoted = [](const std::string& s) {
    std::string q = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') q += '\\';
      q += c;
    }
    return q + "\"";
  };
  const Eigen::Quaterniond q(p.T_map_world.linear());
  const Vector3d t = p.T_map_world.translation();
  std::ostringstream ss;
  ss << std::setprecision(10) << "{\n  \"format\": " << quoted(FormatName(p.reader->format()))
     << ",\n  \"recording\": " << quoted(p.reader->describe())
     << ",\n  \"first_frame\": " << p.first << ",\n  \"end_frame\": " << p.end
     << ",\n  \"camera\": {\"width_px\": " << p.camera.width_px
     << ", \"height_px\": " << p.camera.height_px << ", \"fx_px\": " << p.camera.fx_px
     << ", \"fy_px\": " << p.camera.fy_px << ", \"cx_px\": " << p.camera.cx_px
     << ", \"cy_px\": " << p.camera.cy_px << ", \"source\": " << quoted(p.camera_source)
     << "},\n  \"map_source\": " << quoted(p.map_source)
     << ",\n  \"floor_found\": " << (p.floor.found ? "true" : "false")
     << ",\n  \"floor_message\": " << quoted(p.floor.message)
     << ",\n  \"walls_aligned\": " << (p.walls.found ? "true" : "false")
     << ",\n  \"wall_yaw_deg\": " << p.walls.yaw_rad * 180.0 / 3.14159265358979323846
     << ",\n  \"wall_support\": " << p.walls.support
     << ",\n  \"wall_vertical_normals\": " << p.walls.vertical_normals
     << ",\n  \"wall_message\": " << quoted(p.walls.message) << ",\n  \"T_map_world\": [" << t.x()
     << ", " << t.y() << ", " << t.z() << ", " << q.x() << ", " << q.y() << ", " << q.z() << ", "
     << q.w() << "]\n}\n";
  return ss.str();
}

Status PrepareRecording(const PlayerConfig& config, PreparedRecording* out) {
  if (Status s = config.validate(); !s.ok()) return s;
  PreparedRecording p;
  RecordingFormat format;
  if (config.format == "auto") {
    if (Status s = DetectFormat(config.directory, &format); !s.ok()) return s;
  } else {
    ParseFormat(config.format, &format);
  }
  p.reader = MakeReader(format, config.recording);
  if (Status s = p.reader->open(config.directory); !s.ok()) return s;
  p.first = static_cast<std::size_t>(config.start_frame);
  if (p.first >= p.reader->size()) {
    return Status::Error("parameter ~start_frame " + std::to_string(config.start_frame) +
                         " is past the recording's " + std::to_string(p.reader->size()) +
                         " frames");
  }
  p.end = p.reader->size();
  if (config.max_frames > 0) p.end = std::min(p.end, p.first + config.max_frames);
  CameraPreset(config.camera, format, &p.camera);
  bool explicit_camera =
      config.fx_px > 0.0 && config.fy_px > 0.0 && config.cx_px > 0.0 && config.cy_px > 0.0;
  const std::string intrinsics_file = config.directory + "/camera_intrinsic.json";
  p.camera_source = "preset '" + config.camera + "'";
  if (config.camera == "default" && !explicit_camera && std::filesystem::exists(intrinsics_file)) {
    if (Status s = ReadOpen3dIntrinsics(intrinsics_file, &p.camera); !s.ok()) return s;
    explicit_camera = true;  // the file gives the size too
    p.camera_source = intrinsics_file;
  }
  if (config.fx_px > 0.0) p.camera.fx_px = config.fx_px;
  if (config.fy_px > 0.0) p.camera.fy_px = config.fy_px;
  if (config.cx_px > 0.0) p.camera.cx_px = config.cx_px;
  if (config.cy_px > 0.0) p.camera.cy_px = config.cy_px;

  FloorSamples samples;
  WallSamples walls;
  cv::Size size;
  if (Status s = FirstFrames(config, p, &samples, &walls, &size); !s.ok()) return s;
  if (!explicit_camera && (size.width != p.camera.width_px || size.height != p.camera.height_px)) {
    std::ostringstream ss;
    ss << "the images are " << size.width << "x" << size.height << " but the intrinsics ("
       << p.camera_source << ") are for " << p.camera.width_px << "x" << p.camera.height_px
       << ": give all of ~fx_px ~fy_px ~cx_px ~cy_px";
    return Status::Error(ss.str());
  }
  p.camera.width_px = size.width;
  p.camera.height_px = size.height;
  if (Status s = p.camera.validate(); !s.ok()) return Status::Error("intrinsics: " + s.message());

  if (!config.T_map_world.empty()) {
    const auto& v = config.T_map_world;
    p.T_map_world =
        MakeIsometry(Vector3d(v[0], v[1], v[2]), Eigen::Quaterniond(v[6], v[3], v[4], v[5]));
    p.map_source = "parameter ~T_map_world";
  } else if (config.fit_floor) {
    p.floor = FitFloor(samples, config.floor);
    p.T_map_world = p.floor.T_map_world;
    if (!p.floor.found && config.require_floor) {
      return Status::Error("~require_floor is set and " + p.floor.message);
    }
    p.map_source = p.floor.found ? "floor fit"
                                 : "fallback (no floor): cameras' up along +z, "
                                   "z = 0 at the lowest surface seen";
    if (config.align_walls) {
      p.walls = EstimateWallAlignment(walls, p.T_map_world.linear(), config.walls);
      if (p.walls.found) p.T_map_world = TurnAboutZ(p.T_map_world, p.walls.yaw_rad);
    }
  } else {
    p.map_source = "identity (the recording's world)";
  }
  *out = std::move(p);
  return Status::Ok();
}

}  // namespace asu::recordings
