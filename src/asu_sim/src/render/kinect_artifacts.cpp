#include "asu_sim/kinect_artifacts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "asu_sim/depth_noise.h"
#include "splitmix64.h"

namespace asu::sim {

namespace {

enum Reason : std::uint8_t { kKept = 0, kShadow, kEdge, kGlancing, kDark, kSpeckle };

constexpr double kDegToRad = M_PI / 180.0;
constexpr float kInf = std::numeric_limits<float>::infinity();

bool IsReturn(float z_m) { return z_m > 0.0f && z_m < kInf; }  // false for NaN too

Status CheckProbability(double p, const char* field) {
  if (!(p >= 0.0 && p <= 1.0)) return Status::Error(std::string(field) + " must be in [0, 1]");
  return Status::Ok();
}

// Disparity (px) of each pixel: 0 for too far (+inf), +inf for too near (NaN): both differ from
// any surface in range by many pixels, so for the edge rule the rim of a hole is an edge.
void ComputeDisparity(const KinectArtifactsConfig& config, const float* depth_m, std::size_t n,
                      float* disparity_px) {
  const float fb = static_cast<float>(config.disparity_focal_px * config.baseline_m);
  for (std::size_t i = 0; i < n; ++i) {
    const float z = depth_m[i];
    disparity_px[i] = IsReturn(z) ? fb / z : (z == kInf ? 0.0f : kInf);
  }
}

// Marks the background pixels the projector (baseline_m to the right of the camera) cannot
// light. Projector column of pixel u at depth z: u - fx * b / z (fx the image's focal length;
// the disparity is the IR camera's, hence the scale). Scanning a row from the right, a visible
// surface has strictly falling projector columns; a pixel whose projector column lies beyond
// the smallest one seen to its right is hidden from the projector by that point.
void MarkShadow(const PinholeCamera& camera, const KinectArtifactsConfig& config,
                const float* depth_m, const float* disparity_px, std::uint8_t* reason) {
  const int w = camera.width_px, h = camera.height_px;
  const float scale = static_cast<float>(camera.fx_px / config.disparity_focal_px);
  for (int v = 0; v < h; ++v) {
    const std::size_t row = static_cast<std::size_t>(v) * w;
    float min_column = kInf;
    for (int u = w - 1; u >= 0; --u) {
      if (!IsReturn(depth_m[row + u])) continue;
      const float column = static_cast<float>(u) - scale * disparity_px[row + u];
      if (column > min_column) {
        reason[row + u] = kShadow;
      } else {
        min_column = column;
      }
    }
  }
}

// Disparity jumps between 4-neighbours: right[i] between i and i + 1, down[i] between i and
// i + w; 0 past the image border. |a - b| > jump is false for inf - inf (NaN): two holes side
// by side make no edge.
void MarkJumps(int w, int h, const float* disparity_px, float jump_px, std::uint8_t* right,
               std::uint8_t* down) {
  for (int v = 0; v < h; ++v) {
    const std::size_t row = static_cast<std::size_t>(v) * w;
    const float* d = disparity_px + row;
    for (int u = 0; u + 1 < w; ++u) right[row + u] = std::abs(d[u] - d[u + 1]) > jump_px;
    right[row + w - 1] = 0;
    if (v + 1 < h) {
      for (int u = 0; u < w; ++u) down[row + u] = std::abs(d[u] - d[u + w]) > jump_px;
    } else {
      std::fill(down + row, down + row + w, 0);
    }
  }
}

// Edge band: the pixels on either side of a jump, grown by (width - 1) px (a square).
void MarkEdgeBand(int w, int h, const std::uint8_t* right, const std::uint8_t* down,
                  int width_px, std::uint8_t* band, std::uint8_t* tmp) {
  for (int v = 0; v < h; ++v) {
    const std::size_t row = static_cast<std::size_t>(v) * w;
    for (int u = 0; u < w; ++u) band[row + u] = right[row + u] | down[row + u];
    for (int u = 1; u < w; ++u) band[row + u] |= right[row + u - 1];
    if (v > 0) {
      for (int u = 0; u < w; ++u) band[row + u] |= down[row - w + u];
    }
  }
  const int r = width_px - 1;
  if (r <= 0) return;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  std::copy(band, band + n, tmp);
  for (int v = 0; v < h; ++v) {  // along the rows into tmp
    const std::uint8_t* in = band + static_cast<std::size_t>(v) * w;
    std::uint8_t* out = tmp + static_cast<std::size_t>(v) * w;
    for (int k = 1; k <= r && k < w; ++k) {
      for (int u = k; u < w; ++u) out[u] |= in[u - k];
      for (int u = 0; u + k < w; ++u) out[u] |= in[u + k];
    }
  }
  std::copy(tmp, tmp + n, band);
  for (int v = 0; v < h; ++v) {  // along the columns back into band
    std::uint8_t* out = band + static_cast<std::size_t>(v) * w;
    for (int k = 1; k <= r; ++k) {
      if (v - k >= 0) {
        const std::uint8_t* in = tmp + static_cast<std::size_t>(v - k) * w;
        for (int u = 0; u < w; ++u) out[u] |= in[u];
      }
      if (v + k < h) {
        const std::uint8_t* in = tmp + static_cast<std::size_t>(v + k) * w;
        for (int u = 0; u < w; ++u) out[u] |= in[u];
      }
    }
  }
}

// Linear ramp: 0 at or above `start`, `top` at or below `end` (start > end).
inline float FallingRamp(float x, float start, float end, float top) {
  if (x >= start) return 0.0f;
  if (x <= end) return top;
  return top * (start - x) / (start - end);
}

}  // namespace

Status KinectArtifactsConfig::validate() const {
  if (!(baseline_m > 0.0 && baseline_m <= 1.0)) return Status::Error("baseline_m must be in (0, 1]");
  if (!(disparity_focal_px > 0.0 && disparity_focal_px <= 1e5)) {
    return Status::Error("disparity_focal_px must be in (0, 1e5]");
  }
  if (!(disparity_step_px >= 0.0 && disparity_step_px <= 10.0)) {
    return Status::Error("disparity_step_px must be in [0, 10] (0 = no quantisation)");
  }
  if (!(edge_disparity_jump_px > 0.0) || !std::isfinite(edge_disparity_jump_px)) {
    return Status::Error("edge_disparity_jump_px must be positive and finite");
  }
  if (edge_width_px < 0 || edge_width_px > 10) {
    return Status::Error("edge_width_px must be in [0, 10] (0 = no edge rule)");
  }
  if (!(glancing_start_deg >= 0.0 && glancing_start_deg < glancing_end_deg &&
        glancing_end_deg <= 90.0)) {
    return Status::Error("glancing_start_deg, glancing_end_deg must satisfy 0 <= start < end <= 90");
  }
  if (!(dark_luminance >= 0.0 && dark_luminance <= 255.0)) {
    return Status::Error("dark_luminance must be in [0, 255] (0 = no dark rule)");
  }
  for (const auto& [p, name] :
       {std::pair<double, const char*>{edge_dropout, "edge_dropout"},
        {glancing_max_dropout, "glancing_max_dropout"},
        {dark_max_dropout, "dark_max_dropout"},
        {speckle_dropout, "speckle_dropout"}}) {
    if (Status s = CheckProbability(p, name); !s.ok()) return s;
  }
  return Status::Ok();
}

float QuantizeKinectDepth(const KinectArtifactsConfig& config, float z_m) {
  if (config.disparity_step_px <= 0.0) return z_m;
  // Depth in disparity steps: z = c / k for integer k, c = f * b / step.
  const float c =
      static_cast<float>(config.disparity_focal_px * config.baseline_m / config.disparity_step_px);
  const float k = std::max(1.0f, std::nearbyint(c / z_m));
  return c / k;
}

KinectArtifacts::KinectArtifacts(const KinectArtifactsConfig& config, std::uint64_t seed)
    : config_(config), state_(0) {
  reseed(seed);
}

void KinectArtifacts::reseed(std::uint64_t seed) { state_ = SplitMixStateForSeed(seed); }

void KinectArtifacts::apply(const PinholeCamera& camera, float* depth_m, const std::uint8_t* rgb,
                            DepthNoise* noise) {
  const int w = camera.width_px, h = camera.height_px;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  stats_ = KinectArtifactsStats();
  reason_.assign(n, kKept);
  disparity_.resize(n);
  float* disparity = disparity_.data();
  // scratch: jumps right and down, edge band, dilation buffer.
  scratch_.resize(4 * n);
  std::uint8_t* right = scratch_.data();
  std::uint8_t* down = right + n;
  std::uint8_t* band = down + n;
  std::uint8_t* tmp = band + n;

  ComputeDisparity(config_, depth_m, n, disparity);
  if (config_.projector_shadow) MarkShadow(camera, config_, depth_m, disparity, reason_.data());
  const float jump_px = static_cast<float>(config_.edge_disparity_jump_px);
  MarkJumps(w, h, disparity, jump_px, right, down);
  if (config_.edge_width_px > 0) {
    MarkEdgeBand(w, h, right, down, config_.edge_width_px, band, tmp);
  } else {
    std::fill(band, band + n, 0);
  }

  const float cos_start = static_cast<float>(std::cos(config_.glancing_start_deg * kDegToRad));
  const float cos_end = static_cast<float>(std::cos(config_.glancing_end_deg * kDegToRad));
  const float cos_start_sq = cos_start * cos_start;
  const float glancing_top = static_cast<float>(config_.glancing_max_dropout);
  const float dark_start = static_cast<float>(config_.dark_luminance);
  const float dark_top = static_cast<float>(config_.dark_max_dropout);
  const float edge_p = static_cast<float>(config_.edge_dropout);
  const float speckle_p = static_cast<float>(config_.speckle_dropout);
  const float fx = static_cast<float>(camera.fx_px), fy = static_cast<float>(camera.fy_px);
  const float cx = static_cast<float>(camera.cx_px), cy = static_cast<float>(camera.cy_px);
  const bool dark_rule = rgb != nullptr && dark_start > 0.0f && dark_top > 0.0f;
  const bool glancing_rule = glancing_top > 0.0f;
  const std::size_t wz = static_cast<std::size_t>(w);
  column_x_.resize(w);
  for (int u = 0; u < w; ++u) column_x_[u] = (static_cast<float>(u) - cx) / fx;

  std::uint64_t bits = 0;
  for (int v = 0; v < h; ++v) {
    const float y = (static_cast<float>(v) - cy) / fy;  // normalised image coordinates
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      if ((i & 3) == 0) bits = SplitMix64(&state_);
      const float q = static_cast<float>(bits & 0xffff) * (1.0f / 65536.0f);  // [0, 1)
      bits >>= 16;
      const float z = depth_m[i];
      if (!IsReturn(z)) continue;
      ++stats_.valid_in;
      if (reason_[i] != kKept) continue;  // shadow
      const float p_edge = band[i] ? edge_p : 0.0f;
      float p_glancing = 0.0f;
      if (glancing_rule) {
        // The incidence angle. With P = z (x, y, 1) and gu = fx dz/du, gv = fy dz/dv (central
        // differences where both neighbours are on this surface, else one-sided), the normal
        // is n = (-gu, -gv, x gu + y gv + z), and n . (x, y, 1) = z exactly.
        // A neighbour counts when it is a return on the same surface (no jump between).
        const std::size_t l = u > 0 && !right[i - 1] && IsReturn(depth_m[i - 1]) ? i - 1 : i;
        const std::size_t r = u + 1 < w && !right[i] && IsReturn(depth_m[i + 1]) ? i + 1 : i;
        const std::size_t t = v > 0 && !down[i - wz] && IsReturn(depth_m[i - wz]) ? i - wz : i;
        const std::size_t b = v + 1 < h && !down[i] && IsReturn(depth_m[i + wz]) ? i + wz : i;
        if (l != r && t != b) {
          const float x = column_x_[u];
          // r - l is 1 or 2 pixels, (b - t) / w too.
          const float gu = fx * (depth_m[r] - depth_m[l]) * (r - l == 2 ? 0.5f : 1.0f);
          const float gv = fy * (depth_m[b] - depth_m[t]) * (b - t == 2 * wz ? 0.5f : 1.0f);
          const float nz = x * gu + y * gv + z;
          const float norms_sq = (gu * gu + gv * gv + nz * nz) * (x * x + y * y + 1.0f);
          if (z * z < cos_start_sq * norms_sq) {  // beyond glancing_start_deg
            p_glancing = FallingRamp(z / std::sqrt(norms_sq), cos_start, cos_end, glancing_top);
          }
        }
      }
      float p_dark = 0.0f;
      if (dark_rule) {
        const std::uint8_t* c = rgb + 3 * i;
        const float luma = 0.299f * c[0] + 0.587f * c[1] + 0.114f * c[2];
        p_dark = FallingRamp(luma, dark_start, 0.0f, dark_top);
      }
      // The rules in order; the first whose cumulative probability exceeds q takes the pixel.
      float keep = 1.0f - p_edge;  // probability that no rule so far took the pixel
      if (q < 1.0f - keep) {
        reason_[i] = kEdge;
        continue;
      }
      keep *= 1.0f - p_glancing;
      if (q < 1.0f - keep) {
        reason_[i] = kGlancing;
        continue;
      }
      keep *= 1.0f - p_dark;
      if (q < 1.0f - keep) {
        reason_[i] = kDark;
        continue;
      }
      keep *= 1.0f - speckle_p;
      if (q < 1.0f - keep) reason_[i] = kSpeckle;
    }
  }

  if (noise != nullptr) noise->apply(depth_m, n);
  std::size_t counts[kSpeckle + 1] = {};
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t why = reason_[i];
    if (why != kKept) {
      ++counts[why];
      depth_m[i] = std::numeric_limits<float>::quiet_NaN();
    } else if (std::isfinite(depth_m[i])) {
      // The noise may push a depth just above 0 below it: no return.
      depth_m[i] = depth_m[i] > 0.0f ? QuantizeKinectDepth(config_, depth_m[i])
                                     : std::numeric_limits<float>::quiet_NaN();
    }
  }
  stats_.shadow = counts[kShadow];
  stats_.edge = counts[kEdge];
  stats_.glancing = counts[kGlancing];
  stats_.dark = counts[kDark];
  stats_.speckle = counts[kSpeckle];
}

}  // namespace asu::sim
