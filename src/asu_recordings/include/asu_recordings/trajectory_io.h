// The trajectory and file-list formats of the layouts. Parse errors name the file and the line.
#pragma once

#include <string>
#include <vector>

#include "asu_core/status.h"
#include "asu_core/transform.h"

namespace asu::recordings {

struct StampedPose {
  double stamp_s = 0.0;
  Isometry3d T_world_camera = Isometry3d::Identity();
};

struct StampedFile {
  double stamp_s = 0.0;
  std::string path;  // as written in the list (relative to the recording's folder)
};

// TUM groundtruth.txt: "timestamp tx ty tz qx qy qz qw" per line, '#' comments. Poses are
// sorted by stamp on return; a zero quaternion or a non-finite number is an error.
Status ReadTumTrajectory(const std::string& path, std::vector<StampedPose>* poses);
Status WriteTumTrajectory(const std::string& path, const std::vector<StampedPose>& poses);

// TUM rgb.txt / depth.txt: "timestamp filename" per line, '#' comments; sorted by stamp.
Status ReadTumFileList(const std::string& path, std::vector<StampedFile>* files);
Status WriteTumFileList(const std::string& path, const std::vector<StampedFile>& files);

// The pose at `stamp_s`, linearly interpolated (slerp for the rotation) between the two samples
// around it; false when the stamp is outside the samples or they are more than max_gap_s apart.
bool InterpolatePose(const std::vector<StampedPose>& poses, double stamp_s, double max_gap_s,
                     Isometry3d* T_world_camera);

// Redwood / Open3D trajectory.log: per frame a metadata line of three integers, the first being
// the frame index (the other two are not used here), then four rows of the camera-to-world 4 x 4
// matrix. Frames must come in increasing index order.
struct IndexedPose {
  int frame = 0;
  Isometry3d T_world_camera = Isometry3d::Identity();
};
Status ReadTrajectoryLog(const std::string& path, std::vector<IndexedPose>* poses);
Status WriteTrajectoryLog(const std::string& path, const std::vector<IndexedPose>& poses);

// 7-Scenes frame-NNNNNN.pose.txt: one camera-to-world 4 x 4 matrix (4 rows of 4 numbers).
Status ReadPoseMatrixFile(const std::string& path, Isometry3d* T_world_camera);
Status WritePoseMatrixFile(const std::string& path, const Isometry3d& T_world_camera);

// A 4 x 4 matrix as a rigid transform: the bottom row must be 0 0 0 1 and the rotation part
// orthonormal within `tolerance` (datasets store a few digits; the rotation is re-orthonormalised).
Status IsometryFromMatrix(const Eigen::Matrix4d& M, double tolerance, Isometry3d* T);

}  // namespace asu::recordings
