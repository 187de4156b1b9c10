// The Kinect v1 depth artefacts beyond axial noise, applied to a noise-free rendered depth image:
// disparity quantisation and missing returns.
//
// The Kinect v1 measures the disparity d of its projected speckle pattern between projector and
// IR camera in steps of 1/8 pixel; depth is z = f * b / d (f the IR camera's focal length, about
// 580 px, b the 7.5 cm baseline), so the representable depths are z_k = f * b / (k * step) and
// their spacing grows with z^2 (2.9 mm at 1 m, 4.6 cm at 4 m). Returns go missing
//   - in the projector's shadow: the projector sits baseline_m to the camera's right (+x), so a
//     background strip left of every foreground edge, f * b * (1/z_near - 1/z_far) px wide, gets
//     no pattern (an exact per-row occlusion test in projector coordinates; pixels too near to
//     have a depth cast no shadow);
//   - at depth edges: the correlation window straddles two surfaces; pixels within edge_width_px
//     of a disparity jump larger than edge_disparity_jump_px drop with probability edge_dropout;
//   - on glancing surfaces: the pattern smears; the incidence angle comes from the depth image's
//     own normals (central differences), dropout rises linearly in cos(angle) from 0 at
//     glancing_start_deg to glancing_max_dropout at glancing_end_deg and beyond;
//   - on dark surfaces (the RGB luminance stands in for the IR reflectance): dropout rises
//     linearly from 0 at dark_luminance to dark_max_dropout at luminance 0;
//   - anywhere, with probability speckle_dropout.
// Every decision is taken on the clean geometry, before the axial noise, so that the noise does
// not turn flat walls into "edges" or "glancing" surfaces at long range.
#pragma once

#include <cstdint>
#include <vector>

#include "asu_core/pinhole_camera.h"
#include "asu_core/status.h"

namespace asu::sim {

class DepthNoise;

struct KinectArtifactsConfig {
  double baseline_m = 0.075;           // projector to IR camera, along +x of the optical frame
  double disparity_focal_px = 580.0;   // the IR camera's focal length (where d is measured)
  double disparity_step_px = 0.125;    // 1/8 pixel; 0 = no quantisation
  bool projector_shadow = true;
  double edge_disparity_jump_px = 1.0;  // between 4-neighbours (1 px: 2.3 cm at 1 m, 37 at 4)
  int edge_width_px = 2;                // 1 = only the pixels at the jump; 0 = no edge rule
  double edge_dropout = 0.8;            // probability inside the band
  double glancing_start_deg = 72.0;     // incidence angle (between ray and normal)
  double glancing_end_deg = 86.0;
  double glancing_max_dropout = 0.95;
  double dark_luminance = 30.0;  // 0..255 (Rec. 601 luma); 0 = no dark rule
  double dark_max_dropout = 0.8;
  double speckle_dropout = 0.002;
  Status validate() const;  // names the offending field
};

// What apply() did to the last frame (pixels counted once, by the first rule that took them).
struct KinectArtifactsStats {
  std::size_t valid_in = 0;  // finite depths given
  std::size_t shadow = 0;
  std::size_t edge = 0;
  std::size_t glancing = 0;
  std::size_t dark = 0;
  std::size_t speckle = 0;
  std::size_t dropped() const { return shadow + edge + glancing + dark + speckle; }
};

// Seeded like DepthNoise: a splitmix64 stream, one 16-bit uniform per pixel (whether or not the
// pixel is valid), so the same seed and the same sequence of frame sizes give identical images.
class KinectArtifacts {
 public:
  KinectArtifacts(const KinectArtifactsConfig& config, std::uint64_t seed);

  // depth_m: camera.width_px x camera.height_px, metres, NaN = no return, +inf = too far; rgb:
  // 3 bytes per pixel or null (no dark rule). Decides the dropouts on the depth as given, then
  // adds noise (when not null) to the finite depths, quantises them to the disparity steps and
  // sets the dropped pixels to NaN. Too-far pixels stay +inf.
  void apply(const PinholeCamera& camera, float* depth_m, const std::uint8_t* rgb,
             DepthNoise* noise);
  void reseed(std::uint64_t seed);

  const KinectArtifactsConfig& config() const { return config_; }
  const KinectArtifactsStats& lastStats() const { return stats_; }

 private:
  KinectArtifactsConfig config_;
  std::uint64_t state_;
  KinectArtifactsStats stats_;
  std::vector<std::uint8_t> reason_;  // per pixel: 0 kept, else the dropout rule (reused)
  std::vector<std::uint8_t> scratch_;
  std::vector<float> disparity_;  // per pixel (px)
  std::vector<float> column_x_;   // normalised image x of each column
};

// The nearest depth the sensor can report for z_m > 0 (config's disparity steps); z_m itself when
// disparity_step_px is 0. Never more than half a step away on the disparity axis.
float QuantizeKinectDepth(const KinectArtifactsConfig& config, float z_m);

}  // namespace asu::sim
