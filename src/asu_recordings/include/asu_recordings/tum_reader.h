// TUM RGB-D layout: rgb.txt and depth.txt ("timestamp filename"), groundtruth.txt ("timestamp tx
// ty tz qx qy qz qw" of the colour camera's optical centre; the depth images are registered to the
// colour camera), 16-bit depth PNGs at 5000 units per metre. A frame is a depth image with the rgb
// image nearest in time (within max_association_dt_s; depth images without one are left out); its
// stamp is the depth stamp, its pose the ground truth interpolated there.
#pragma once

#include <vector>

#include "asu_recordings/recording_reader.h"
#include "asu_recordings/trajectory_io.h"

namespace asu::recordings {

class TumReader : public RecordingReader {
 public:
  explicit TumReader(const RecordingConfig& config) : config_(config) {}
  Status open(const std::string& directory) override;
  std::size_t size() const override { return frames_.size(); }
  double stampS(std::size_t index) const override { return frames_.at(index).stamp_s; }
  Status read(std::size_t index, RgbdFrame* frame) const override;
  RecordingFormat format() const override { return RecordingFormat::kTum; }
  std::string describe() const override;

 private:
  struct Entry {
    double stamp_s;
    std::string depth_path, rgb_path;
    bool has_pose;
    Isometry3d T_world_camera;
  };
  RecordingConfig config_;
  std::vector<Entry> frames_;
  std::size_t depth_without_rgb_ = 0, without_pose_ = 0;
};

}  // namespace asu::recordings
