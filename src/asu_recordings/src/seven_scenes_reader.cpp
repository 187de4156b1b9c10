#include "asu_recordings/seven_scenes_reader.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "asu_recordings/image_io.h"
#include "asu_recordings/trajectory_io.h"

namespace asu::recordings {
namespace fs = std::filesystem;

namespace {
const std::string kDepthSuffix = ".depth.png";
}  // namespace

Status SevenScenesReader::open(const std::string& directory) {
  if (Status s = config_.validate(); !s.ok()) return s;
  directory_ = directory;
  prefixes_.clear();
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(directory, ec)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file() || name.rfind("frame-", 0) != 0 ||
        name.size() <= kDepthSuffix.size() ||
        name.compare(name.size() - kDepthSuffix.size(), kDepthSuffix.size(), kDepthSuffix) != 0) {
      continue;
    }
    prefixes_.push_back(directory + "/" + name.substr(0, name.size() - kDepthSuffix.size()));
  }
  if (ec) return Status::Error(directory + ": cannot list the folder: " + ec.message());
  if (prefixes_.empty()) {
    return Status::Error(directory + ": no frame-NNNNNN.depth.png (give one seq-NN folder)");
  }
  std::sort(prefixes_.begin(), prefixes_.end());
  return Status::Ok();
}

double SevenScenesReader::stampS(std::size_t index) const {
  return config_.first_stamp_s + static_cast<double>(index) / config_.frame_rate_hz;
}

Status SevenScenesReader::read(std::size_t index, RgbdFrame* frame) const {
  if (index >= prefixes_.size()) return Status::Error("frame index out of range");
  RgbdFrame f;
  const std::string& prefix = prefixes_[index];
  const double units =
      config_.depth_units_per_m > 0.0 ? config_.depth_units_per_m : DefaultDepthUnitsPerM(format());
  f.depth_path = prefix + kDepthSuffix;
  f.rgb_path = prefix + ".color.png";
  if (Status s = ReadRgbdImages(f.depth_path, f.rgb_path, units, &f.depth_m, &f.rgb); !s.ok()) {
    return s;
  }
  if (Status s = ReadPoseMatrixFile(prefix + ".pose.txt", &f.T_world_camera); !s.ok()) return s;
  f.has_pose = true;
  f.stamp_s = stampS(index);
  *frame = std::move(f);
  return Status::Ok();
}

std::string SevenScenesReader::describe() const {
  std::ostringstream ss;
  ss << "7-Scenes: " << prefixes_.size() << " frames in " << directory_;
  return ss.str();
}

}  // namespace asu::recordings
