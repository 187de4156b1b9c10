// A depth frame as the occupancy map consumes it, and its pixels turned into rays in the map
// frame. The fast inserter (which reads the image directly) and the plain OctoMap reference
// (through PixelRaysOf) classify pixels with the same inline code, in OctoMap's float point
// type, so that they see bit-identical end points.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/octomap_types.h>

#include "asu_core/depth_image.h"
#include "asu_core/pinhole_camera.h"
#include "asu_core/status.h"
#include "asu_core/transform.h"

namespace asu::occupancy {

struct DepthFrame {
  PinholeCamera camera;
  // The camera's width_px x height_px pixels, metres along the optical axis (REP-118), owned
  // elsewhere (a decoder's or renderer's buffer). NaN, infinite, zero and negative values carry
  // no return.
  DepthImageView depth;

  // Camera valid, pixels present and the image size matching the camera.
  Status validate() const;
};

enum class RayKind : unsigned char {
  kHit,       // a return within max_range_m: free ray plus an occupied end voxel
  kMaxRange,  // a return beyond max_range_m, or +inf (REP-118 "too far"): free ray cut at
              // max_range_m, no end voxel
  kClear,     // a NaN pixel with nan_clear_range_m > 0: free ray of that length, no end
};

struct PixelRay {
  octomap::point3d point_map;  // kHit/kMaxRange: the return; kClear: the end of the free ray
  RayKind kind;
  std::uint16_t u, v;  // the pixel
};

struct PixelCounts {
  std::size_t hit = 0;
  std::size_t max_range = 0;
  std::size_t cleared = 0;  // NaN/+inf pixels turned into free rays
  std::size_t skipped = 0;  // NaN, inf, zero, negative depths not used
};

// The sensor origin in OctoMap's float type.
octomap::point3d SensorOriginOf(const Isometry3d& T_map_optical);

// Where OctoMap cuts a return beyond max_range_m (same float arithmetic as computeUpdate).
inline octomap::point3d CutAtRange(const octomap::point3d& origin, const octomap::point3d& p,
                                   double max_range_m) {
  const octomap::point3d direction = (p - origin).normalized();
  return origin + direction * static_cast<float>(max_range_m);
}

// The map-frame geometry of a frame's pixels, in float (both inserters use it, so they agree
// bit for bit): the point at depth d of pixel (u, v) is (x_u * c0 + r_v) * d + t, with
// x_u = (u - cx) / fx, r_v = ((v - cy) / fy) * c1 + c2, and c0, c1, c2 the columns of the
// camera's rotation; the per-row and per-column terms are precomputed.
class PixelGeometry {
 public:
  PixelGeometry(const PinholeCamera& camera, const Isometry3d& T_map_optical, double max_range_m);

  const octomap::point3d& origin() const { return origin_; }
  // Classifies pixel (u, v) with depth d and fills its ray; false when the pixel is skipped
  // (counts updated either way). The range test is OcTree::insertPointCloud's
  // (|p - origin| <= max_range_m with octomath's norm()), its square root taken only near the
  // limit.
  bool ray(int u, int v, float d, double nan_clear_range_m, PixelRay* ray,
           PixelCounts* counts) const {
    ray->u = static_cast<std::uint16_t>(u);
    ray->v = static_cast<std::uint16_t>(v);
    if (hasReturn(d)) {
      ray->point_map = point(u, v, d);
      const bool in_range = inRange(ray->point_map);
      ray->kind = in_range ? RayKind::kHit : RayKind::kMaxRange;
      ++(in_range ? counts->hit : counts->max_range);
      return true;
    }
    if (d == INFINITY) {  // REP-118 "too far": nothing within range, a return beyond it
      ray->point_map = CutAtRange(origin_, point(u, v, 1.0f), 2.0 * max_range_m_);
      ray->kind = RayKind::kMaxRange;
      ++counts->max_range;
      return true;
    }
    if (nan_clear_range_m > 0.0 && std::isnan(d)) {
      ray->point_map = CutAtRange(origin_, point(u, v, 1.0f), nan_clear_range_m);
      ray->kind = RayKind::kClear;
      ++counts->cleared;
      return true;
    }
    ++counts->skipped;
    return false;
  }

  static bool hasReturn(float d) { return std::isfinite(d) && d > 0.0f; }
  octomap::point3d point(int u, int v, float d) const {
    const Eigen::Vector3f p = (c0_ * x_per_depth_[u] + row_terms_[v]) * d + t_;
    return octomap::point3d(p.x(), p.y(), p.z());
  }
  bool inRange(const octomap::point3d& p) const {
    const double norm_sq = (p - origin_).norm_sq();
    return norm_sq < range_sq_low_ ||
           (norm_sq <= range_sq_high_ && std::sqrt(norm_sq) <= max_range_m_);
  }

 private:
  Eigen::Vector3f c0_, t_;
  std::vector<float> x_per_depth_;
  std::vector<Eigen::Vector3f> row_terms_;
  octomap::point3d origin_;
  double max_range_m_, range_sq_low_, range_sq_high_;
};

// Every non-skipped pixel of a validated frame as a ray, in pixel order.
void PixelRaysOf(const DepthFrame& frame, const Isometry3d& T_map_optical, double max_range_m,
                 double nan_clear_range_m, std::vector<PixelRay>* rays, PixelCounts* counts);

}  // namespace asu::occupancy
