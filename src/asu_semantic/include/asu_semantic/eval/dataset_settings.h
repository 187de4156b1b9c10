// The sensor settings of a dataset snapshot as meta.json records them ("depth_sensor",
// "pose_error"), and what snapshots written before they were recorded were made with.
#pragma once

#include <nlohmann/json.hpp>

#include "asu_semantic/eval/pose_error.h"
#include "asu_sim/depth_noise.h"

namespace asu::semantic {

// {"model": name, plus the fields that model uses: "sigma_m" (gaussian), "kinect_sigma_per_m2"
// (kinect, kinect_v1), "artifacts": {...} (kinect_v1)}.
nlohmann::json DepthSensorSettingsJson(const sim::DepthNoiseConfig& noise);

// null when disabled, else every field of the config.
nlohmann::json PoseErrorSettingsJson(const PoseErrorConfig& config);

// The values of the settings above that a meta.json without them stands for.
nlohmann::json LegacyDatasetSettings();

}  // namespace asu::semantic
