// The training dataset of the semantic network: for one seed, a generated house (varied style by
// default, optionally with library furniture) is surveyed with the simulated Kinect (by default
// the full Kinect v1 model: axial noise, disparity steps and missing returns) and fused into a
// TSDF volume from poses with a drifting localisation error; at chosen frame counts (the partial
// volumes the robot meets online) the whole volume is written with the ground-truth targets of
// its surface voxels (label_targets.h) as one snapshot folder:
//   <out_dir>/<split>/s<seed>_f<frames>/
//     blocks.npy   int32  (K, 3)          block indices (x, y, z), sorted lexicographically
//     tsdf.npy     int8   (K, 8, 8, 8)    [z][y][x]; -128 unobserved (weight 0), else
//                                         round(clamp(tsdf_m / truncation_m, -1, 1) * 127)
//     rgb.npy      uint8  (K, 8, 8, 8, 3) voxel colour (0 where unobserved)
//     target.npy   uint8  (K, 8, 8, 8)    target class (255 = none)
//     instance.npy uint16 (K, 8, 8, 8)    target instance (0 = none)
//     meta.json    the settings and counts ("format": 1; dataset_settings.h)
// A snapshot is written into a hidden temporary folder and renamed when complete, so a folder
// with meta.json is always whole; existing snapshots are skipped (the export resumes). The same
// seed and config give byte-identical files.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "asu_sim/survey_trajectory.h"
#include "asu_core/status.h"
#include "asu_fusion/tsdf_volume.h"
#include "asu_eval/label_targets.h"
#include "asu_eval/camera_motion.h"
#include "asu_eval/pose_error.h"
#include "asu_sim/depth_noise.h"
#include "asu_sim/house_generator.h"
#include "asu_sim/model_library.h"
#include "asu_sim/renderer.h"
#include "asu_sim/robot_physics.h"
#include "asu_sim/scene.h"

namespace asu::semantic {

constexpr int kDatasetFormat = 1;
constexpr std::int8_t kUnobservedTsdfCode = -128;

// The dataset's default sensor: kinect_v1 with its default artefacts.
sim::DepthNoiseConfig DatasetDefaultNoise();

struct DatasetExportConfig {
  std::string out_dir;  // snapshots go to out_dir/split/
  std::string split = "train";
  int frames = 900;                                      // survey trajectory length
  std::vector<int> snapshot_frames{150, 300, 600, 900};  // ascending, each in [1, frames]
  double area_min_m2 = 60.0;  // target floor area drawn uniformly in [min, max] from the seed
  double area_max_m2 = 250.0;
  double step_m = 0.1;  // survey: distance driven between frames
  // Survey: the margin kept from obstacles beyond the robot's radius. The house generator's own
  // path clearance, not the survey's default (0.35 m): 1 m doorways pass a robot of radius
  // 0.2 m only with a margin below 0.3 m, and a survey confined to one room is not what the
  // robot meets exploring a house.
  double survey_clearance_m = sim::HouseConfig().clearance_m;
  // The sensor: the depth noise model and its settings (the seed is the house seed's). meta.json
  // records them; snapshots from before they were recorded count as gaussian 0.03 m, no pose
  // error (what the export did then).
  sim::DepthNoiseConfig noise = DatasetDefaultNoise();
  // The pose fusion is given: the true pose plus this drifting error (disabled when every sigma
  // is 0); the frames are rendered at the true pose.
  PoseErrorConfig pose_error;
  // The camera: the survey robot's as it is, or turned into a hand-held camera's
  // (camera_motion.h: looking down, varying height, a little roll). meta.json records it;
  // snapshots from before count as the survey's.
  CameraMotionConfig camera_motion;
  // The houses: their style, and furniture from a library of Gazebo model folders
  // (asu_sim/model_library_loader.h) swapped in for library_fraction of the pieces of the
  // classes it has. meta.json records the style and the names of the models loaded; snapshots
  // from before count as classic without a library.
  sim::HouseStyle house_style = sim::HouseStyle::kVaried;
  std::string model_library_dir;             // empty: no library
  std::vector<std::string> library_include;  // model folder globs; empty: every model
  std::vector<std::string> library_exclude;  // model folder globs left out
  double library_fraction = sim::HouseConfig().library_fraction;
  // The library loaded from model_library_dir (LoadDatasetModelLibrary, once per process);
  // when null with model_library_dir set, ExportSceneSnapshots loads it itself for each call.
  std::shared_ptr<const sim::ModelLibrary> model_library;
  Status validate() const;  // names the offending field ("noise.", "pose_error." prefixes)
};

// Loads config->model_library from config->model_library_dir with its include/exclude filters
// (the built-in class map). Errors name the folder; warnings (may be null) list skipped folders.
Status LoadDatasetModelLibrary(DatasetExportConfig* config, std::vector<std::string>* warnings);

// The pieces of the survey ExportSceneSnapshots runs, for code that must reproduce its volumes
// (the benchmark's house scenes): seed's house config (area from FloorAreaForSeed, style,
// library), its render config (config.noise seeded with seed; build the Renderer with
// sim::RendererConfigFor and apply sim::MakeKinectSensor's sensor to each frame), and the seed of
// its PoseErrorModel (config.pose_error; fuse at next(T_map_optical) of each frame in order).
sim::HouseConfig DatasetHouseConfig(const DatasetExportConfig& config, std::uint32_t seed);
sim::RenderConfig DatasetRenderConfig(const DatasetExportConfig& config, std::uint32_t seed);
std::uint64_t DatasetPoseErrorSeed(std::uint32_t seed);

// The target floor area of seed's house: uniform in [min_m2, max_m2], from a fixed hash of seed.
double FloorAreaForSeed(std::uint32_t seed, double min_m2, double max_m2);

// The folder of one snapshot: out_dir/split/s<seed>_f<frames>.
std::string SnapshotDir(const DatasetExportConfig& config, std::uint32_t seed, int frames);

// The survey needs its start in free space with its clearance (which may be wider than the one
// the generator guarantees), in the part of the house it can drive through: when the scene's
// start pose is not in the largest 4-connected free region for the robot's radius plus
// survey.clearance_m, it moves to the nearest cell of that region (ties: the lower cell index).
// Returns how far it moved (m), or a negative value when no cell is free.
double PlaceSurveyStart(const sim::RobotConfig& robot, const sim::SurveyConfig& survey,
                        sim::Scene* scene);

// One voxel's tsdf.npy code.
std::int8_t EncodeTsdf(float tsdf_m, float weight, double truncation_distance_m);

struct SnapshotStats {
  std::size_t num_blocks = 0;
  std::size_t observed_voxels = 0;
  std::size_t surface_voxels = 0;
  std::size_t target_voxels = 0;
  std::vector<std::size_t> target_voxels_per_class = std::vector<std::size_t>(kNumClasses, 0);
};

// Encodes the whole volume and writes the five .npy files into dir (which must exist). Fails on a
// non-finite TSDF value or weight (naming the block) or a failed write (naming the file).
Status WriteSnapshotArrays(const fusion::TsdfVolume& volume, const GroundTruthLookup& lookup,
                           const std::string& dir, SnapshotStats* stats);

struct SceneExportSummary {
  std::uint32_t seed = 0;
  double target_floor_area_m2 = 0.0;
  double floor_area_m2 = 0.0;  // of the generated house (0 when every snapshot existed)
  double start_moved_m = 0.0;  // how far the survey start was moved into free space
  int frames_integrated = 0;   // 0 when every snapshot existed already
  int snapshots_written = 0;
  int snapshots_skipped = 0;   // found complete already
  SnapshotStats last;          // the last snapshot written (empty when none was)
  sim::KinectArtifactsStats dropouts;  // kinect_v1: summed over the frames rendered
  double seconds = 0.0;        // wall time, of which:
  double scene_seconds = 0.0;  //   house, survey and ground truth
  double render_seconds = 0.0;
  double integrate_seconds = 0.0;
  double write_seconds = 0.0;  //   encoding and writing the snapshots
};

// Generates seed's house, surveys and fuses it, and writes its missing snapshots. The survey
// (asu_bench) keeps a wider clearance than the house generator guarantees at its start pose, so
// the survey starts at the nearest cell of the largest free region when the house's start pose
// lies outside it. Errors name the seed (and the frame or file); a snapshot made with other
// settings is an error, not a skip.
Status ExportSceneSnapshots(const DatasetExportConfig& config, std::uint32_t seed,
                            SceneExportSummary* summary);

}  // namespace asu::semantic
