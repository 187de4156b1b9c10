// Test helper: depth and colour images of a few planar patches seen by a pinhole camera, computed
// exactly (ray-plane intersection per pixel), and frames built from them.
#pragma once

#include <opencv2/core.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "asu_core/pinhole_camera.h"
#include "asu_core/transform.h"
#include "asu_recordings/recording_reader.h"

namespace asu::recordings::testing {

// The points p with n . p + d = 0 within radius_m of centre (infinite when radius is +inf).
struct PlanePatch {
  Vector3d n = Vector3d::UnitZ();
  double d = 0.0;
  Vector3d centre = Vector3d::Zero();
  double radius_m = std::numeric_limits<double>::infinity();
  cv::Vec3b rgb = cv::Vec3b(128, 128, 128);
};

inline RgbdFrame RenderFrame(const std::vector<PlanePatch>& patches, const PinholeCamera& camera,
                             const Isometry3d& T_world_camera, double stamp_s,
                             double max_depth_m = 6.0) {
  RgbdFrame f;
  f.stamp_s = stamp_s;
  f.T_world_camera = T_world_camera;
  f.has_pose = true;
  f.depth_m = cv::Mat(camera.height_px, camera.width_px, CV_32FC1,
                      cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  f.rgb = cv::Mat(camera.height_px, camera.width_px, CV_8UC3, cv::Scalar(0, 0, 0));
  const Vector3d o = T_world_camera.translation();
  for (int v = 0; v < camera.height_px; ++v) {
    for (int u = 0; u < camera.width_px; ++u) {
      const Vector3d ray = T_world_camera.linear() * camera.backProject(u, v, 1.0);  // z = 1
      double best = max_depth_m;
      const PlanePatch* hit = nullptr;
      for (const PlanePatch& p : patches) {
        const double denom = p.n.dot(ray);
        if (std::abs(denom) < 1e-12) continue;
        const double t = -(p.n.dot(o) + p.d) / denom;
        if (t <= 0.05 || t >= best) continue;
        if ((o + t * ray - p.centre).norm() > p.radius_m) continue;
        best = t;
        hit = &p;
      }
      if (hit == nullptr) continue;
      f.depth_m.at<float>(v, u) = static_cast<float>(best);
      f.rgb.at<cv::Vec3b>(v, u) = hit->rgb;
    }
  }
  return f;
}

// A camera at `centre` looking along `forward` with the optical y axis as close to -up as it gets.
inline Isometry3d LookAlong(const Vector3d& centre, const Vector3d& forward, const Vector3d& up) {
  const Vector3d z = forward.normalized();
  const Vector3d x = z.cross(up).normalized();  // right
  const Vector3d y = z.cross(x);                // down
  Isometry3d T = Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = centre;
  return T;
}

inline PinholeCamera SmallCamera() {
  PinholeCamera c;  // 160 x 120 at the Kinect's field of view
  c.width_px = 160;
  c.height_px = 120;
  c.fx_px = c.fy_px = 525.0 / 4.0;
  c.cx_px = 79.5;
  c.cy_px = 59.5;
  return c;
}

}  // namespace asu::recordings::testing
