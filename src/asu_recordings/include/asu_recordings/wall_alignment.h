// Turning a gravity-aligned map about z so that the room's walls lie along x and y (the
// "Manhattan world" frame indoor systems use): the semantic network's 3-D convolutions run on an
// axis-aligned voxel grid and were trained on houses whose walls lie along the axes, so a map at
// 30-45 deg to its walls labels them much worse. Surface normals of back-projected depth patches
// (a plane fit per patch) are kept where the surface is vertical in the map; their azimuths
// modulo 90 deg give a histogram whose smoothed mode, refined by a circular mean of 4 x azimuth,
// is the walls' direction. The support is the share of vertical normals within window_deg of it
// (which covers the mode and its perpendiculars, everything being modulo 90 deg).
#pragma once

#include <string>
#include <vector>

#include "asu_core/pinhole_camera.h"
#include "asu_core/status.h"
#include "asu_core/transform.h"
#include "asu_recordings/recording_reader.h"

namespace asu::recordings {

// Field names are the player's parameters without their "wall_" prefix (validate() names them
// with it, e.g. "wall_min_support").
struct WallAlignmentConfig {
  int pixel_stride = 8;  // a patch centred on every n-th pixel in both directions
  double min_depth_m = 0.3;
  double max_depth_m = 4.0;
  double patch_radius_m = 0.1;  // the patch's half-width on the surface (5 x 5 samples)
  double max_curvature = 0.04;  // smallest eigenvalue / sum: flat patches only (no corners)
  double max_tilt_deg = 15.0;   // a normal this close to horizontal is a vertical surface's
  double smoothing_deg = 2.0;   // the histogram's (1-deg bins) Gaussian smoothing
  double window_deg = 5.0;      // refinement and support window around the mode
  int min_normals = 300;        // vertical-surface normals needed
  double min_support = 0.3;     // share of them within window_deg needed (uniform: 2*5/90 = 11%)
  Status validate() const;
};

// Unit surface normals in the recording's world (sign arbitrary) from the frames added.
struct WallSamples {
  std::vector<Vector3d> normals_world;
  int frames = 0;
  // Adds the normals of the frame's flat patches; a frame without a pose is ignored (false).
  bool add(const RgbdFrame& frame, const PinholeCamera& camera, const WallAlignmentConfig& config);
};

struct WallAlignment {
  bool found = false;
  // The turn about the map's z that puts the walls along x and y, in (-45, 45] deg (the smallest
  // of the four that do); 0 when not found.
  double yaw_rad = 0.0;
  double support = 0.0;      // share of the vertical normals within window_deg of the mode
  int vertical_normals = 0;  // normals within max_tilt_deg of horizontal in the map
  int normals = 0;           // all normals sampled
  std::string message;       // what was found, or why the heading is kept
};

// R_map_world: the gravity alignment (the floor fit's rotation) the normals are seen in.
WallAlignment EstimateWallAlignment(const WallSamples& samples, const Eigen::Matrix3d& R_map_world,
                                    const WallAlignmentConfig& config);

// The map turned by yaw_rad about its z axis: Rz(yaw) * T_map_world.
Isometry3d TurnAboutZ(const Isometry3d& T_map_world, double yaw_rad);

}  // namespace asu::recordings
