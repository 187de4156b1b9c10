// A recorded RGB-D sequence, read frame by frame: the common interface of the dataset layouts
// (TUM RGB-D, Redwood / ICL-NUIM as distributed for Open3D, 7-Scenes). open() reads the index
// (file lists, trajectories, folder listings); read(i) then reads frame i (both images, and the
// pose file where the layout has one per frame) completely, or returns an error naming the file
// and leaves *frame untouched, so a caller never sees half a frame.
#pragma once

#include <opencv2/core.hpp>

#include <cstddef>
#include <memory>
#include <string>

#include "asu_core/pinhole_camera.h"
#include "asu_core/status.h"
#include "asu_core/transform.h"

namespace asu::recordings {

enum class RecordingFormat { kTum, kRedwood, kSevenScenes };

struct RgbdFrame {
  double stamp_s = 0.0;
  cv::Mat depth_m;  // CV_32FC1, metres along the optical axis; NaN = no measurement
  cv::Mat rgb;      // CV_8UC3, R G B, registered to the depth image (same size)
  // The optical frame (z forward, x right, y down) of the depth camera in the recording's world.
  Isometry3d T_world_camera = Isometry3d::Identity();
  bool has_pose = false;  // false: the trajectory does not cover this frame
  std::string depth_path, rgb_path;
};

struct RecordingConfig {
  // Depth pixel value per metre; 0 = the layout's own (TUM 5000, Redwood and 7-Scenes 1000).
  double depth_units_per_m = 0.0;
  // Layouts without stamps (Redwood, 7-Scenes): frame i is at first_stamp_s + i / frame_rate_hz.
  double frame_rate_hz = 30.0;
  double first_stamp_s = 2.0;  // not near 0: ROS reads time 0 as "latest" in tf look-ups, and
                               // /clock starts lead_in_s earlier
  // TUM: rgb and depth images are associated when their stamps are this close (TUM's
  // associate.py default), and a ground-truth pose is interpolated only between samples at most
  // max_pose_gap_s apart.
  double max_association_dt_s = 0.02;
  double max_pose_gap_s = 0.1;
  Status validate() const;
};

class RecordingReader {
 public:
  virtual ~RecordingReader() = default;
  // Reads the index of the recording in `directory`; errors name the file and line.
  virtual Status open(const std::string& directory) = 0;
  virtual std::size_t size() const = 0;
  virtual double stampS(std::size_t index) const = 0;
  virtual Status read(std::size_t index, RgbdFrame* frame) const = 0;
  virtual RecordingFormat format() const = 0;
  // One line for the log: frames, and what open() left out and why.
  virtual std::string describe() const = 0;
};

const char* FormatName(RecordingFormat format);  // "tum", "redwood", "7scenes"
// "tum", "redwood" (also "icl"), "7scenes"; false when unknown.
bool ParseFormat(const std::string& name, RecordingFormat* format);
// Looks at the files in `directory`: rgb.txt + depth.txt = TUM, frame-*.depth.png = 7-Scenes,
// a depth/ folder with a trajectory .log = Redwood. The error lists what was looked for.
Status DetectFormat(const std::string& directory, RecordingFormat* format);
std::unique_ptr<RecordingReader> MakeReader(RecordingFormat format, const RecordingConfig& config);
double DefaultDepthUnitsPerM(RecordingFormat format);

// Intrinsics by name: "default" (the layout's published defaults: TUM and Redwood 525 / 319.5 /
// 239.5, 7-Scenes 585 / 320 / 240), "kinect" (525), "tum_fr1", "tum_fr2", "tum_fr3", "icl_nuim"
// (481.2 / 480 / 319.5 / 239.5), "7scenes". All for 640 x 480 images. False when unknown.
bool CameraPreset(const std::string& name, RecordingFormat format, PinholeCamera* camera);

}  // namespace asu::recordings
