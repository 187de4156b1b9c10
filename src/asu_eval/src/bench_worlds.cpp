#include "asu_eval/bench_worlds.h"

#include <cstdio>
#include <filesystem>

#include "asu_core/timing.h"
#include "asu_eval/bench_figures.h"

namespace asu::semantic {

namespace {

nlohmann::json Figures(const ScanScore& s) {
  return {{"voxel_accuracy", s.confusion.accuracy()},
          {"mean_iou", s.confusion.meanIou()},
          {"per_class_iou", ClassIouJson(s.confusion)},
          {"voxels", s.confusion.total()},
          {"unlabelled_voxels", s.stats.unlabelled_targets},
          {"blocks", s.blocks}};
}

}  // namespace

Status RunBenchWorld(const BenchWorld& world, int frames,
                     const std::shared_ptr<SemanticModel>& model, nlohmann::json* entry,
                     ScanScore* score, const sim::DepthNoiseConfig& sensor,
                     const ImageFusionSetup* image) {
  Stopwatch total;
  DatasetExportConfig dataset;
  dataset.frames = frames;
  dataset.noise = sensor;
  BenchScene bs;
  if (Status s = MakeWorldBenchScene(world.path, dataset, kWorldSurveySeed, &bs); !s.ok()) {
    return s;
  }
  const double load_s = total.elapsedMs() / 1000.0;
  ImageFusionFigures image_figures;
  if (Status s = ScoreWholeScan(bs, model, {}, score, image, &image_figures); !s.ok()) {
    return Status::Error(world.path + ": " + s.message());
  }
  *entry = Figures(*score);
  if (image) {
    (*entry)["image_fusion"] = image_figures.weightsJson();
    (*entry)["image_fusion_stats"] = image_figures.statsJson(*image);
    std::printf("%s: image fusion (combined labels per weight):\n%s", world.key.c_str(),
                image_figures.summary().c_str());
  }
  (*entry)["world"] = world.path;
  (*entry)["frames"] = frames;
  (*entry)["survey_seed"] = kWorldSurveySeed;
  (*entry)["objects"] = bs.scene.objects.size();
  (*entry)["load_skipped"] = bs.load_skipped;
  (*entry)["load_warnings"] = bs.load_warnings;
  (*entry)["load_fallbacks"] = bs.load_fallbacks;
  (*entry)["survey_start_moved_m"] = bs.start_moved_m;
  (*entry)["target_voxels"] = score->stats.target_voxels;
  (*entry)["load_seconds"] = load_s;
  (*entry)["seconds"] = total.elapsedMs() / 1000.0;
  return Status::Ok();
}

Status RunBenchWorlds(const std::vector<BenchWorld>& worlds, int frames,
                      const std::shared_ptr<SemanticModel>& model, nlohmann::json* j,
                      const sim::DepthNoiseConfig& sensor, const ImageFusionSetup* image) {
  (*j)["worlds"] = nlohmann::json::object();
  (*j)["bookstore_voxel_accuracy"] = nullptr;
  (*j)["bookstore_mean_iou"] = nullptr;
  for (const BenchWorld& w : worlds) {
    const bool bookstore = w.alias == "bookstore";
    auto skip = [&](const std::string& why) {
      (*j)["worlds"][w.key] = {{"world", w.path}, {"skipped", why}};
      (*j)["bookstore_skipped"] = why;
      std::printf("%s: skipped (%s)\n", w.key.c_str(), why.c_str());
    };
    std::error_code ec;
    if (bookstore && !std::filesystem::exists(w.path, ec)) {
      skip(w.path + ": not found");
      continue;
    }
    nlohmann::json entry;
    ScanScore score;
    if (Status s = RunBenchWorld(w, frames, model, &entry, &score, sensor, image); !s.ok()) {
      if (!bookstore) return s;
      skip(s.message());
      continue;
    }
    (*j)["worlds"][w.key] = entry;
    if (bookstore) {
      (*j)["bookstore_voxel_accuracy"] = entry["voxel_accuracy"];
      (*j)["bookstore_mean_iou"] = entry["mean_iou"];
      (*j)["bookstore_per_class_iou"] = entry["per_class_iou"];
      (*j)["bookstore"] = entry;
    }
    std::printf("%s: %d frames, %zu blocks, %zu voxels, accuracy %.3f, mIoU %.3f, load skipped "
                "%d, warnings %d, %.0f s\n%s",
                w.key.c_str(), frames, score.blocks,
                static_cast<std::size_t>(score.confusion.total()), score.confusion.accuracy(),
                score.confusion.meanIou(), entry["load_skipped"].get<int>(),
                entry["load_warnings"].get<int>(), entry["seconds"].get<double>(),
                ClassTable("  per class (" + w.key + "):", score.confusion).c_str());
    std::fflush(stdout);
  }
  return Status::Ok();
}

void SkipHeldoutModels(const std::string& why, nlohmann::json* j) {
  for (const char* k : {"heldout_models_voxel_accuracy", "heldout_models_mean_iou",
                        "heldout_models_per_class_iou", "heldout_models_object_voxel_accuracy",
                        "heldout_models_object_voxels", "heldout_models_object_per_class_iou"}) {
    (*j)[k] = nullptr;
  }
  (*j)["heldout_models_skipped"] = why;
}

Status RunHeldoutModels(const HeldoutSplit& split, const std::vector<std::uint32_t>& seeds,
                        int frames, const std::shared_ptr<SemanticModel>& model,
                        nlohmann::json* j, const sim::DepthNoiseConfig& sensor,
                        const ImageFusionSetup* image) {
  Stopwatch total;
  DatasetExportConfig dataset;
  dataset.frames = frames;
  dataset.noise = sensor;
  ConfusionMatrix all, objects;
  ImageFusionFigures image_all;
  nlohmann::json scenes = nlohmann::json::array();
  std::size_t library_objects = 0;
  for (std::uint32_t seed : seeds) {
    Stopwatch sw;
    BenchScene bs;
    if (Status s = MakeHouseBenchScene(dataset, seed, split.house, &bs); !s.ok()) return s;
    const std::unordered_set<InstanceId> library = MeshInstances(bs.scene);
    ScanScore score;
    ImageFusionFigures image_figures;
    if (Status s = ScoreWholeScan(bs, model, library, &score, image, &image_figures); !s.ok()) {
      return Status::Error("held-out models, seed " + std::to_string(seed) + ": " + s.message());
    }
    all.merge(score.confusion);
    objects.merge(score.subset_confusion);
    library_objects += library.size();
    nlohmann::json e = Figures(score);
    e["seed"] = seed;
    e["objects"] = bs.scene.objects.size();
    e["library_objects"] = library.size();
    e["object_voxels"] = score.subset_confusion.total();
    e["object_voxel_accuracy"] = score.subset_confusion.accuracy();
    e["seconds"] = sw.elapsedMs() / 1000.0;
    if (image) {
      e["image_fusion"] = image_figures.weightsJson();
      image_all.merge(image_figures);
    }
    scenes.push_back(e);
    std::printf("held-out models, seed %u: %zu library objects of %zu, accuracy %.3f, mIoU %.3f, "
                "library-object voxels %llu, accuracy %.3f, %.0f s\n",
                seed, library.size(), bs.scene.objects.size(), score.confusion.accuracy(),
                score.confusion.meanIou(),
                static_cast<unsigned long long>(score.subset_confusion.total()),
                score.subset_confusion.accuracy(), sw.elapsedMs() / 1000.0);
    std::fflush(stdout);
  }
  (*j)["heldout_models_voxel_accuracy"] = all.accuracy();
  (*j)["heldout_models_mean_iou"] = all.meanIou();
  (*j)["heldout_models_per_class_iou"] = ClassIouJson(all);
  (*j)["heldout_models_object_voxels"] = objects.total();
  (*j)["heldout_models_object_voxel_accuracy"] =
      objects.total() > 0 ? nlohmann::json(objects.accuracy()) : nlohmann::json(nullptr);
  (*j)["heldout_models_object_per_class_iou"] = ClassIouJson(objects);
  (*j)["heldout_models"] = {
      {"library", split.library_dir},
      {"models", split.models},
      {"library_fraction", split.house.library_fraction},
      {"seeds", seeds},
      {"frames", frames},
      {"library_objects", library_objects},
      {"object_voxels_definition",
       "target voxels whose ground-truth instance is a library object (an object with mesh "
       "parts; the generator's own furniture has none)"},
      {"scenes", scenes},
      {"seconds", total.elapsedMs() / 1000.0}};
  if (image) {
    (*j)["heldout_models"]["image_fusion"] = image_all.weightsJson();
    (*j)["heldout_models"]["image_fusion_stats"] = image_all.statsJson(*image);
    std::printf("held-out models: image fusion (combined labels per weight):\n%s",
                image_all.summary().c_str());
  }
  std::printf("%s%s", ClassTable("  per class (held-out models, all voxels):", all).c_str(),
              ClassTable("  per class (held-out models, library-object voxels):", objects).c_str());
  return Status::Ok();
}

}  // namespace asu::semantic
