#include "asu_semantic/eval/dataset_settings.h"

namespace asu::semantic {

// The depth sensor's settings that shape the data (those of the other models left out).
nlohmann::json DepthSensorSettingsJson(const sim::DepthNoiseConfig& noise) {
  nlohmann::json j = {{"model", sim::DepthNoiseModelName(noise.model)}};
  if (noise.model == sim::DepthNoiseModel::kGaussian) j["sigma_m"] = noise.sigma_m;
  if (noise.model == sim::DepthNoiseModel::kKinect ||
      noise.model == sim::DepthNoiseModel::kKinectV1) {
    j["kinect_sigma_per_m2"] = noise.kinect_sigma_per_m2;
  }
  if (noise.model == sim::DepthNoiseModel::kKinectV1) {
    const sim::KinectArtifactsConfig& a = noise.kinect_v1;
    j["artifacts"] = {{"baseline_m", a.baseline_m},
                      {"disparity_focal_px", a.disparity_focal_px},
                      {"disparity_step_px", a.disparity_step_px},
                      {"projector_shadow", a.projector_shadow},
                      {"edge_disparity_jump_px", a.edge_disparity_jump_px},
                      {"edge_width_px", a.edge_width_px},
                      {"edge_dropout", a.edge_dropout},
                      {"glancing_start_deg", a.glancing_start_deg},
                      {"glancing_end_deg", a.glancing_end_deg},
                      {"glancing_max_dropout", a.glancing_max_dropout},
                      {"dark_luminance", a.dark_luminance},
                      {"dark_max_dropout", a.dark_max_dropout},
                      {"speckle_dropout", a.speckle_dropout}};
  }
  return j;
}

nlohmann::json PoseErrorSettingsJson(const PoseErrorConfig& c) {
  if (!c.enabled()) return nullptr;
  return {{"translation_sigma_m", c.translation_sigma_m},
          {"vertical_sigma_m", c.vertical_sigma_m},
          {"yaw_sigma_deg", c.yaw_sigma_deg},
          {"roll_pitch_sigma_deg", c.roll_pitch_sigma_deg},
          {"correlation_frames", c.correlation_frames},
          {"bound_sigmas", c.bound_sigmas}};
}

// The export before these settings were recorded: gaussian noise of 0.03 m, fusion at the truth.
nlohmann::json LegacyDatasetSettings() {
  sim::DepthNoiseConfig gaussian;
  gaussian.model = sim::DepthNoiseModel::kGaussian;
  gaussian.sigma_m = 0.03;
  return {{"depth_sensor", DepthSensorSettingsJson(gaussian)}, {"pose_error", nullptr}};
}

}  // namespace asu::semantic
