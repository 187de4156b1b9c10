// The sensor and house settings of a dataset snapshot as meta.json records them ("depth_sensor",
// "pose_error", "house_style", "model_library"), and what snapshots written before they were
// recorded were made with.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "asu_core/status.h"
#include "asu_eval/dataset_export.h"
#include "asu_eval/pose_error.h"
#include "asu_sim/depth_noise.h"
#include "asu_sim/model_library.h"

namespace asu::semantic {

// {"model": name, plus the fields that model uses: "sigma_m" (gaussian), "kinect_sigma_per_m2"
// (kinect, kinect_v1), "artifacts": {...} (kinect_v1)}.
nlohmann::json DepthSensorSettingsJson(const sim::DepthNoiseConfig& noise);

// null when disabled, else every field of the config.
nlohmann::json PoseErrorSettingsJson(const PoseErrorConfig& config);

// null for the survey's camera, else every field of the hand-held motion.
nlohmann::json CameraMotionSettingsJson(const CameraMotionConfig& config);
// null without a library (or with fraction 0: the houses are those without), else
// {"fraction": f, "models": {name: class, ...}} (names sorted).
nlohmann::json ModelLibrarySettingsJson(const sim::ModelLibrary* library, double fraction);

// The values of the settings above that a meta.json without them stands for.
nlohmann::json LegacyDatasetSettings();

// Every setting a snapshot depends on (seed, split, survey, sensor, houses): an existing
// snapshot must match them to be reused.
nlohmann::json DatasetSettingsJson(const DatasetExportConfig& config, std::uint32_t seed);

// Ok with *exists = false when dir has no meta.json; an error (naming the setting) when it has
// one made with other settings (a setting it lacks counts as its LegacyDatasetSettings() value).
// On a match, stats gets the recorded num_blocks and num_target_voxels.
Status CheckExistingSnapshot(const std::string& dir, const nlohmann::json& settings, bool* exists,
                             SnapshotStats* stats);

}  // namespace asu::semantic
