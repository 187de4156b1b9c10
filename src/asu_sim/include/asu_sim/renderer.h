// Z-buffer renderer of a Scene as seen by a pinhole RGB-D camera: RGB (rgb8), depth (metres
// along the optical axis, REP-118), class ids and instance ids per pixel. Depth beyond
// max_depth_m, or nothing seen, is +inf ("too far": no return within the range, so the ray is
// free that far); nearer than min_depth_m is NaN (a Kinect v1 returns nothing there); the noise
// model is applied to finite depths. Deterministic: the same seed and calls give the same images.
//
// A one-thread software z-buffer: the scene is tessellated once into map-frame triangles grouped
// in small clusters with bounding boxes; per frame, clusters outside the view frustum are skipped,
// the rest are moved to the optical frame, clipped at the near plane and scan-converted into an
// inverse-depth buffer plus a triangle index per pixel; one resolve pass then writes depth,
// colour (flat shading, once per triangle per frame), class and instance images. Pixels that see
// nothing are black, +inf, class 0, instance 0. Rendering is two-sided (meshes of any winding show
// from both sides); only the hidden far faces of closed primitives are skipped, which changes no
// pixel.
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
  PinholeCamera camera;  // Kinect v1 defaults
  double min_depth_m = 0.5;
  double max_depth_m = 4.5;
  double near_clip_m = 0.05;  // geometry closer than this is clipped
  DepthNoiseConfig noise;     // Gaussian sigma 0.03 m by default
  int round_segments = 16;    // tessellation of cylinders and spheres
  Status validate() const;    // names the offending field
};

// One rendered frame; all images row-major, width x height.
struct RenderedFrame {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> rgb;           // 3 bytes per pixel, R G B
  std::vector<float> depth_m;              // +inf = too far or nothing, NaN = too close
  std::vector<std::uint16_t> class_id;     // 0 = nothing; set wherever geometry is seen,
                                           // also beyond the depth range
  std::vector<std::uint16_t> instance_id;  // 0 = nothing
};

class Renderer {
 public:
  // Tessellates the scene once; the renderer keeps no reference to the scene. The config must
  // pass validate() (the caller checks it); with an invalid one, frames come out empty (0 x 0).
  // Triangles with non-finite vertices are dropped.
  Renderer(const Scene& scene, const RenderConfig& config);
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  // Renders the view from the camera whose optical frame has pose T_map_optical. Pass the same
  // frame again and again: its buffers are reused, so steady-state rendering allocates nothing.
  // Advances the depth noise stream by one frame.
  void render(const Isometry3d& T_map_optical, RenderedFrame* frame);

  // Restarts the depth noise stream (e.g. when an episode is reset with a new seed).
  void reseedNoise(std::uint64_t seed);

  const RenderConfig& config() const;
  std::size_t numTriangles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asu::sim
