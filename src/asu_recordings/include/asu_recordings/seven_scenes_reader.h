// 7-Scenes layout (one seq-NN folder): frame-NNNNNN.color.png, frame-NNNNNN.depth.png (16-bit,
// millimetres, 65535 = invalid) and frame-NNNNNN.pose.txt (camera-to-world 4 x 4). The colour
// camera is not registered to the depth camera in this dataset (a few pixels off near edges):
// colours of the fused surface are approximate. Frame i is at first_stamp_s + i / frame_rate_hz.
#pragma once

#include <vector>

#include "asu_recordings/recording_reader.h"

namespace asu::recordings {

class SevenScenesReader : public RecordingReader {
 public:
  explicit SevenScenesReader(const RecordingConfig& config) : config_(config) {}
  Status open(const std::string& directory) override;
  std::size_t size() const override { return prefixes_.size(); }
  double stampS(std::size_t index) const override;
  Status read(std::size_t index, RgbdFrame* frame) const override;
  RecordingFormat format() const override { return RecordingFormat::kSevenScenes; }
  std::string describe() const override;

 private:
  RecordingConfig config_;
  std::string directory_;
  std::vector<std::string> prefixes_;  // "DIR/frame-000000", sorted
};

}  // namespace asu::recordings
