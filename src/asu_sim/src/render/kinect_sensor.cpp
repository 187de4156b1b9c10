#include "asu_sim/kinect_sensor.h"

namespace asu::sim {

namespace {

// The dropout stream must not replay the noise stream of the same seed.
std::uint64_t DropoutSeed(std::uint64_t seed) { return seed ^ 0x4B696E6563745631ull; }

}  // namespace

bool NeedsKinectSensor(const DepthNoiseConfig& noise) {
  return noise.model == DepthNoiseModel::kKinectV1;
}

RenderConfig RendererConfigFor(const RenderConfig& config) {
  RenderConfig out = config;
  if (NeedsKinectSensor(config.noise)) out.noise.model = DepthNoiseModel::kNone;
  return out;
}

KinectSensor::KinectSensor(const DepthNoiseConfig& noise)
    : noise_(noise), artifacts_(noise.kinect_v1, DropoutSeed(noise.seed)) {}

void KinectSensor::apply(const PinholeCamera& camera, RenderedFrame* frame) {
  if (frame->width_px != camera.width_px || frame->height_px != camera.height_px ||
      frame->depth_m.size() != static_cast<std::size_t>(camera.width_px) * camera.height_px) {
    return;  // an empty frame from an invalid render config: nothing to do
  }
  const bool has_rgb = frame->rgb.size() == 3 * frame->depth_m.size();
  artifacts_.apply(camera, frame->depth_m.data(), has_rgb ? frame->rgb.data() : nullptr, &noise_);
}

void KinectSensor::reseed(std::uint64_t seed) {
  noise_.reseed(seed);
  artifacts_.reseed(DropoutSeed(seed));
}

std::unique_ptr<KinectSensor> MakeKinectSensor(const RenderConfig& config) {
  if (!NeedsKinectSensor(config.noise)) return nullptr;
  return std::make_unique<KinectSensor>(config.noise);
}

}  // namespace asu::sim
