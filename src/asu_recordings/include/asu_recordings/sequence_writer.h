// Writes frames as a recording in one of the layouts (the tests and the simulator's sequence tool
// use it; the readers read it back): TUM (rgb/ and depth/ named by stamp, rgb.txt, depth.txt,
// groundtruth.txt, depth at 5000 per metre), Redwood (depth/ and color/ as NNNNNN.png,
// trajectory.log, millimetres) and 7-Scenes (frame-NNNNNN.{color,depth}.png and .pose.txt,
// millimetres). Frames without a pose are written without one (TUM and Redwood leave them out of
// the trajectory; 7-Scenes cannot, and refuses them).
#pragma once

#include <string>
#include <vector>

#include "asu_recordings/recording_reader.h"
#include "asu_recordings/trajectory_io.h"

namespace asu::recordings {

class SequenceWriter {
 public:
  // Creates the folder (and its sub-folders); the index files are written by close().
  Status open(RecordingFormat format, const std::string& directory);
  Status add(const RgbdFrame& frame);
  Status close();
  std::size_t size() const { return count_; }

 private:
  RecordingFormat format_ = RecordingFormat::kTum;
  std::string dir_;
  std::size_t count_ = 0;
  std::vector<StampedFile> rgb_list_, depth_list_;
  std::vector<StampedPose> tum_poses_;
  std::vector<IndexedPose> log_poses_;
};

}  // namespace asu::recordings
