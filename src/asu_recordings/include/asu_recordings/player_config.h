// What the player needs to know, and the preparation every run shares (ROS or bag): open the
// recording, settle the intrinsics and the map frame (floor fit or a given transform).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "asu_core/pinhole_camera.h"
#include "asu_core/status.h"
#include "asu_core/transform.h"
#include "asu_recordings/floor_fit.h"
#include "asu_recordings/recording_reader.h"
#include "asu_recordings/wall_alignment.h"

namespace asu::recordings {

struct PlayerConfig {
  std::string directory;                 // required
  std::string format = "auto";           // auto, tum, redwood, 7scenes
  double rate = 1.0;                     // recording seconds per wall second (> 0)
  std::string depth_encoding = "32FC1";  // or 16UC1 (millimetres)
  // Intrinsics preset (CameraPreset); with "default", a camera_intrinsic.json (Open3D's format)
  // in the recording's folder wins over the layout's default.
  std::string camera = "default";
  // > 0 overrides the preset's value; with all four given, images of any size are accepted.
  double fx_px = 0.0, fy_px = 0.0, cx_px = 0.0, cy_px = 0.0;
  RecordingConfig recording;
  // The map frame: `T_map_world` (x y z qx qy qz qw) when given, else the floor fit when
  // fit_floor (then, with align_walls, turned about z so that the walls lie along x and y), else
  // the recording's world. require_floor makes "no floor found" an error.
  std::vector<double> T_map_world;
  bool fit_floor = true;
  bool require_floor = false;
  FloorFitConfig floor;
  bool align_walls = true;
  WallAlignmentConfig walls;  // normals from the frames the floor fit samples
  std::string map_frame = "map";
  std::string camera_frame = "camera_optical_frame";
  int start_frame = 0;
  int max_frames = 0;          // 0 = to the end
  double clock_step_s = 0.01;  // /clock period in recording time
  double lead_in_s = 1.0;      // /clock runs this long before the first frame
  // Live mode only: wait (wall time) for this many subscribers of the depth topic before
  // playing, and keep /clock running after the last frame (the semantic node's timers run on
  // it) until the node is stopped; false: exit after the last frame.
  int min_subscribers = 0;
  double wait_for_subscribers_s = 30.0;
  bool hold_clock_at_end = true;
  std::string info_path;    // when set, PreparedRecordingJson is written there
  Status validate() const;  // names the offending parameter
};

// What a run did with the frames; summary() is one line for logs and the status topic.
struct PlaybackCounts {
  std::size_t total = 0, published = 0, without_pose = 0, unreadable = 0;
  std::string last_error;
  std::string summary() const;
};

struct PreparedRecording {
  std::unique_ptr<RecordingReader> reader;
  PinholeCamera camera;
  std::string camera_source;  // "preset 'NAME'" or the camera_intrinsic.json read
  Isometry3d T_map_world = Isometry3d::Identity();
  FloorFit floor;                  // floor.message is empty when no fit was run
  WallAlignment walls;             // walls.message is empty when no alignment was run
  std::string map_source;          // "parameter", "floor fit", "fallback: ...", "identity"
  std::size_t first = 0, end = 0;  // frames [first, end) are played
};

// What was prepared, as JSON for scripts: format, frames, intrinsics, the map source, the floor
// fit, the wall alignment and T_map_world as [x, y, z, qx, qy, qz, qw].
std::string PreparedRecordingJson(const PreparedRecording& recording);

// Fails on a bad config, a recording that does not open, intrinsics that do not fit the images,
// or (with require_floor) no floor.
Status PrepareRecording(const PlayerConfig& config, PreparedRecording* out);

}  // namespace asu::recordings
