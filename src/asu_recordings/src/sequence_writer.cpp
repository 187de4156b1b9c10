#include "asu_recordings/sequence_writer.h"

#include <cstdio>
#include <filesystem>

#include "asu_recordings/image_io.h"

namespace asu::recordings {
namespace fs = std::filesystem;
namespace {

std::string Index6(std::size_t i) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "%06zu", i);
  return buf;
}

std::string StampName(double stamp_s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6f", stamp_s);
  return buf;
}

}  // namespace

Status SequenceWriter::open(RecordingFormat format, const std::string& directory) {
  format_ = format;
  dir_ = directory;
  count_ = 0;
  rgb_list_.clear();
  depth_list_.clear();
  tum_poses_.clear();
  log_poses_.clear();
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (format == RecordingFormat::kTum) {
    fs::create_directories(fs::path(directory) / "rgb", ec);
    fs::create_directories(fs::path(directory) / "depth", ec);
  } else if (format == RecordingFormat::kRedwood) {
    fs::create_directories(fs::path(directory) / "color", ec);
    fs::create_directories(fs::path(directory) / "depth", ec);
  }
  if (ec) return Status::Error("cannot create " + directory + ": " + ec.message());
  return Status::Ok();
}

Status SequenceWriter::add(const RgbdFrame& f) {
  const double units = DefaultDepthUnitsPerM(format_);
  std::string depth_path, rgb_path;
  switch (format_) {
    case RecordingFormat::kTum: {
      const std::string name = StampName(f.stamp_s) + ".png";
      depth_path = dir_ + "/depth/" + name;
      rgb_path = dir_ + "/rgb/" + name;
      depth_list_.push_back({f.stamp_s, "depth/" + name});
      rgb_list_.push_back({f.stamp_s, "rgb/" + name});
      if (f.has_pose) tum_poses_.push_back({f.stamp_s, f.T_world_camera});
      break;
    }
    case RecordingFormat::kRedwood:
      depth_path = dir_ + "/depth/" + Index6(count_) + ".png";
      rgb_path = dir_ + "/color/" + Index6(count_) + ".png";
      if (f.has_pose) log_poses_.push_back({static_cast<int>(count_), f.T_world_camera});
      break;
    case RecordingFormat::kSevenScenes: {
      if (!f.has_pose) return Status::Error("7-Scenes frames need a pose");
      const std::string prefix = dir_ + "/frame-" + Index6(count_);
      depth_path = prefix + ".depth.png";
      rgb_path = prefix + ".color.png";
      if (Status s = WritePoseMatrixFile(prefix + ".pose.txt", f.T_world_camera); !s.ok()) return s;
      break;
    }
  }
  if (Status s = WriteDepthImage(depth_path, f.depth_m, units); !s.ok()) return s;
  if (Status s = WriteColorImage(rgb_path, f.rgb); !s.ok()) return s;
  ++count_;
  return Status::Ok();
}

Status SequenceWriter::close() {
  if (format_ == RecordingFormat::kTum) {
    if (Status s = WriteTumFileList(dir_ + "/rgb.txt", rgb_list_); !s.ok()) return s;
    if (Status s = WriteTumFileList(dir_ + "/depth.txt", depth_list_); !s.ok()) return s;
    return WriteTumTrajectory(dir_ + "/groundtruth.txt", tum_poses_);
  }
  if (format_ == RecordingFormat::kRedwood)
    return WriteTrajectoryLog(dir_ + "/trajectory.log", log_poses_);
  return Status::Ok();
}

}  // namespace asu::recordings
