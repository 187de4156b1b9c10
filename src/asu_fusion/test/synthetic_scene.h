// Analytic scenes for the tests: depth images of planes, boxes and spheres ray-cast exactly in
// double precision, and camera poses looking at a point.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <vector>

#include "asu_core/pinhole_camera.h"
#include "asu_core/transform.h"

namespace asu::fusion::testing {

// A small camera keeps the tests fast; same field of view as the Kinect defaults.
inline PinholeCamera SmallCamera() {
  PinholeCamera c;
  c.width_px = 160;
  c.height_px = 120;
  c.fx_px = c.fy_px = 131.25;
  c.cx_px = 79.5;
  c.cy_px = 59.5;
  return c;
}

// Optical frame (z forward, x right, y down) at eye looking at target, map z up.
inline Isometry3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Isometry3d T = Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

// Ray parameter of the first hit of origin + t * dir (t > 0) with each shape, or +inf.
struct Plane {
  Eigen::Vector3d normal;  // unit
  double offset;           // points p with normal . p = offset
  double hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
    const double denom = normal.dot(d);
    if (std::abs(denom) < 1e-12) return INFINITY;
    const double t = (offset - normal.dot(o)) / denom;
    return t > 0.0 ? t : INFINITY;
  }
};

struct Box {
  Eigen::Vector3d min_m, max_m;
  double hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
    double t0 = 0.0, t1 = INFINITY;
    for (int k = 0; k < 3; ++k) {
      if (std::abs(d[k]) < 1e-15) {
        if (o[k] < min_m[k] || o[k] > max_m[k]) return INFINITY;
        continue;
      }
      double a = (min_m[k] - o[k]) / d[k], b = (max_m[k] - o[k]) / d[k];
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
    }
    return (t0 <= t1 && t0 > 0.0) ? t0 : INFINITY;
  }
  // Signed distance (negative inside).
  double distance(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d q = (p - 0.5 * (min_m + max_m)).cwiseAbs() - 0.5 * (max_m - min_m);
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
  }
};

struct Sphere {
  Eigen::Vector3d centre_m;
  double radius_m;
  double hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
    const Eigen::Vector3d oc = o - centre_m;
    const double b = oc.dot(d), c = oc.squaredNorm() - radius_m * radius_m, a = d.squaredNorm();
    const double disc = b * b - a * c;
    if (disc < 0.0) return INFINITY;
    const double t = (-b - std::sqrt(disc)) / a;
    return t > 0.0 ? t : INFINITY;
  }
};

// Depth image (metres along the optical axis, NaN where nothing is hit) of the nearest shape.
template <typename... Shapes>
std::vector<float> RenderDepth(const PinholeCamera& cam, const Isometry3d& T_map_optical,
                               const Shapes&... shapes) {
  std::vector<float> depth(static_cast<std::size_t>(cam.width_px) * cam.height_px);
  const Eigen::Vector3d o = T_map_optical.translation();
  for (int v = 0; v < cam.height_px; ++v) {
    for (int u = 0; u < cam.width_px; ++u) {
      // Direction with unit z in the optical frame, so the ray parameter is the depth.
      const Eigen::Vector3d d = T_map_optical.linear() * cam.backProject(u, v, 1.0);
      double t = INFINITY;
      ((t = std::min(t, shapes.hit(o, d))), ...);
      depth[v * cam.width_px + u] =
          std::isfinite(t) ? static_cast<float>(t) : std::numeric_limits<float>::quiet_NaN();
    }
  }
  return depth;
}

}  // namespace asu::fusion::testing
