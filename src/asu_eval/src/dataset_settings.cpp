#include "asu_eval/dataset_settings.h"

#include <filesystem>
#include <fstream>

namespace asu::semantic {

namespace fs = std::filesystem;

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

nlohmann::json ModelLibrarySettingsJson(const sim::ModelLibrary* library, double fraction) {
  if (library == nullptr || library->models.empty() || fraction <= 0.0) return nullptr;
  nlohmann::json models = nlohmann::json::object();  // keys sorted
  for (const sim::LibraryModel& m : library->models) models[m.name] = ClassName(m.class_id);
  return {{"fraction", fraction}, {"models", models}};
}

// The export before these settings were recorded: gaussian noise of 0.03 m, fusion at the truth,
// classic houses without a library.
nlohmann::json CameraMotionSettingsJson(const CameraMotionConfig& c) {
  if (!c.handheld) return nullptr;
  return {{"model", CameraMotionName(c)},
          {"pitch_mean_deg", c.pitch_mean_deg},
          {"pitch_sigma_deg", c.pitch_sigma_deg},
          {"pitch_min_deg", c.pitch_min_deg},
          {"pitch_max_deg", c.pitch_max_deg},
          {"roll_sigma_deg", c.roll_sigma_deg},
          {"roll_max_deg", c.roll_max_deg},
          {"height_mean_m", c.height_mean_m},
          {"height_sigma_m", c.height_sigma_m},
          {"height_min_m", c.height_min_m},
          {"height_max_m", c.height_max_m},
          {"correlation_frames", c.correlation_frames}};
}

nlohmann::json LegacyDatasetSettings() {
  sim::DepthNoiseConfig gaussian;
  gaussian.model = sim::DepthNoiseModel::kGaussian;
  gaussian.sigma_m = 0.03;
  return {{"depth_sensor", DepthSensorSettingsJson(gaussian)},
          {"pose_error", nullptr},
          {"camera_motion", nullptr},
          {"house_style", "classic"},
          {"model_library", nullptr}};
}

nlohmann::json DatasetSettingsJson(const DatasetExportConfig& config, std::uint32_t seed) {
  return {{"format", kDatasetFormat},
          {"seed", seed},
          {"split", config.split},
          {"trajectory_frames", config.frames},
          {"step_m", config.step_m},
          {"area_min_m2", config.area_min_m2},
          {"area_max_m2", config.area_max_m2},
          {"survey_clearance_m", config.survey_clearance_m},
          {"depth_sensor", DepthSensorSettingsJson(config.noise)},
          {"pose_error", PoseErrorSettingsJson(config.pose_error)},
          {"camera_motion", CameraMotionSettingsJson(config.camera_motion)},
          {"house_style", sim::HouseStyleName(config.house_style)},
          {"model_library", ModelLibrarySettingsJson(config.model_library.get(),
                                                     config.library_fraction)}};
}

Status CheckExistingSnapshot(const std::string& dir, const nlohmann::json& settings, bool* exists,
                     SnapshotStats* stats) {
  const fs::path meta_path = fs::path(dir) / "meta.json";
  std::error_code ec;
  *exists = fs::exists(meta_path, ec);
  if (!*exists) return Status::Ok();
  nlohmann::json meta;
  try {
    std::ifstream in(meta_path);
    in >> meta;
  } catch (const std::exception& e) {
    return Status::Error(meta_path.string() + ": unreadable (" + e.what() +
                         "); delete the folder to rewrite it");
  }
  const nlohmann::json legacy = LegacyDatasetSettings();
  for (auto it = settings.begin(); it != settings.end(); ++it) {
    const bool recorded = meta.contains(it.key());
    if (!recorded && legacy.contains(it.key()) && legacy[it.key()] == it.value()) continue;
    if (!recorded || meta[it.key()] != it.value()) {
      return Status::Error(meta_path.string() + ": made with " + it.key() + " = " +
                           (recorded ? meta[it.key()].dump()
                                     : legacy.contains(it.key()) ? legacy[it.key()].dump()
                                                                 : "(none)") +
                           ", not " + it.value().dump() + "; use another --out or delete it");
    }
  }
  stats->num_blocks = meta.value("num_blocks", std::size_t{0});
  stats->target_voxels = meta.value("num_target_voxels", std::size_t{0});
  return Status::Ok();
}

}  // namespace asu::semantic
