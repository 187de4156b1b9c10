// Z-buffer renderer of a Scene as seen by a pinhole RGB-D camera: RGB (rgb8), depth (metres
// along the optical axis, NaN where invalid, REP-118), class ids and instance ids per pixel.
// Depth outside [min_depth_m, max_depth_m] is invalid (NaN) like a Kinect v1; the noise model
// is applied to valid depths. Deterministic: the same seed and calls give the same images.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "asu_core/pinhole_camera.h"
#include "asu_core/status.h"
#include "asu_sim/depth_noise.h"
#include "asu_sim/scene.h"

namespace asu::sim {

struct RenderConfig {
  PinholeCamera camera;          // Kinect v1 defaults
  double min_depth_m = 0.5;
  double max_depth_m = 4.5;
  double near_clip_m = 0.05;     // geometry closer than this is clipped
  DepthNoiseConfig noise;        // Gaussian sigma 0.03 m by default
  int round_segments = 16;       // tessellation of cylinders and spheres
  Status validate() const;       // names the offending field
};

// One rendered frame; all images row-major, width x height.
struct RenderedFrame {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> rgb;           // 3 bytes per pixel, R G B
  std::vector<float> depth_m;              // NaN = no valid return
  std::vector<std::uint16_t> class_id;     // 0 = nothing; set wherever geometry is seen,
                                           // also beyond the depth range
  std::vector<std::uint16_t> instance_id;  // 0 = nothing
};

class Renderer {
 public:
  // Tessellates the scene once; the renderer keeps no reference to the scene.
  Renderer(const Scene& scene, const RenderConfig& config);
  ~Renderer();

  // Renders the view from the camera whose optical frame has pose T_map_optical.
  void render(const Isometry3d& T_map_optical, RenderedFrame* frame);

  const RenderConfig& config() const;
  std::size_t numTriangles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asu::sim
