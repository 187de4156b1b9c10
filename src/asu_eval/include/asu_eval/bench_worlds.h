// The parts of asu_semantic_bench that survey a scene whole and label it once (bench_scan.h):
// the foreign worlds (--bookstore, --world) and the held-out-model split (the test houses
// furnished from a model library restricted to models kept out of training).
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "asu_core/status.h"
#include "asu_eval/bench_options.h"
#include "asu_eval/bench_scan.h"
#include "asu_semantic/semantic_model.h"
#include "asu_sim/house_generator.h"

namespace asu::semantic {

constexpr std::uint32_t kWorldSurveySeed = 1;  // a world's survey waypoints and depth noise

// One world surveyed with `frames` frames and scored; *entry = its JSON figures (voxel_accuracy,
// mean_iou, per_class_iou, voxels, load_skipped, load_warnings, ...). Errors name the world.
// Every survey of this file uses `sensor` for its depth (seeded per scene; the default is the
// Gaussian noise of the earlier benchmarks). With `image` (bench_image_fusion.h) the entry also
// holds "image_fusion" (per weight: voxel_accuracy, mean_iou, per_class_iou) and
// "image_fusion_stats" (coverage, image-only figures, costs).
Status RunBenchWorld(const BenchWorld& world, int frames,
                     const std::shared_ptr<SemanticModel>& model, nlohmann::json* entry,
                     ScanScore* score, const sim::DepthNoiseConfig& sensor = {},
                     const ImageFusionSetup* image = nullptr);

// Every world into *j: j["worlds"][key] = its entry, and for the world aliased "bookstore" also
// bookstore_voxel_accuracy, bookstore_mean_iou, bookstore_per_class_iou and "bookstore" (the
// entry). The bookstore missing or failing is reported (bookstore_voxel_accuracy null,
// bookstore_skipped, worlds[key].skipped), as the shared folder may not hold it; any other world
// failing is an error. Prints a line and a per-class table per world.
Status RunBenchWorlds(const std::vector<BenchWorld>& worlds, int frames,
                      const std::shared_ptr<SemanticModel>& model, nlohmann::json* j,
                      const sim::DepthNoiseConfig& sensor = {},
                      const ImageFusionSetup* image = nullptr);

struct HeldoutSplit {
  sim::HouseConfig house;            // the generator's config with the restricted library
  std::string library_dir;           // for the JSON
  std::vector<std::string> models;   // the held-out model names, for the JSON
};

// The held-out-model split: each seed's house generated with split.house (MakeHouseBenchScene),
// surveyed with `frames` frames and scored, pooled over the seeds into *j:
// heldout_models_voxel_accuracy, heldout_models_mean_iou, heldout_models_per_class_iou, and over
// the target voxels of library objects only (MeshInstances) heldout_models_object_voxel_accuracy,
// heldout_models_object_voxels, heldout_models_object_per_class_iou; "heldout_models" holds the
// models, the library and one entry per seed. Errors name the seed. With `image`,
// "heldout_models" also holds "image_fusion" and "image_fusion_stats" over the seeds.
Status RunHeldoutModels(const HeldoutSplit& split, const std::vector<std::uint32_t>& seeds,
                        int frames, const std::shared_ptr<SemanticModel>& model,
                        nlohmann::json* j, const sim::DepthNoiseConfig& sensor = {},
                        const ImageFusionSetup* image = nullptr);

// The keys of RunHeldoutModels set to null, with heldout_models_skipped = why.
void SkipHeldoutModels(const std::string& why, nlohmann::json* j);

}  // namespace asu::semantic
