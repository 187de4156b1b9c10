// Depth images as the cores consume them: metres along the optical axis (REP-118), row-major,
// width_px x height_px. NaN (no return), +inf (a return beyond the sensor's range), zero and
// negative values carry no surface; each core says what it makes of them. One view type for
// every consumer (fusion, occupancy), one owning buffer for the decoders that fill it
// (asu_ros_common/ros/depth_image_conversions.h for sensor_msgs/Image).
#pragma once

#include <cstddef>
#include <vector>

namespace asu {

// Pixels owned elsewhere (a decoder's buffer, a renderer's frame); the view does not copy them.
struct DepthImageView {
  int width_px = 0;
  int height_px = 0;
  const float* depth_m = nullptr;

  std::size_t size() const { return static_cast<std::size_t>(width_px) * height_px; }
  float at(int u, int v) const { return depth_m[static_cast<std::size_t>(v) * width_px + u]; }
  const float* row(int v) const { return depth_m + static_cast<std::size_t>(v) * width_px; }
};

// Owned pixels, reused across frames by the decoders.
struct DepthImage {
  int width_px = 0;
  int height_px = 0;
  std::vector<float> depth_m;

  DepthImageView view() const { return DepthImageView{width_px, height_px, depth_m.data()}; }
};

}  // namespace asu
