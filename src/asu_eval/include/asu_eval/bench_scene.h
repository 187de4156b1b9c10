// The scenes of the semantic benchmark (asu_semantic_bench), made exactly like the training scenes
// of the dataset tool (dataset_export.h): the house of a seed with the floor area
// FloorAreaForSeed draws, the survey with the dataset's step and clearance, its start moved into
// the largest free region, the Kinect v1 renderer with the seed's depth noise. A Gazebo world
// (the bookstore) is surveyed the same way.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "asu_sim/survey_trajectory.h"
#include "asu_core/status.h"
#include "asu_fusion/tsdf_volume.h"
#include "asu_eval/dataset_export.h"
#include "asu_sim/house_generator.h"
#include "asu_sim/renderer.h"
#include "asu_sim/robot_physics.h"
#include "asu_sim/scene.h"

namespace asu::semantic {

struct BenchScene {
  sim::Scene scene;
  std::vector<sim::SurveyPose> poses;  // config.frames poses, with config.camera_motion applied
  sim::RenderConfig render;              // Kinect v1, Gaussian depth noise seeded with the seed
  double target_floor_area_m2 = 0.0;     // 0 for worlds
  double start_moved_m = 0.0;            // how far the survey start was moved into free space
  std::vector<std::string> report;       // what the scene loader said
  // Of a Gazebo world's load report (world_loader.h); 0 for houses and scene files.
  int load_skipped = 0;    // models, links or visuals left out
  int load_warnings = 0;   // loaded, but worth a look
  int load_fallbacks = 0;  // visual meshes replaced by collision geometry
};

// The survey of the dataset tool for `config` (frames, step_m, survey_clearance_m) and seed.
sim::SurveyConfig BenchSurveyConfig(const DatasetExportConfig& config, std::uint32_t seed);

// Seed's generated house, as ExportSceneSnapshots makes it for `config` (its area range, frames,
// step and clearance). Errors name the seed.
Status MakeHouseBenchScene(const DatasetExportConfig& config, std::uint32_t seed, BenchScene* out);

// The same with `house` for everything but the floor area fields, which are set as above (the
// held-out-model split passes its model library here).
Status MakeHouseBenchScene(const DatasetExportConfig& config, std::uint32_t seed,
                           const sim::HouseConfig& house, BenchScene* out);

// A scene file (.yaml/.yml, sim::LoadSceneFromRequest) or Gazebo world (.world/.sdf,
// sim::LoadGazeboWorld with the default class map and load options, its report counted into
// load_*), surveyed as a house is, with `seed` for the survey and the depth noise. Errors name
// the path.
Status MakeWorldBenchScene(const std::string& path, const DatasetExportConfig& config,
                           std::uint32_t seed, BenchScene* out);

// Renders every pose of the scene's survey with its renderer settings and integrates depth and
// colour into *volume (the whole scan at once, for tools and tests that need only the result).
// Errors name the frame.
Status FuseWholeSurvey(const BenchScene& scene, fusion::TsdfVolume* volume);

// The same, calling on_frame (when set) with each frame's index, the frame as integrated (depth
// after the sensor model) and its pose after the frame is integrated; its error stops the survey.
using SurveyFrameCallback =
    std::function<Status(int i, const sim::RenderedFrame& frame, const Isometry3d& T_map_optical)>;
Status FuseWholeSurvey(const BenchScene& scene, fusion::TsdfVolume* volume,
                       const SurveyFrameCallback& on_frame);

}  // namespace asu::semantic
