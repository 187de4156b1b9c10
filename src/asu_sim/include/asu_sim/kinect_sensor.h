// The depth sensor behind a Renderer: for the "kinect_v1" noise model, the renderer is built
// noise-free (RendererConfigFor) and KinectSensor turns each of its frames into what a Kinect v1
// reports: dropouts decided on the clean geometry and colour, the axial noise sigma = k * z^2,
// quantisation to the disparity steps, dropped pixels NaN (kinect_artifacts.h). For the other
// models the renderer applies its noise itself and no KinectSensor is needed.
//
//   Renderer renderer(scene, RendererConfigFor(config));
//   std::unique_ptr<KinectSensor> kinect = MakeKinectSensor(config);  // null unless kinect_v1
//   renderer.render(T_map_optical, &frame);
//   if (kinect) kinect->apply(config.camera, &frame);
#pragma once

#include <cstdint>
#include <memory>

#include "asu_sim/depth_noise.h"
#include "asu_sim/kinect_artifacts.h"
#include "asu_sim/renderer.h"

namespace asu::sim {

// True for the noise models whose artefacts are applied outside the renderer (kinect_v1).
bool NeedsKinectSensor(const DepthNoiseConfig& noise);

// The config to build the Renderer with: config itself, or for kinect_v1 with noise model none.
RenderConfig RendererConfigFor(const RenderConfig& config);

class KinectSensor {
 public:
  // noise.model must be kKinectV1 (its kinect_v1 artefacts and kinect_sigma_per_m2 are used).
  // The noise stream is seeded with noise.seed, the dropout stream with a value derived from it.
  explicit KinectSensor(const DepthNoiseConfig& noise);

  // frame must be camera.width_px x camera.height_px, rendered noise-free.
  void apply(const PinholeCamera& camera, RenderedFrame* frame);
  void reseed(std::uint64_t seed);

  const KinectArtifactsStats& lastStats() const { return artifacts_.lastStats(); }

 private:
  DepthNoise noise_;
  KinectArtifacts artifacts_;
};

// A KinectSensor for kinect_v1, else null.
std::unique_ptr<KinectSensor> MakeKinectSensor(const RenderConfig& config);

}  // namespace asu::sim
