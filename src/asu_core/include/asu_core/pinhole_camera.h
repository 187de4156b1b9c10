// Pinhole camera model with Kinect v1 defaults (640x480, fx = fy = 525). Pixel (u, v) has its
// centre at integer coordinates; points are in the optical frame (z forward, x right, y down).
#pragma once

#include <Eigen/Core>
#include <string>

#include "asu_core/status.h"

namespace asu {

struct PinholeCamera {
  int width_px = 640;
  int height_px = 480;
  double fx_px = 525.0;
  double fy_px = 525.0;
  double cx_px = 319.5;
  double cy_px = 239.5;

  // Says what is wrong with the intrinsics, naming the field.
  Status validate() const;

  // Projects a point in the optical frame; returns false when it is behind the camera.
  bool project(const Eigen::Vector3d& p_optical, double* u_px, double* v_px) const {
    if (p_optical.z() <= 0.0) return false;
    *u_px = fx_px * p_optical.x() / p_optical.z() + cx_px;
    *v_px = fy_px * p_optical.y() / p_optical.z() + cy_px;
    return true;
  }
  // Back-projects pixel (u, v) with depth z (along the optical axis) into the optical frame.
  Eigen::Vector3d backProject(double u_px, double v_px, double depth_m) const {
    return Eigen::Vector3d((u_px - cx_px) / fx_px * depth_m, (v_px - cy_px) / fy_px * depth_m,
                           depth_m);
  }
  bool inImage(double u_px, double v_px) const {
    return u_px > -0.5 && v_px > -0.5 && u_px < width_px - 0.5 && v_px < height_px - 0.5;
  }
  double horizontalFovRad() const;
  double verticalFovRad() const;
};

}  // namespace asu
