// Finding the floor of a hand-held recording, so that the map can be published gravity-aligned
// with the floor at z = 0 (the semantic network's height channel assumes it). A RANSAC plane fit
// on back-projected points of frames spread over the first part of the recording, with the
// cameras' "up" (-y of the optical frame) as the prior: candidate planes go through three points
// that lie lower than every camera (along the prior) by min_camera_height_m, must be within
// max_tilt_deg of the prior and lie below every camera by at least min_camera_height_m; among those
// the plane with the most inliers minus the points clearly below it wins (a table top has the floor
// beneath it), refined by least squares. Half the candidates take their 2nd and 3rd points near the
// 1st (same frame, nearby rows), so that a floor that is a tenth of the points is still drawn often
// enough.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "asu_core/pinhole_camera.h"
#include "asu_core/status.h"
#include "asu_core/transform.h"
#include "asu_recordings/recording_reader.h"

namespace asu::recordings {

struct FloorFitConfig {
  // Frames with a pose, frame_stride apart from the first posed frame on (closer together when
  // the recording is shorter): spread over the first part of the recording, since a level camera
  // sees the floor only 3-4 m ahead and a few views see too little of it.
  int num_frames = 30;
  int frame_stride = 10;
  int pixel_stride = 8;  // every n-th pixel in both directions
  double min_depth_m = 0.3;
  double max_depth_m = 4.0;
  int iterations = 400;
  double inlier_distance_m = 0.02;
  double max_tilt_deg = 45.0;  // hand-held cameras often look 20-40 deg down
  double min_camera_height_m = 0.2;
  double min_inlier_fraction = 0.05;  // of the sampled points lower than every camera
  int min_inliers = 300;
  std::uint32_t seed = 1;
  Status validate() const;  // names the field
};

// Points gathered from frames for the fit, all in the recording's world frame.
struct FloorSamples {
  std::vector<Vector3d> points_world;
  std::vector<Vector3d> camera_centres_world;
  Vector3d up_sum_world = Vector3d::Zero();  // sum of the cameras' -y axes
  int frames = 0;
  // Adds the frame's valid pixels (every pixel_stride-th, within the depth range); frames
  // without a pose are ignored (returns false).
  bool add(const RgbdFrame& frame, const PinholeCamera& camera, const FloorFitConfig& config);
};

struct FloorFit {
  bool found = false;
  Vector3d normal_world = Vector3d::UnitZ();  // unit, pointing up (towards the cameras)
  double offset_m = 0.0;                      // the floor: normal . p + offset = 0
  int inliers = 0;
  int below = 0;  // points clearly (3 inlier distances) below the plane
  int points = 0;
  double rms_m = 0.0;     // of the inliers' distances to the refined plane
  double tilt_deg = 0.0;  // between the normal and the cameras' mean up
  // The map frame: the floor (when found) at z = 0 with its normal along +z, rotated from the
  // world by the smallest rotation that does it (the world's heading is kept). Without a floor:
  // the cameras' mean up along +z and z = 0 at the 2nd percentile of the points' heights (the
  // lowest surface seen), or the identity when there are no points.
  Isometry3d T_map_world = Isometry3d::Identity();
  std::string message;  // what was found, or why no floor was accepted
};

FloorFit FitFloor(const FloorSamples& samples, const FloorFitConfig& config);

// The map frame of a plane normal . p + offset = 0 (normal unit): z = normal . p + offset.
Isometry3d MapFromPlane(const Vector3d& normal_world, double offset_m);

}  // namespace asu::recordings
