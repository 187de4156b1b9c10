#include "asu_occupancy/depth_frame.h"

#include <string>

namespace asu::occupancy {

Status DepthFrame::validate() const {
  if (Status s = camera.validate(); !s.ok()) return Status::Error("camera: " + s.message());
  if (depth.depth_m == nullptr) return Status::Error("depth image has no pixels");
  if (depth.width_px != camera.width_px || depth.height_px != camera.height_px) {
    return Status::Error("depth image is " + std::to_string(depth.width_px) + "x" +
                         std::to_string(depth.height_px) + ", the camera " +
                         std::to_string(camera.width_px) + "x" +
                         std::to_string(camera.height_px));
  }
  return Status::Ok();
}

octomap::point3d SensorOriginOf(const Isometry3d& T_map_optical) {
  const Vector3d& t = T_map_optical.translation();
  return octomap::point3d(static_cast<float>(t.x()), static_cast<float>(t.y()),
                          static_cast<float>(t.z()));
}

PixelGeometry::PixelGeometry(const PinholeCamera& camera, const Isometry3d& T_map_optical,
                             double max_range_m)
    : c0_(T_map_optical.linear().col(0).cast<float>()),
      t_(T_map_optical.translation().cast<float>()),
      x_per_depth_(camera.width_px),
      row_terms_(camera.height_px),
      origin_(SensorOriginOf(T_map_optical)),
      max_range_m_(max_range_m),
      // A band around the limit where only the square root decides (a relative error of 1e-9
      // is far above double rounding of the squared norm).
      range_sq_low_(max_range_m * max_range_m * (1.0 - 1e-9)),
      range_sq_high_(max_range_m * max_range_m * (1.0 + 1e-9)) {
  const Eigen::Vector3d c1 = T_map_optical.linear().col(1), c2 = T_map_optical.linear().col(2);
  for (int u = 0; u < camera.width_px; ++u) {
    x_per_depth_[u] = static_cast<float>((u - camera.cx_px) / camera.fx_px);
  }
  for (int v = 0; v < camera.height_px; ++v) {
    row_terms_[v] = (c1 * ((v - camera.cy_px) / camera.fy_px) + c2).cast<float>();
  }
}

void PixelRaysOf(const DepthFrame& frame, const Isometry3d& T_map_optical, double max_range_m,
                 double nan_clear_range_m, std::vector<PixelRay>* rays, PixelCounts* counts) {
  rays->clear();
  *counts = PixelCounts();
  const PixelGeometry geometry(frame.camera, T_map_optical, max_range_m);
  rays->reserve(frame.depth.size());
  PixelRay ray;
  const int w = frame.camera.width_px;
  for (int v = 0; v < frame.camera.height_px; ++v) {
    for (int u = 0; u < w; ++u) {
      if (geometry.ray(u, v, frame.depth.at(u, v), nan_clear_range_m, &ray, counts)) {
        rays->push_back(ray);
      }
    }
  }
}

}  // namespace asu::occupancy
