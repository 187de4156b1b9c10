// Redwood / ICL-NUIM layout as Open3D distributes it: depth/ (16-bit PNG, millimetres), the
// colour images in color/, image/, rgb/ or colors/ (PNG or JPEG), paired with the depth images by
// sorted file name, and trajectory.log (or the one *traj*.log / *traj*.txt file) of
// camera-to-world matrices. Frame i is at first_stamp_s + i / frame_rate_hz.
#pragma once

#include <vector>

#include "asu_recordings/recording_reader.h"

namespace asu::recordings {

class RedwoodReader : public RecordingReader {
 public:
  explicit RedwoodReader(const RecordingConfig& config) : config_(config) {}
  Status open(const std::string& directory) override;
  std::size_t size() const override { return depth_paths_.size(); }
  double stampS(std::size_t index) const override;
  Status read(std::size_t index, RgbdFrame* frame) const override;
  RecordingFormat format() const override { return RecordingFormat::kRedwood; }
  std::string describe() const override;

 private:
  RecordingConfig config_;
  std::vector<std::string> depth_paths_, rgb_paths_;
  std::vector<bool> has_pose_;
  std::vector<Isometry3d> T_world_camera_;
  std::string trajectory_path_;
};

}  // namespace asu::recordings
