#include "asu_eval/dataset_export.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "asu_sim/survey_trajectory.h"
#include "asu_core/timing.h"
#include "asu_fusion/tsdf_integrator.h"
#include "asu_eval/bench_scene.h"
#include "asu_eval/dataset_settings.h"
#include "asu_eval/npy_writer.h"
#include "asu_semantic/semantic_input.h"
#include "asu_sim/ground_truth.h"
#include "asu_sim/house_generator.h"
#include "asu_sim/kinect_sensor.h"
#include "asu_sim/model_library_loader.h"
#include "asu_sim/navigability.h"
#include "asu_sim/renderer.h"

namespace asu::semantic {

namespace fs = std::filesystem;

sim::DepthNoiseConfig DatasetDefaultNoise() {
  sim::DepthNoiseConfig noise;
  noise.model = sim::DepthNoiseModel::kKinectV1;
  return noise;
}

Status DatasetExportConfig::validate() const {
  if (out_dir.empty()) return Status::Error("out_dir: must not be empty");
  if (split.empty() || split.find('/') != std::string::npos || split[0] == '.') {
    return Status::Error("split: must be a plain folder name, not '" + split + "'");
  }
  if (frames < 1) return Status::Error("frames: must be >= 1, not " + std::to_string(frames));
  if (snapshot_frames.empty()) return Status::Error("snapshot_frames: must not be empty");
  for (std::size_t i = 0; i < snapshot_frames.size(); ++i) {
    const int f = snapshot_frames[i];
    if (f < 1 || f > frames) {
      return Status::Error("snapshot_frames: " + std::to_string(f) +
                           " is not in [1, frames = " + std::to_string(frames) + "]");
    }
    if (i > 0 && f <= snapshot_frames[i - 1]) {
      return Status::Error("snapshot_frames: must be strictly ascending");
    }
  }
  if (!(area_min_m2 > 0.0) || !std::isfinite(area_min_m2)) {
    return Status::Error("area_min_m2: must be positive and finite");
  }
  if (!(area_max_m2 >= area_min_m2) || !std::isfinite(area_max_m2)) {
    return Status::Error("area_max_m2: must be finite and >= area_min_m2");
  }
  if (!(step_m > 0.0) || !std::isfinite(step_m)) {
    return Status::Error("step_m: must be positive and finite");
  }
  if (!(survey_clearance_m >= 0.0) || !std::isfinite(survey_clearance_m)) {
    return Status::Error("survey_clearance_m: must be >= 0 and finite");
  }
  if (!(library_fraction >= 0.0 && library_fraction <= 1.0)) {
    return Status::Error("library_fraction: must be in [0, 1]");
  }
  if (model_library_dir.empty() && (!library_include.empty() || !library_exclude.empty())) {
    return Status::Error("library_include: model filters need model_library_dir");
  }
  if (Status s = noise.validate(); !s.ok()) return Status::Error("noise: " + s.message());
  if (Status s = pose_error.validate(); !s.ok()) return Status::Error("pose_error: " + s.message());
  if (Status s = camera_motion.validate(); !s.ok()) {
    return Status::Error("camera_motion: " + s.message());
  }
  return Status::Ok();
}

Status LoadDatasetModelLibrary(DatasetExportConfig* config, std::vector<std::string>* warnings) {
  sim::ModelLibraryOptions options;
  options.include = config->library_include;
  options.exclude = config->library_exclude;
  auto library = std::make_shared<sim::ModelLibrary>();
  // The real path: the loader normalises lexically, which takes "a/link/.." for "a".
  std::error_code ec;
  const fs::path real = fs::canonical(config->model_library_dir, ec);
  const std::string dir = ec ? config->model_library_dir : real.string();
  if (Status s = sim::LoadModelLibrary(dir, options, library.get(), warnings); !s.ok()) {
    return Status::Error("model_library_dir: " + s.message());
  }
  config->model_library = std::move(library);
  return Status::Ok();
}

sim::HouseConfig DatasetHouseConfig(const DatasetExportConfig& config, std::uint32_t seed) {
  sim::HouseConfig house;
  house.min_floor_area_m2 = config.area_min_m2;
  house.max_floor_area_m2 = config.area_max_m2;
  house.target_floor_area_m2 = FloorAreaForSeed(seed, config.area_min_m2, config.area_max_m2);
  house.style = config.house_style;
  house.model_library = config.model_library;
  house.library_fraction = config.library_fraction;
  return house;
}

sim::RenderConfig DatasetRenderConfig(const DatasetExportConfig& config, std::uint32_t seed) {
  sim::RenderConfig render;  // Kinect v1 intrinsics and range
  render.noise = config.noise;
  render.noise.seed = seed;
  return render;
}

// Its own stream: the same seed's depth noise must not replay it.
std::uint64_t DatasetPoseErrorSeed(std::uint32_t seed) {
  return std::uint64_t{seed} ^ 0x506F73654572726Full;
}

double FloorAreaForSeed(std::uint32_t seed, double min_m2, double max_m2) {
  // splitmix64: fully specified, unlike the std:: distributions.
  std::uint64_t z = static_cast<std::uint64_t>(seed) + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  const double u = static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);  // [0, 1)
  return min_m2 + u * (max_m2 - min_m2);
}

std::string SnapshotDir(const DatasetExportConfig& config, std::uint32_t seed, int frames) {
  return (fs::path(config.out_dir) / config.split /
          ("s" + std::to_string(seed) + "_f" + std::to_string(frames)))
      .string();
}

std::int8_t EncodeTsdf(float tsdf_m, float weight, double truncation_distance_m) {
  if (!(weight > 0.0f)) return kUnobservedTsdfCode;
  const double v = std::clamp(static_cast<double>(tsdf_m) / truncation_distance_m, -1.0, 1.0);
  return static_cast<std::int8_t>(std::lround(v * 127.0));
}

Status WriteSnapshotArrays(const fusion::TsdfVolume& volume, const GroundTruthLookup& lookup,
                           const std::string& dir, SnapshotStats* stats) {
  const fusion::TsdfConfig& config = volume.config();
  if (config.block_size_voxels != kBlockSizeVoxels) {
    return Status::Error("the volume's blocks are " + std::to_string(config.block_size_voxels) +
                         "^3 voxels; the dataset format needs " + std::to_string(kBlockSizeVoxels) +
                         "^3");
  }
  if (std::abs(config.voxel_size_m - lookup.voxelSizeM()) > 1e-9) {
    return Status::Error("the ground truth's voxel size differs from the volume's");
  }
  constexpr int n = kBlockVoxels;
  const std::vector<BlockIndex> indices = volume.blockIndices();
  const std::size_t k = indices.size();
  std::vector<std::int32_t> blocks(3 * k);
  std::vector<std::int8_t> tsdf(n * k);
  std::vector<std::uint8_t> rgb(3 * n * k, 0);
  std::vector<std::uint8_t> target(n * k);
  std::vector<std::uint16_t> instance(n * k);
  *stats = SnapshotStats();
  stats->num_blocks = k;
  for (std::size_t b = 0; b < k; ++b) {
    const fusion::TsdfBlock& block = *volume.findBlock(indices[b]);
    for (int a = 0; a < 3; ++a) blocks[3 * b + a] = indices[b][a];
    for (int i = 0; i < n; ++i) {
      const float t = block.tsdf_m[i], w = block.weight[i];
      if (!std::isfinite(t) || !std::isfinite(w)) {
        std::ostringstream msg;
        msg << "block (" << indices[b].x() << ", " << indices[b].y() << ", " << indices[b].z()
            << ") voxel " << i << " holds a non-finite " << (std::isfinite(t) ? "weight" : "tsdf");
        return Status::Error(msg.str());
      }
      tsdf[n * b + i] = EncodeTsdf(t, w, config.truncation_distance_m);
      if (w > 0.0f) {
        ++stats->observed_voxels;
        std::copy_n(&block.rgb[3 * i], 3, &rgb[3 * (n * b + i)]);
      }
    }
    std::uint8_t surface[kBlockVoxels];
    stats->surface_voxels += static_cast<std::size_t>(SurfaceMask(volume, block, surface));
    stats->target_voxels +=
        TargetsForBlock(volume, block, lookup, &target[n * b], &instance[n * b]);
    for (int i = 0; i < n; ++i) {
      const std::uint8_t c = target[n * b + i];
      if (c < kNumClasses) ++stats->target_voxels_per_class[c];
    }
  }
  const std::vector<std::size_t> cube{k, 8, 8, 8};
  const fs::path d(dir);
  Status s = WriteNpy((d / "blocks.npy").string(), {k, 3}, blocks);
  if (s.ok()) s = WriteNpy((d / "tsdf.npy").string(), cube, tsdf);
  if (s.ok()) s = WriteNpy((d / "rgb.npy").string(), {k, 8, 8, 8, 3}, rgb);
  if (s.ok()) s = WriteNpy((d / "target.npy").string(), cube, target);
  if (s.ok()) s = WriteNpy((d / "instance.npy").string(), cube, instance);
  return s;
}

namespace {

Status WriteSnapshot(const DatasetExportConfig& config, std::uint32_t seed, int frames,
                     const fusion::TsdfVolume& volume, const GroundTruthLookup& lookup,
                     const SceneExportSummary& scene, SnapshotStats* stats) {
  const fs::path final_dir = SnapshotDir(config, seed, frames);
  const fs::path tmp_dir = final_dir.parent_path() / ("." + final_dir.filename().string() + ".tmp");
  std::error_code ec;
  fs::remove_all(tmp_dir, ec);
  if (!fs::create_directories(tmp_dir, ec)) {
    return Status::Error(tmp_dir.string() + ": cannot create (" + ec.message() + ")");
  }
  if (Status s = WriteSnapshotArrays(volume, lookup, tmp_dir.string(), stats); !s.ok()) return s;
  const fusion::TsdfConfig& tsdf = volume.config();
  nlohmann::json meta = DatasetSettingsJson(config, seed);
  meta["frames"] = frames;
  meta["voxel_size_m"] = tsdf.voxel_size_m;
  meta["truncation_distance_m"] = tsdf.truncation_distance_m;
  meta["block_size_voxels"] = tsdf.block_size_voxels;
  meta["target_floor_area_m2"] = scene.target_floor_area_m2;
  meta["floor_area_m2"] = scene.floor_area_m2;
  meta["survey_start_moved_m"] = scene.start_moved_m;
  meta["num_blocks"] = stats->num_blocks;
  meta["num_observed_voxels"] = stats->observed_voxels;
  meta["num_surface_voxels"] = stats->surface_voxels;
  meta["num_target_voxels"] = stats->target_voxels;
  nlohmann::json per_class = nlohmann::json::object();
  for (ClassId c = 1; c < kNumClasses; ++c) {
    per_class[ClassName(c)] = stats->target_voxels_per_class[c];
  }
  meta["target_voxels"] = per_class;
  const fs::path meta_path = tmp_dir / "meta.json";
  {
    std::ofstream out(meta_path);
    out << meta.dump(2) << "\n";
    if (!out) return Status::Error(meta_path.string() + ": write failed");
  }
  fs::remove_all(final_dir, ec);  // an incomplete folder (no meta.json) left by someone else
  fs::rename(tmp_dir, final_dir, ec);
  if (ec)
    return Status::Error(final_dir.string() + ": cannot rename into place (" + ec.message() + ")");
  return Status::Ok();
}

Status SeedError(std::uint32_t seed, const std::string& what) {
  return Status::Error("seed " + std::to_string(seed) + ": " + what);
}

}  // namespace

double PlaceSurveyStart(const sim::RobotConfig& robot, const sim::SurveyConfig& survey,
                        sim::Scene* scene) {
  const sim::FreeSpaceGrid grid = sim::BuildFreeSpaceGrid(
      *scene, robot.body_radius_m + survey.clearance_m, robot.camera_height_m);
  const sim::FreeComponents components = sim::LabelFreeComponents(grid);
  if (components.size.empty()) return -1.0;
  const int largest = static_cast<int>(
      std::max_element(components.size.begin(), components.size.end()) - components.size.begin());
  const Eigen::Vector2d start_m(scene->start_pose.x_m, scene->start_pose.y_m);
  int sx = 0, sy = 0;
  if (grid.cellOf(start_m, &sx, &sy) && components.label[sy * grid.width + sx] == largest) {
    return 0.0;
  }
  int best = -1;
  double best_d2 = 0.0;
  for (int c = 0; c < static_cast<int>(components.label.size()); ++c) {
    if (components.label[c] != largest) continue;
    const double d2 = (grid.cellCentre(c % grid.width, c / grid.width) - start_m).squaredNorm();
    if (best < 0 || d2 < best_d2) {
      best = c;
      best_d2 = d2;
    }
  }
  const Eigen::Vector2d moved_m = grid.cellCentre(best % grid.width, best / grid.width);
  scene->start_pose.x_m = moved_m.x();
  scene->start_pose.y_m = moved_m.y();
  return std::sqrt(best_d2);
}

namespace {

// ExportSceneSnapshots with config.model_library loaded (when a library is asked for).
Status ExportWithLibrary(const DatasetExportConfig& config, std::uint32_t seed,
                         SceneExportSummary* summary, const Stopwatch& watch) {
  const nlohmann::json settings = DatasetSettingsJson(config, seed);
  // Which snapshots are missing; the survey runs only as far as the last of them.
  std::vector<int> missing;
  for (int f : config.snapshot_frames) {
    bool exists = false;
    SnapshotStats existing;
    const std::string dir = SnapshotDir(config, seed, f);
    if (Status s = CheckExistingSnapshot(dir, settings, &exists, &existing); !s.ok()) {
      return SeedError(seed, s.message());
    }
    if (exists) {
      ++summary->snapshots_skipped;
      summary->last = existing;
    } else {
      missing.push_back(f);
    }
  }
  summary->target_floor_area_m2 = FloorAreaForSeed(seed, config.area_min_m2, config.area_max_m2);
  if (missing.empty()) {
    summary->seconds = watch.elapsedMs() / 1000.0;
    return Status::Ok();
  }

  BenchScene bench;
  if (Status s = MakeHouseBenchScene(config, seed, DatasetHouseConfig(config, seed), &bench);
      !s.ok()) {
    return s;
  }
  const sim::Scene& scene = bench.scene;
  const std::vector<sim::SurveyPose>& poses = bench.poses;
  summary->floor_area_m2 = scene.floor_area_m2;
  summary->start_moved_m = bench.start_moved_m;
  if (static_cast<int>(poses.size()) < missing.back()) {
    return SeedError(seed, "survey trajectory has " + std::to_string(poses.size()) +
                               " poses, fewer than " + std::to_string(missing.back()));
  }

  const sim::RenderConfig& render_config = bench.render;
  sim::Renderer renderer(scene, sim::RendererConfigFor(render_config));
  const std::unique_ptr<sim::KinectSensor> kinect = sim::MakeKinectSensor(render_config);
  PoseErrorModel pose_error(config.pose_error, DatasetPoseErrorSeed(seed));
  const fusion::TsdfConfig tsdf_config;
  fusion::TsdfVolume volume(tsdf_config);
  fusion::TsdfIntegrator integrator;
  const GroundTruthLookup lookup(sim::ComputeGroundTruth(scene, tsdf_config.voxel_size_m));
  summary->scene_seconds = watch.elapsedMs() / 1000.0;

  sim::RenderedFrame frame;
  std::size_t next = 0;
  for (int i = 0; i < missing.back(); ++i) {
    const Isometry3d& T_map_optical = poses[i].T_map_optical;
    if (!T_map_optical.matrix().allFinite()) {
      return SeedError(seed, "frame " + std::to_string(i) + ": non-finite camera pose");
    }
    Stopwatch step;
    renderer.render(T_map_optical, &frame);
    if (kinect) {
      kinect->apply(render_config.camera, &frame);
      const sim::KinectArtifactsStats& k = kinect->lastStats();
      sim::KinectArtifactsStats& sum = summary->dropouts;
      sum.valid_in += k.valid_in;
      sum.shadow += k.shadow;
      sum.edge += k.edge;
      sum.glancing += k.glancing;
      sum.dark += k.dark;
      sum.speckle += k.speckle;
    }
    const Isometry3d T_map_fused = pose_error.next(T_map_optical);
    summary->render_seconds += step.elapsedMs() / 1000.0;
    step.restart();
    const DepthImageView depth{frame.width_px, frame.height_px, frame.depth_m.data()};
    const fusion::ColorImageView color{frame.width_px, frame.height_px, frame.rgb.data()};
    fusion::IntegrationResult result;
    if (Status s = integrator.integrate(depth, &color, render_config.camera, T_map_fused, &volume,
                                        &result);
        !s.ok()) {
      return SeedError(seed, "frame " + std::to_string(i) + ": integration: " + s.message());
    }
    summary->integrate_seconds += step.elapsedMs() / 1000.0;
    summary->frames_integrated = i + 1;
    if (i + 1 != missing[next]) continue;
    step.restart();
    if (Status s = WriteSnapshot(config, seed, i + 1, volume, lookup, *summary, &summary->last);
        !s.ok()) {
      return SeedError(seed, "frame " + std::to_string(i + 1) + ": " + s.message());
    }
    summary->write_seconds += step.elapsedMs() / 1000.0;
    ++summary->snapshots_written;
    ++next;
  }
  summary->seconds = watch.elapsedMs() / 1000.0;
  return Status::Ok();
}

}  // namespace

Status ExportSceneSnapshots(const DatasetExportConfig& config, std::uint32_t seed,
                            SceneExportSummary* summary) {
  Stopwatch watch;
  *summary = SceneExportSummary();
  summary->seed = seed;
  if (Status s = config.validate(); !s.ok()) return s;
  DatasetExportConfig loaded;
  const DatasetExportConfig* used = &config;
  if (!config.model_library_dir.empty() && !config.model_library) {
    loaded = config;
    if (Status s = LoadDatasetModelLibrary(&loaded, nullptr); !s.ok()) {
      return SeedError(seed, s.message());
    }
    used = &loaded;
  }
  return ExportWithLibrary(*used, seed, summary, watch);
}

}  // namespace asu::semantic
