#include "asu_recordings/redwood_reader.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "asu_recordings/image_io.h"
#include "asu_recordings/trajectory_io.h"

namespace asu::recordings {
namespace fs = std::filesystem;
namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// Regular files in `dir` with one of the extensions, sorted by name.
std::vector<std::string> ListImages(const fs::path& dir, const std::vector<std::string>& exts) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file()) continue;
    const std::string ext = Lower(entry.path().extension().string());
    if (std::find(exts.begin(), exts.end(), ext) != exts.end())
      out.push_back(entry.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

Status FindTrajectory(const fs::path& dir, std::string* path) {
  if (fs::exists(dir / "trajectory.log")) {
    *path = (dir / "trajectory.log").string();
    return Status::Ok();
  }
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = Lower(entry.path().filename().string());
    const std::string ext = Lower(entry.path().extension().string());
    if (entry.is_regular_file() && name.find("traj") != std::string::npos &&
        (ext == ".log" || ext == ".txt")) {
      found.push_back(entry.path().string());
    }
  }
  if (found.size() == 1) {
    *path = found[0];
    return Status::Ok();
  }
  if (found.empty()) {
    return Status::Error(dir.string() + ": no trajectory.log (nor a *traj*.log / *traj*.txt file)");
  }
  return Status::Error(dir.string() + ": no trajectory.log and " + std::to_string(found.size()) +
                       " candidates (" + found[0] + ", " + found[1] +
                       ", ...): rename one to trajectory.log");
}

}  // namespace

Status RedwoodReader::open(const std::string& directory) {
  if (Status s = config_.validate(); !s.ok()) return s;
  const fs::path dir(directory);
  if (!fs::is_directory(dir / "depth")) return Status::Error(directory + ": no depth/ folder");
  std::string color_dir;
  for (const char* name : {"color", "image", "rgb", "colors"}) {
    if (fs::is_directory(dir / name)) {
      color_dir = (dir / name).string();
      break;
    }
  }
  if (color_dir.empty())
    return Status::Error(directory + ": no color/, image/, rgb/ or colors/ folder");
  depth_paths_ = ListImages(dir / "depth", {".png"});
  rgb_paths_ = ListImages(color_dir, {".png", ".jpg", ".jpeg"});
  if (depth_paths_.empty()) return Status::Error(directory + "/depth: no PNG images");
  if (depth_paths_.size() != rgb_paths_.size()) {
    return Status::Error(directory + "/depth has " + std::to_string(depth_paths_.size()) +
                         " images but " + color_dir + " has " + std::to_string(rgb_paths_.size()) +
                         " (paired by sorted name, the counts must match)");
  }
  if (Status s = FindTrajectory(dir, &trajectory_path_); !s.ok()) return s;
  std::vector<IndexedPose> poses;
  if (Status s = ReadTrajectoryLog(trajectory_path_, &poses); !s.ok()) return s;
  has_pose_.assign(depth_paths_.size(), false);
  T_world_camera_.assign(depth_paths_.size(), Isometry3d::Identity());
  for (const IndexedPose& p : poses) {
    if (p.frame >= static_cast<int>(depth_paths_.size())) {
      return Status::Error(trajectory_path_ + ": frame " + std::to_string(p.frame) +
                           " but the recording has " + std::to_string(depth_paths_.size()) +
                           " frames");
    }
    has_pose_[p.frame] = true;
    T_world_camera_[p.frame] = p.T_world_camera;
  }
  return Status::Ok();
}

double RedwoodReader::stampS(std::size_t index) const {
  return config_.first_stamp_s + static_cast<double>(index) / config_.frame_rate_hz;
}

Status RedwoodReader::read(std::size_t index, RgbdFrame* frame) const {
  if (index >= depth_paths_.size()) return Status::Error("frame index out of range");
  RgbdFrame f;
  const double units =
      config_.depth_units_per_m > 0.0 ? config_.depth_units_per_m : DefaultDepthUnitsPerM(format());
  if (Status s = ReadRgbdImages(depth_paths_[index], rgb_paths_[index], units, &f.depth_m, &f.rgb);
      !s.ok()) {
    return s;
  }
  f.stamp_s = stampS(index);
  f.has_pose = has_pose_[index];
  f.T_world_camera = T_world_camera_[index];
  f.depth_path = depth_paths_[index];
  f.rgb_path = rgb_paths_[index];
  *frame = std::move(f);
  return Status::Ok();
}

std::string RedwoodReader::describe() const {
  const auto with_pose = std::count(has_pose_.begin(), has_pose_.end(), true);
  std::ostringstream ss;
  ss << "Redwood / ICL-NUIM: " << depth_paths_.size() << " frames, " << with_pose
     << " with a pose in " << trajectory_path_;
  return ss.str();
}

}  // namespace asu::recordings
