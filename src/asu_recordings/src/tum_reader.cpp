#include "asu_recordings/tum_reader.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "asu_recordings/image_io.h"

namespace asu::recordings {

Status TumReader::open(const std::string& directory) {
  if (Status s = config_.validate(); !s.ok()) return s;
  std::vector<StampedFile> rgb, depth;
  std::vector<StampedPose> poses;
  if (Status s = ReadTumFileList(directory + "/rgb.txt", &rgb); !s.ok()) return s;
  if (Status s = ReadTumFileList(directory + "/depth.txt", &depth); !s.ok()) return s;
  if (Status s = ReadTumTrajectory(directory + "/groundtruth.txt", &poses); !s.ok()) return s;
  if (depth.empty()) return Status::Error(directory + "/depth.txt lists no images");
  if (rgb.empty()) return Status::Error(directory + "/rgb.txt lists no images");
  frames_.clear();
  depth_without_rgb_ = without_pose_ = 0;
  for (const StampedFile& d : depth) {
    // rgb is sorted: the nearest stamp is at the lower bound or just before it.
    auto it = std::lower_bound(rgb.begin(), rgb.end(), d.stamp_s,
                               [](const StampedFile& f, double t) { return f.stamp_s < t; });
    const StampedFile* best = nullptr;
    if (it != rgb.end()) best = &*it;
    if (it != rgb.begin() &&
        (best == nullptr || d.stamp_s - (it - 1)->stamp_s < best->stamp_s - d.stamp_s)) {
      best = &*(it - 1);
    }
    if (best == nullptr || std::abs(best->stamp_s - d.stamp_s) > config_.max_association_dt_s) {
      ++depth_without_rgb_;
      continue;
    }
    Entry e{d.stamp_s, directory + "/" + d.path, directory + "/" + best->path, false,
            Isometry3d::Identity()};
    e.has_pose = InterpolatePose(poses, d.stamp_s, config_.max_pose_gap_s, &e.T_world_camera);
    if (!e.has_pose) ++without_pose_;
    frames_.push_back(e);
  }
  if (frames_.empty()) {
    return Status::Error(directory + ": no depth image of depth.txt has an rgb image within " +
                         std::to_string(config_.max_association_dt_s) + " s in rgb.txt");
  }
  return Status::Ok();
}

Status TumReader::read(std::size_t index, RgbdFrame* frame) const {
  if (index >= frames_.size()) return Status::Error("frame index out of range");
  const Entry& e = frames_[index];
  RgbdFrame f;
  const double units =
      config_.depth_units_per_m > 0.0 ? config_.depth_units_per_m : DefaultDepthUnitsPerM(format());
  if (Status s = ReadRgbdImages(e.depth_path, e.rgb_path, units, &f.depth_m, &f.rgb); !s.ok()) {
    return s;
  }
  f.stamp_s = e.stamp_s;
  f.has_pose = e.has_pose;
  f.T_world_camera = e.T_world_camera;
  f.depth_path = e.depth_path;
  f.rgb_path = e.rgb_path;
  *frame = std::move(f);
  return Status::Ok();
}

std::string TumReader::describe() const {
  std::ostringstream ss;
  ss << "TUM RGB-D: " << frames_.size() << " frames";
  if (depth_without_rgb_ > 0) {
    ss << " (" << depth_without_rgb_ << " depth images without an rgb image within "
       << config_.max_association_dt_s << " s left out)";
  }
  ss << ", " << (frames_.size() - without_pose_) << " with a ground-truth pose";
  return ss.str();
}

}  // namespace asu::recordings
