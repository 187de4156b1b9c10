// Test helpers: axis-aligned boxes ray-cast exactly into depth frames, and camera poses.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <vector>

#include "asu_core/pinhole_camera.h"
#include "asu_core/transform.h"
#include "asu_occupancy/depth_frame.h"

namespace asu::occupancy::test {

struct Box {
  Eigen::Vector3d min_m, max_m;
};

// A depth frame with its own pixels (a DepthFrame only views them): camera.width_px x
// camera.height_px values, row-major.
struct OwnedFrame {
  PinholeCamera camera;
  std::vector<float> depth_m;
  DepthFrame view() const {
    return DepthFrame{camera, DepthImageView{camera.width_px, camera.height_px, depth_m.data()}};
  }
};

// T_map_optical of a camera at eye looking at target, z up in the map.
inline Isometry3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d forward = (target - eye).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  Isometry3d T = Isometry3d::Identity();
  T.linear().col(0) = right;
  T.linear().col(1) = down;
  T.linear().col(2) = forward;
  T.translation() = eye;
  return T;
}

inline PinholeCamera SmallCamera(int width_px = 160, int height_px = 120) {
  PinholeCamera c;
  c.width_px = width_px;
  c.height_px = height_px;
  c.fx_px = c.fy_px = 525.0 * width_px / 640.0;
  c.cx_px = 0.5 * width_px - 0.5;
  c.cy_px = 0.5 * height_px - 0.5;
  return c;
}

// Depth of the nearest box surface along each pixel's ray (slab test); NaN where nothing is hit
// or the depth exceeds max_depth_m.
inline OwnedFrame RenderBoxes(const PinholeCamera& camera, const Isometry3d& T_map_optical,
                              const std::vector<Box>& boxes, double max_depth_m = 10.0) {
  OwnedFrame frame;
  frame.camera = camera;
  frame.depth_m.assign(static_cast<std::size_t>(camera.width_px) * camera.height_px,
                       std::numeric_limits<float>::quiet_NaN());
  const Eigen::Vector3d o = T_map_optical.translation();
  for (int v = 0; v < camera.height_px; ++v) {
    for (int u = 0; u < camera.width_px; ++u) {
      // Direction per metre of depth: t along it is the depth.
      const Eigen::Vector3d d = T_map_optical.linear() * camera.backProject(u, v, 1.0);
      double best = std::numeric_limits<double>::infinity();
      for (const Box& b : boxes) {
        double t_in = -std::numeric_limits<double>::infinity();
        double t_out = std::numeric_limits<double>::infinity();
        for (int a = 0; a < 3; ++a) {
          if (d[a] == 0.0) {
            if (o[a] < b.min_m[a] || o[a] > b.max_m[a]) t_in = t_out + 1.0;
            continue;
          }
          double t0 = (b.min_m[a] - o[a]) / d[a];
          double t1 = (b.max_m[a] - o[a]) / d[a];
          if (t0 > t1) std::swap(t0, t1);
          t_in = std::max(t_in, t0);
          t_out = std::min(t_out, t1);
        }
        if (t_in <= t_out && t_in > 0.0) best = std::min(best, t_in);
        // Inside a box (a room): the far wall.
        if (t_in <= 0.0 && t_out > 0.0) best = std::min(best, t_out);
      }
      if (best <= max_depth_m)
        frame.depth_m[static_cast<std::size_t>(v) * camera.width_px + u] = static_cast<float>(best);
    }
  }
  return frame;
}

}  // namespace asu::occupancy::test
