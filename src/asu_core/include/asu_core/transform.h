// Rigid transforms (REP-103: metres, radians, right-handed, z up). Names carry frames:
// T_a_b maps points expressed in frame b into frame a (p_a = T_a_b * p_b).
#pragma once

#include <Eigen/Geometry>

namespace asu {

using Isometry3d = Eigen::Isometry3d;
using Vector3d = Eigen::Vector3d;

// A planar pose of the robot base on the floor (x, y in metres, yaw in radians).
struct Pose2d {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

inline Isometry3d MakeIsometry(const Vector3d& translation_m, const Eigen::Quaterniond& rotation) {
  Isometry3d T = Isometry3d::Identity();
  T.linear() = rotation.normalized().toRotationMatrix();
  T.translation() = translation_m;
  return T;
}

// Roll-pitch-yaw as in SDF/URDF: R = Rz(yaw) * Ry(pitch) * Rx(roll).
inline Isometry3d MakeIsometryRpy(const Vector3d& translation_m, double roll_rad, double pitch_rad,
                                  double yaw_rad) {
  const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw_rad, Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(pitch_rad, Vector3d::UnitY()) *
                               Eigen::AngleAxisd(roll_rad, Vector3d::UnitX());
  return MakeIsometry(translation_m, q);
}

inline Isometry3d IsometryFromPose2d(const Pose2d& pose, double z_m = 0.0) {
  return MakeIsometryRpy(Vector3d(pose.x_m, pose.y_m, z_m), 0.0, 0.0, pose.yaw_rad);
}

inline double YawOf(const Isometry3d& T) {
  const Eigen::Matrix3d R = T.linear();
  return std::atan2(R(1, 0), R(0, 0));
}

// Wraps an angle to (-pi, pi].
double WrapAngle(double angle_rad);

// The fixed rotation from a REP-103 body frame (x forward, y left, z up) to an optical frame
// (z forward, x right, y down): T_body_optical.
Isometry3d OpticalFromBodyRotation();

}  // namespace asu
