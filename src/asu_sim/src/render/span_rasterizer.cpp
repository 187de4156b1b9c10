#include "span_rasterizer.h"

#include <algorithm>
#include <cstddef>
#include <utility>

namespace asu::sim::render_internal {

namespace {

// A non-horizontal edge from its upper to its lower end.
struct Edge {
  double x_top;
  double y_top;
  double dx_per_dy;
};

Edge MakeEdge(const ScreenPoint& top, const ScreenPoint& bottom) {
  const double dy = bottom.y_px - top.y_px;
  return Edge{top.x_px, top.y_px, dy > 0.0 ? (bottom.x_px - top.x_px) / dy : 0.0};
}

inline double EdgeX(const Edge& e, double y) { return e.x_top + (y - e.y_top) * e.dx_per_dy; }

// The first integer >= v, clamped to [0, limit]; NaN gives 0. Clamping before the conversion
// keeps far-off vertices (close to the near plane) from overflowing int. For v > 0 truncation is
// floor, and this avoids a libm call per row on CPUs without a rounding instruction.
inline int CeilClamped(double v, int limit) {
  if (!(v > 0.0)) return 0;
  if (v >= limit) return limit;
  const int truncated = static_cast<int>(v);
  return truncated + (truncated < v ? 1 : 0);
}

// The depth test and write of one span, written as selects on masks (both stores unconditional,
// std::min/max for the clamps) so that the compiler vectorises it; with ?: on the stores GCC 12
// does not.
inline void FillSpan(float* __restrict inv_depth, std::uint32_t* __restrict tri, int count,
                     float w_first, float dw_per_px, float w_lo, float w_hi, std::uint32_t id) {
  for (int k = 0; k < count; ++k) {
    const float w = std::min(std::max(w_first + dw_per_px * static_cast<float>(k), w_lo), w_hi);
    const float old = inv_depth[k];
    const std::uint32_t closer = 0u - static_cast<std::uint32_t>(w > old);
    inv_depth[k] = std::max(w, old);
    tri[k] = (id & closer) | (tri[k] & ~closer);
  }
}

}  // namespace

// Most of a frame's time is spent here; an AVX2 clone (8 pixels per step in FillSpan) is picked
// at load time where the CPU has it. Not FMA: contraction could differ between the call sites of
// EdgeX and break the bit-identical shared edges.
#if defined(__GNUC__) && defined(__x86_64__)
__attribute__((target_clones("avx2", "default")))
#endif
void RasterizeTriangle(const ScreenPoint* p, const InvDepthPlane& plane, std::uint32_t id,
                       const RasterTarget& target) {
  const ScreenPoint* p0 = &p[0];
  const ScreenPoint* p1 = &p[1];
  const ScreenPoint* p2 = &p[2];
  if (p1->y_px < p0->y_px) std::swap(p0, p1);
  if (p2->y_px < p1->y_px) std::swap(p1, p2);
  if (p1->y_px < p0->y_px) std::swap(p0, p1);
  if (!(p2->y_px > p0->y_px)) return;  // no height (or NaN)

  const int row_begin = CeilClamped(p0->y_px, target.height_px);
  const int row_end = CeilClamped(p2->y_px, target.height_px);
  if (row_begin >= row_end) return;

  // Edges with equal end heights are never evaluated: rows y < y1 use 0-1, rows y >= y1 use 1-2.
  const Edge long_edge = MakeEdge(*p0, *p2);
  const Edge upper_edge = MakeEdge(*p0, *p1);
  const Edge lower_edge = MakeEdge(*p1, *p2);
  const double y1 = p1->y_px;
  const float dw_per_px = static_cast<float>(plane.a);

  for (int row = row_begin; row < row_end; ++row) {
    const double y = row;
    const double x_long = EdgeX(long_edge, y);
    const double x_short = y < y1 ? EdgeX(upper_edge, y) : EdgeX(lower_edge, y);
    const int x_begin = CeilClamped(std::min(x_long, x_short), target.width_px);
    const int x_end = CeilClamped(std::max(x_long, x_short), target.width_px);
    if (x_begin >= x_end) continue;
    // 1/z at the span's first pixel in double, then small float steps: well conditioned even
    // where a * u and b * v + c are large and cancel.
    const float w_first = static_cast<float>(plane.a * x_begin + plane.b * y + plane.c);
    const std::size_t offset = static_cast<std::size_t>(row) * target.width_px + x_begin;
    FillSpan(target.inv_depth + offset, target.tri + offset, x_end - x_begin, w_first, dw_per_px,
             plane.lo, plane.hi, id);
  }
}

}  // namespace asu::sim::render_internal
