// asu_semantic_bench: the semantic benchmark of issue #4 on the held-out test houses
// (training/splits.json "test"), made exactly like the training scenes (bench_scene.h), surveyed
// with the noisy Kinect and fused frame by frame (Release; OpenCV DNN with --threads threads, the
// node's default 2, for the online and incremental parts).
//   1. Online: every --update-every fused frames, SemanticMap markChanged(the blocks those frames
//      changed) + update, timed; the current map is scored against the targets after every update.
//   2. Fully scanned (the whole trajectory): voxel accuracy, IoU, objects against the ground-truth
//      objects as observed (bench_figures.h: kObservedObjectsDefinition).
//   3. Incremental against full inference on window pairs of the final volume (bench_windows.h).
//   4. --dump-cubes DIR: cubes, OpenCV logits and OpenCV's 1-thread time for the onnxruntime peer
//      (bench_cubes.h), from the last house.
//   5. Foreign worlds (bench_worlds.h): the AWS bookstore (real geometry) and every --world,
//      surveyed whole, labelled once, scored: accuracy, mIoU, IoU per class.
//   6. --model-library DIR --heldout-models a,b,c: the test houses again, furnished from the
//      library restricted to those models (kept out of training), scored the same way, also on
//      the library objects' voxels alone (unseen shapes).
//   7. --image-model FILE: the image path of issue #19 in every scene above but the windows
//      (bench_image_fusion.h): every --image-every-th frame through the 2-D network, pooled into
//      the voxels, the final map's distributions combined with it per --image-weights weight at
//      read time; "image_fusion" / "image_fusion_stats" beside the 3-D figures (unchanged).
// Prints a summary and writes the figures as JSON (--json). scripts/bench_semantic.sh runs it with
// the peer and checks the targets.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "asu_core/timing.h"
#include "asu_fusion/tsdf_integrator.h"
#include "asu_eval/bench_cubes.h"
#include "asu_eval/bench_figures.h"
#include "asu_eval/bench_image_fusion.h"
#include "asu_eval/bench_map_eval.h"
#include "asu_eval/bench_options.h"
#include "asu_eval/bench_scene.h"
#include "asu_eval/bench_windows.h"
#include "asu_eval/bench_worlds.h"
#include "asu_semantic/semantic_map.h"
#include "asu_sim/ground_truth.h"
#include "asu_sim/kinect_sensor.h"
#include "asu_sim/model_library_loader.h"

namespace {

using namespace asu;
using namespace asu::semantic;
namespace fs = std::filesystem;

// A scene being surveyed: renderer, volume, integrator.
struct Survey {
  explicit Survey(const BenchScene& bs)
      : scene(bs),
        renderer(bs.scene, sim::RendererConfigFor(bs.render)),
        kinect(sim::MakeKinectSensor(bs.render)) {}

  // Renders and integrates frame i, appending the blocks it changed to *changed.
  Status fuse(int i, std::vector<BlockIndex>* changed) {
    const Isometry3d& T_map_optical = scene.poses[i].T_map_optical;
    renderer.render(T_map_optical, &frame);
    if (kinect) kinect->apply(scene.render.camera, &frame);
    const DepthImageView depth{frame.width_px, frame.height_px, frame.depth_m.data()};
    const fusion::ColorImageView color{frame.width_px, frame.height_px, frame.rgb.data()};
    fusion::IntegrationResult result;
    if (Status s = integrator.integrate(depth, &color, scene.render.camera, T_map_optical, &volume,
                                        &result);
        !s.ok()) {
      return Status::Error("frame " + std::to_string(i) + ": " + s.message());
    }
    changed->insert(changed->end(), result.changed_blocks.begin(), result.changed_blocks.end());
    return Status::Ok();
  }

  const BenchScene& scene;
  sim::Renderer renderer;
  std::unique_ptr<sim::KinectSensor> kinect;  // kinect_v1 only
  fusion::TsdfVolume volume{fusion::TsdfConfig()};
  fusion::TsdfIntegrator integrator;
  sim::RenderedFrame frame;
};

bool SameCounts(const ConfusionMatrix& a, const ConfusionMatrix& b) {
  for (ClassId t = 0; t < kNumClasses; ++t)
    for (ClassId p = 0; p < kNumClasses; ++p)
      if (a.count(t, p) != b.count(t, p)) return false;
  return true;
}

// One test house: online updates, final evaluation, windows, (dump_cubes) the peer's cubes.
Status RunHouse(const BenchOptions& opt, std::uint32_t seed, bool dump_cubes,
                const std::shared_ptr<SemanticModel>& model, const ImageFusionSetup* image,
                BenchFigures* figures, ImageFusionFigures* image_figures, nlohmann::json* out) {
  Stopwatch total;
  DatasetExportConfig dataset;
  dataset.frames = opt.frames;
  dataset.noise = opt.sensor;
  BenchScene bs;
  if (Status s = MakeHouseBenchScene(dataset, seed, &bs); !s.ok()) return s;
  Survey survey(bs);
  const fusion::TsdfVolume& volume = survey.volume;
  const sim::GroundTruthGrid gt = sim::ComputeGroundTruth(bs.scene, volume.config().voxel_size_m);
  const GroundTruthLookup lookup(gt);
  SemanticMapConfig map_config;
  map_config.relabel_min_input_change = opt.relabel_min_input_change;
  SemanticMap map(model, map_config);
  std::unique_ptr<SceneImageFusion> image_fusion;
  if (image) image_fusion = std::make_unique<SceneImageFusion>(*image, volume.config());
  IncrementalMapConfusion scored;  // the current map's confusion
  ConfusionMatrix online;          // pooled over this house's updates
  std::vector<BlockIndex> changed, updated;
  std::vector<double> per_frame_ms;
  double fuse_ms = 0.0, semantic_ms = 0.0, eval_ms = 0.0;
  int since_update = 0;
  const std::string where = "seed " + std::to_string(seed) + ": ";
  for (int i = 0; i < opt.frames; ++i) {
    Stopwatch fw;
    if (Status s = survey.fuse(i, &changed); !s.ok()) return Status::Error(where + s.message());
    fuse_ms += fw.elapsedMs();
    if (image_fusion) {
      if (Status s = image_fusion->addFrame(i, survey.frame, bs.render.camera,
                                            bs.poses[i].T_map_optical);
          !s.ok()) {
        return Status::Error(where + s.message());
      }
    }
    if (++since_update < opt.update_every && i + 1 < opt.frames) continue;
    std::sort(changed.begin(), changed.end(), fusion::BlockIndexLess());
    changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
    map.markChanged(volume, changed);
    SemanticUpdateStats st;
    if (Status s = map.update(volume, &st, &updated); !s.ok()) {
      return Status::Error(where + "update: " + s.message());
    }
    semantic_ms += st.total_ms;
    figures->update_ms.push_back(st.total_ms);
    figures->update_blocks.push_back(static_cast<double>(st.blocks_recomputed));
    per_frame_ms.push_back(st.total_ms / since_update);
    changed.clear();
    since_update = 0;
    Stopwatch ew;
    scored.refresh(volume, map, lookup, updated);
    online.merge(scored.confusion());
    eval_ms += ew.elapsedMs();
  }
  figures->online.merge(online);
  figures->update_ms_per_frame.insert(figures->update_ms_per_frame.end(), per_frame_ms.begin(),
                                      per_frame_ms.end());

  // Fully scanned: the map after the last update (equal to a full recompute when the change gate
  // is off, semantic_map.h).
  Stopwatch ew;
  ConfusionMatrix cm;
  std::vector<ObservedTarget> targets;
  const MapConfusionStats cs = AddMapConfusion(volume, map, lookup, &cm, &targets);
  figures->final_cm.merge(cm);
  // The online scores are kept block by block; they must equal scoring the whole final map.
  figures->online_scoring_exact =
      figures->online_scoring_exact && SameCounts(scored.confusion(), cm);
  ObjectScores objects;
  if (Status s = ScoreObjects(map, targets, gt, kObjectMatchIou, TunedObjectTrackerConfig(),
                                 &objects); !s.ok()) {
    return Status::Error(where + s.message());
  }
  figures->objects.predicted += objects.matched.predicted;
  figures->objects.ground_truth += objects.matched.ground_truth;
  figures->objects.true_positives += objects.matched.true_positives;
  figures->identified += objects.identified.identified;
  figures->identified_total += objects.identified.ground_truth;
  ImageFusionFigures house_image;
  if (image_fusion) {
    image_fusion->score(volume, map, lookup, &house_image);
    image_figures->merge(house_image);
  }
  eval_ms += ew.elapsedMs();

  Stopwatch ww;
  WindowConfig wc;
  wc.pairs_per_volume = opt.window_pairs;
  int windows = 0;
  for (int o = 0; o < 2; ++o) {
    for (const WindowPair& pair : ChooseWindowPairs(volume, kWindowOverlaps[o], wc, seed * 2 + o)) {
      WindowComparison c;
      if (Status s = CompareIncrementalToFull(model, volume, pair, &c); !s.ok()) {
        return Status::Error(where + "window: " + s.message());
      }
      figures->addWindow(o, c);
      ++windows;
    }
  }
  const double windows_ms = ww.elapsedMs();

  if (dump_cubes) {
    CubeDumpResult dumped;
    if (Status s = DumpPeerCubes(volume, model.get(), CubeDumpConfig(), opt.dump_dir, &dumped);
        !s.ok()) {
      return Status::Error("--dump-cubes " + opt.dump_dir + ": " + s.message());
    }
    std::printf("  dumped %d cubes to %s: OpenCV %.3f ms/block (batch 64, 1 thread)\n",
                dumped.num_cubes, opt.dump_dir.c_str(), dumped.ms_per_block);
  }
  const double ms_per_frame = Quantile(per_frame_ms, 0.5);
  *out = {{"seed", seed},
          {"floor_area_m2", bs.scene.floor_area_m2},
          {"target_floor_area_m2", bs.target_floor_area_m2},
          {"survey_start_moved_m", bs.start_moved_m},
          {"blocks", volume.numBlocks()},
          {"surface_voxels", map.numSurfaceVoxels()},
          {"target_voxels", cs.target_voxels},
          {"unlabelled_target_voxels", cs.unlabelled_targets},
          {"updates", per_frame_ms.size()},
          {"semantic_ms_per_frame", ms_per_frame},
          {"voxel_accuracy", cm.accuracy()},
          {"mean_iou", cm.meanIou()},
          {"online_voxel_accuracy", online.accuracy()},
          {"objects_predicted", objects.matched.predicted},
          {"objects_ground_truth", objects.matched.ground_truth},
          {"objects_matched", objects.matched.true_positives},
          {"objects_identified", objects.identified.identified},
          {"objects_total", objects.identified.ground_truth},
          {"windows", windows},
          {"seconds",
           {{"total", total.elapsedMs() / 1000.0},
            {"fuse", fuse_ms / 1000.0},
            {"semantic", semantic_ms / 1000.0},
            {"eval", eval_ms / 1000.0},
            {"windows", windows_ms / 1000.0}}}};
  if (image_fusion) (*out)["image_fusion"] = house_image.weightsJson();
  std::printf(
      "seed %u: %.0f m2, %zu blocks, %zu updates, %.1f ms/frame, accuracy %.3f (online %.3f), "
      "mIoU %.3f, objects %d/%d matched (%d predicted), %d windows, %.0f s (fuse %.0f, semantic "
      "%.0f, eval %.0f, windows %.0f)\n",
      seed, bs.scene.floor_area_m2, volume.numBlocks(), per_frame_ms.size(), ms_per_frame,
      cm.accuracy(), online.accuracy(), cm.meanIou(), objects.matched.true_positives,
      objects.matched.ground_truth, objects.matched.predicted, windows, total.elapsedMs() / 1000.0,
      fuse_ms / 1000.0, semantic_ms / 1000.0, eval_ms / 1000.0, windows_ms / 1000.0);
  if (image_fusion) std::printf("%s", house_image.summary().c_str());
  std::fflush(stdout);
  return Status::Ok();
}

// The generator's config of the held-out-model split: the library of --model-library restricted
// to --heldout-models (each of which must load), every piece of a class it has taken from it.
Status MakeHeldoutSplit(const BenchOptions& opt, HeldoutSplit* out) {
  out->library_dir = opt.model_library_dir;
  out->models = opt.heldout_models;
  sim::ModelLibraryOptions options;
  options.include = opt.heldout_models;
  auto library = std::make_shared<sim::ModelLibrary>();
  std::vector<std::string> warnings;
  if (Status s = sim::LoadModelLibrary(opt.model_library_dir, options, library.get(), &warnings);
      !s.ok()) {
    return Status::Error("--model-library: " + s.message());
  }
  for (const std::string& w : warnings) std::printf("model library: %s\n", w.c_str());
  for (const std::string& name : opt.heldout_models) {
    bool loaded = false;
    for (const sim::LibraryModel& m : library->models) loaded = loaded || m.name == name;
    if (!loaded) {
      return Status::Error("--heldout-models: " + name + " is not a usable model of " +
                           opt.model_library_dir);
    }
  }
  std::printf("held-out models: %zu from %s\n", library->models.size(),
              opt.model_library_dir.c_str());
  out->house.model_library = library;
  out->house.library_fraction = 1.0;
  return Status::Ok();
}

void PrintSummary(const BenchOptions& opt, const BenchFigures& f, double seconds) {
  std::printf("\n%zu test houses, %d frames each, update every %d frames, %d OpenCV threads, "
              "change gate %.3f:\n",
              opt.seeds.size(), opt.frames, opt.update_every, opt.threads,
              opt.relabel_min_input_change);
  std::printf(
      "  online: %.2f ms/frame (median), update %.1f ms median, %.1f ms p95, %.0f blocks mean; "
      "accuracy %.3f, mIoU %.3f\n",
      Quantile(f.update_ms_per_frame, 0.5), Quantile(f.update_ms, 0.5), Quantile(f.update_ms, 0.95),
      Mean(f.update_blocks), f.online.accuracy(), f.online.meanIou());
  std::printf(
      "  fully scanned: accuracy %.3f, mIoU %.3f; objects recall %.3f, precision %.3f (%d of %d "
      "observed, %d predicted), identified %d of %d\n",
      f.final_cm.accuracy(), f.final_cm.meanIou(), ObjectRecall(f.objects),
      ObjectPrecision(f.objects), f.objects.true_positives, f.objects.ground_truth,
      f.objects.predicted, f.identified, f.identified_total);
  for (int o = 0; o < 2; ++o) {
    const BenchFigures::Windows& w = f.windows[o];
    std::printf(
        "  incremental, overlap %.0f%%: %.2fx over %zu windows (mean |B| %.0f, recomputed "
        "%.0f incremental, %.0f full)\n",
        100 * kWindowOverlaps[o], w.incremental_ms > 0 ? w.full_ms / w.incremental_ms : 0.0,
        w.blocks_b.size(), Mean(w.blocks_b), Mean(w.recomputed), Mean(w.recomputed_full));
  }
  std::printf("  incremental max abs diff %.3g; %.0f s in all\n", f.max_abs_diff, seconds);
}

}  // namespace

int main(int argc, char** argv) {
  // Defaults next to the package: training/splits.json, and the bookstore in ../shared.
  const fs::path pkg = fs::weakly_canonical(fs::path(ASU_SEMANTIC_MODEL_DIR)).parent_path();
  BenchOptions opt;
  opt.model_path = std::string(ASU_SEMANTIC_MODEL_DIR) + "/semnet_v1.onnx";
  opt.bookstore_path = (pkg.parent_path().parent_path().parent_path() /
                        "shared/worlds/aws_bookstore/worlds" / "bookstore.world")
                           .string();
  if (Status s = ParseBenchOptions(argc, argv, &opt); !s.ok()) {
    std::cerr << "asu_semantic_bench: " << s.message() << "\n" << kBenchUsage;
    return 2;
  }
  if (opt.help) {
    std::cout << kBenchUsage;
    return 0;
  }
  if (opt.seeds.empty()) {
    if (Status s = ReadTestSeeds((pkg / "training" / "splits.json").string(), &opt.seeds);
        !s.ok()) {
      std::cerr << "asu_semantic_bench: " << s.message() << "\n";
      return 2;
    }
  }
  std::vector<BenchWorld> worlds;
  if (Status s = BenchWorlds(opt, &worlds); !s.ok()) {
    std::cerr << "asu_semantic_bench: " << s.message() << "\n";
    return 2;
  }
  HeldoutSplit heldout;
  if (!opt.model_library_dir.empty()) {
    if (Status s = MakeHeldoutSplit(opt, &heldout); !s.ok()) {
      std::cerr << "asu_semantic_bench: " << s.message() << "\n";
      return 2;
    }
  }
  if (!opt.dump_dir.empty()) {
    std::error_code ec;
    fs::create_directories(opt.dump_dir, ec);
    if (!fs::is_directory(opt.dump_dir, ec)) {
      std::cerr << "asu_semantic_bench: --dump-cubes " << opt.dump_dir << ": cannot create\n";
      return 2;
    }
  }
  SemanticModelConfig model_config;
  model_config.path = opt.model_path;
  model_config.num_threads = opt.threads;
  std::unique_ptr<SemanticModel> loaded;
  if (Status s = SemanticModel::Load(model_config, &loaded); !s.ok()) {
    std::cerr << "asu_semantic_bench: --model: " << s.message() << "\n";
    return 2;
  }
  const std::shared_ptr<SemanticModel> model(std::move(loaded));
  ImageFusionSetup image_setup;
  const ImageFusionSetup* image = nullptr;
  if (opt.image_model_path == kImageOracle) {
    image_setup.oracle = true;
  }
  if (!opt.image_model_path.empty() && !image_setup.oracle) {
    ImageModelConfig image_config;
    image_config.path = opt.image_model_path;
    image_config.num_threads = opt.threads;
    std::unique_ptr<ImageModel> image_model;
    if (Status s = ImageModel::Load(image_config, &image_model); !s.ok()) {
      std::cerr << "asu_semantic_bench: --image-model: " << s.message() << "\n";
      return 2;
    }
    image_setup.model = std::move(image_model);
  }
  if (!opt.image_model_path.empty()) {
    image_setup.model_path = opt.image_model_path;
    image_setup.every = opt.image_every;
    image_setup.weights = opt.image_weights;
    image_setup.mode = opt.image_pooling_max ? ViewPoolingMode::kMax : ViewPoolingMode::kMean;
    image = &image_setup;
  }

  Stopwatch total;
  BenchFigures figures;
  ImageFusionFigures image_figures;
  nlohmann::json scenes = nlohmann::json::array();
  for (std::size_t k = 0; k < opt.seeds.size(); ++k) {
    const bool dump = k + 1 == opt.seeds.size() && !opt.dump_dir.empty();
    nlohmann::json scene;
    if (Status s = RunHouse(opt, opt.seeds[k], dump, model, image, &figures, &image_figures,
                            &scene);
        !s.ok()) {
      std::cerr << "asu_semantic_bench: " << s.message() << "\n";
      return 1;
    }
    scenes.push_back(scene);
  }
  WindowConfig window_config;
  window_config.pairs_per_volume = opt.window_pairs;
  nlohmann::json j = figures.toJson(window_config, opt.threads);
  std::printf("%s",
              ClassTable("  per class (test houses, fully scanned):", figures.final_cm).c_str());
  if (image) {
    j["image_fusion"] = image_figures.weightsJson();
    j["image_fusion_stats"] = image_figures.statsJson(*image);
    std::printf("  image fusion (test houses, fully scanned, combined labels per weight):\n%s",
                image_figures.summary().c_str());
  }
  if (Status s = RunBenchWorlds(worlds, opt.world_frames, model, &j, opt.sensor, image);
      !s.ok()) {
    std::cerr << "asu_semantic_bench: " << s.message() << "\n";
    return 1;
  }
  if (opt.model_library_dir.empty()) {
    SkipHeldoutModels("no --model-library", &j);
  } else if (Status s = RunHeldoutModels(heldout, opt.seeds, opt.frames, model, &j, opt.sensor,
                                         image);
             !s.ok()) {
    std::cerr << "asu_semantic_bench: " << s.message() << "\n";
    return 1;
  }
  j["model_path"] = opt.model_path;
  j["seeds"] = opt.seeds;
  j["frames"] = opt.frames;
  j["update_every_frames"] = opt.update_every;
  j["sensor"] = sim::DepthNoiseModelName(opt.sensor.model);
  j["relabel_min_input_change"] = opt.relabel_min_input_change;
  j["scenes"] = scenes;
  j["seconds"] = total.elapsedMs() / 1000.0;
  PrintSummary(opt, figures, total.elapsedMs() / 1000.0);
  if (!opt.json_path.empty()) {
    std::ofstream out(opt.json_path);
    out << j.dump(2) << "\n";
    if (!out) {
      std::cerr << "asu_semantic_bench: " << opt.json_path << ": cannot write\n";
      return 1;
    }
  }
  return 0;
}
