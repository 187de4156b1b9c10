// The layouts by name, their detection and their published defaults.
#include <filesystem>

#include "asu_recordings/recording_reader.h"
#include "asu_recordings/redwood_reader.h"
#include "asu_recordings/seven_scenes_reader.h"
#include "asu_recordings/tum_reader.h"

namespace asu::recordings {
namespace fs = std::filesystem;

Status RecordingConfig::validate() const {
  if (!(depth_units_per_m >= 0.0))
    return Status::Error("depth_units_per_m must be >= 0 (0 = the layout's)");
  if (!(frame_rate_hz > 0.0)) return Status::Error("frame_rate_hz must be > 0");
  if (!(first_stamp_s > 0.0)) return Status::Error("first_stamp_s must be > 0");
  if (!(max_association_dt_s > 0.0)) return Status::Error("max_association_dt_s must be > 0");
  if (!(max_pose_gap_s > 0.0)) return Status::Error("max_pose_gap_s must be > 0");
  return Status::Ok();
}

const char* FormatName(RecordingFormat format) {
  switch (format) {
    case RecordingFormat::kTum:
      return "tum";
    case RecordingFormat::kRedwood:
      return "redwood";
    case RecordingFormat::kSevenScenes:
      return "7scenes";
  }
  return "?";
}

bool ParseFormat(const std::string& name, RecordingFormat* format) {
  if (name == "tum") {
    *format = RecordingFormat::kTum;
  } else if (name == "redwood" || name == "icl" || name == "icl_nuim") {
    *format = RecordingFormat::kRedwood;
  } else if (name == "7scenes" || name == "7-scenes" || name == "seven_scenes") {
    *format = RecordingFormat::kSevenScenes;
  } else {
    return false;
  }
  return true;
}

Status DetectFormat(const std::string& directory, RecordingFormat* format) {
  const fs::path dir(directory);
  if (!fs::is_directory(dir)) return Status::Error(directory + ": not a folder");
  if (fs::exists(dir / "rgb.txt") && fs::exists(dir / "depth.txt")) {
    *format = RecordingFormat::kTum;
    return Status::Ok();
  }
  std::error_code ec;
  bool has_log = false;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("frame-", 0) == 0 && name.find(".depth.png") != std::string::npos) {
      *format = RecordingFormat::kSevenScenes;
      return Status::Ok();
    }
    if (name.find("traj") != std::string::npos) has_log = true;
  }
  if (fs::is_directory(dir / "depth") && has_log) {
    *format = RecordingFormat::kRedwood;
    return Status::Ok();
  }
  return Status::Error(directory +
                       ": not a known layout (looked for rgb.txt + depth.txt: TUM; "
                       "frame-NNNNNN.depth.png: 7-Scenes; depth/ + trajectory.log: Redwood)");
}

std::unique_ptr<RecordingReader> MakeReader(RecordingFormat format, const RecordingConfig& config) {
  switch (format) {
    case RecordingFormat::kTum:
      return std::make_unique<TumReader>(config);
    case RecordingFormat::kRedwood:
      return std::make_unique<RedwoodReader>(config);
    case RecordingFormat::kSevenScenes:
      return std::make_unique<SevenScenesReader>(config);
  }
  return nullptr;
}

double DefaultDepthUnitsPerM(RecordingFormat format) {
  // TUM RGB-D "File Formats": a pixel value of 5000 is 1 m. Redwood (Open3D's depth_scale 1000)
  // and 7-Scenes store millimetres.
  return format == RecordingFormat::kTum ? 5000.0 : 1000.0;
}

bool CameraPreset(const std::string& name, RecordingFormat format, PinholeCamera* camera) {
  PinholeCamera c;  // 640 x 480, fx = fy = 525, principal point at the centre
  auto set = [&c](double fx, double fy, double cx, double cy) {
    c.fx_px = fx;
    c.fy_px = fy;
    c.cx_px = cx;
    c.cy_px = cy;
  };
  std::string n = name;
  if (n == "default") {
    // TUM recommends the ROS default intrinsics for its pre-registered depth (its images were
    // registered by the OpenNI driver with those); Open3D reads Redwood with PrimeSenseDefault
    // (525 / 319.5 / 239.5); the 7-Scenes page gives the depth camera's 585 / 320 / 240.
    n = format == RecordingFormat::kSevenScenes ? "7scenes" : "kinect";
  }
  if (n == "kinect") {
    set(525.0, 525.0, 319.5, 239.5);
  } else if (n == "tum_fr1") {  // TUM "Intrinsic Camera Calibration of the Kinect", colour
    set(517.3, 516.5, 318.6, 255.3);
  } else if (n == "tum_fr2") {
    set(520.9, 521.0, 325.1, 249.7);
  } else if (n == "tum_fr3") {
    set(535.4, 539.2, 320.1, 247.6);
  } else if (n == "icl_nuim") {  // ICL-NUIM's renderer (its fy is -480 in its own y-up frame)
    set(481.2, 480.0, 319.5, 239.5);
  } else if (n == "7scenes") {
    set(585.0, 585.0, 320.0, 240.0);
  } else {
    return false;
  }
  *camera = c;
  return true;
}

}  // namespace asu::recordings
