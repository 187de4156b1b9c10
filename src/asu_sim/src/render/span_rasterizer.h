// Internal to the renderer: scanline rasterisation of one screen-space triangle into an inverse
// depth buffer (1/z, 0 = nothing, larger = closer) and a buffer of triangle indices.
#pragma once

#include <cstdint>

namespace asu::sim::render_internal {

struct RasterTarget {
  int width_px = 0;
  int height_px = 0;
  float* inv_depth = nullptr;    // width * height, row-major
  std::uint32_t* tri = nullptr;  // width * height, row-major
};

// A vertex in pixel coordinates; pixel (u, v) has its centre at integer (u, v).
struct ScreenPoint {
  double x_px;
  double y_px;
};

// Inverse depth over the image, affine in pixel coordinates because the triangle is planar:
// 1/z(u, v) = a * u + b * v + c. Samples are clamped to [lo, hi], the triangle's own 1/z range,
// so rounding at sliver edges cannot produce depths the triangle does not have.
struct InvDepthPlane {
  double a = 0.0;
  double b = 0.0;
  double c = 0.0;
  float lo = 0.0f;
  float hi = 0.0f;
};

// Covers the pixel centres (x, y) with y_top <= y < y_bottom and x_left <= x < x_right (a
// top-left rule). Each edge's x at a row is computed from its endpoints in y order by the same
// expression whichever triangle it belongs to, so triangles sharing an edge get bit-identical
// spans: no pixel is left out and none is drawn twice.
void RasterizeTriangle(const ScreenPoint* p, const InvDepthPlane& plane, std::uint32_t id,
                       const RasterTarget& target);

}  // namespace asu::sim::render_internal
