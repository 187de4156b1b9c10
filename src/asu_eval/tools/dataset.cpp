// asu_semantic_dataset: writes the semantic network's training data (see
// asu_eval/dataset_export.h for the files): per seed, a generated house surveyed with the
// simulated Kinect (kinect_v1 by default), fused into a TSDF volume from poses with a drifting
// localisation error, and exported at several frame counts with the ground-truth targets of its
// surface voxels. Resumable: existing snapshots are skipped. Options: dataset_options.h.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "asu_core/timing.h"
#include "asu_eval/dataset_export.h"
#include "asu_eval/dataset_options.h"

int main(int argc, char** argv) {
  asu::semantic::DatasetToolOptions options;
  if (asu::Status s = asu::semantic::ParseDatasetToolArgs(
          std::vector<std::string>(argv + 1, argv + argc), &options);
      !s.ok()) {
    std::cerr << "asu_semantic_dataset: " << s.message() << "\n"
              << asu::semantic::DatasetToolUsage();
    return 2;
  }
  if (options.help) {
    std::cout << asu::semantic::DatasetToolUsage();
    return 0;
  }
  asu::semantic::DatasetExportConfig& config = options.config;
  if (!config.model_library_dir.empty()) {  // once for all seeds
    std::vector<std::string> warnings;
    if (asu::Status s = asu::semantic::LoadDatasetModelLibrary(&config, &warnings); !s.ok()) {
      std::cerr << "asu_semantic_dataset: --model-library: " << s.message() << "\n";
      return 2;
    }
    for (const std::string& w : warnings) std::cerr << "model library: " << w << "\n";
    std::fprintf(stderr, "model library %s: %zu models\n", config.model_library_dir.c_str(),
                 config.model_library->models.size());
  }
  const std::vector<std::uint32_t>& seeds = options.seeds;

  asu::Stopwatch total;
  std::size_t written = 0, skipped = 0;
  for (std::uint32_t seed : seeds) {
    asu::semantic::SceneExportSummary summary;
    if (asu::Status s = asu::semantic::ExportSceneSnapshots(config, seed, &summary); !s.ok()) {
      std::cerr << "asu_semantic_dataset: " << s.message() << "\n";
      return 1;
    }
    written += summary.snapshots_written;
    skipped += summary.snapshots_skipped;
    if (summary.snapshots_written == 0) {
      std::printf("seed %u: all %d snapshots exist already\n", seed, summary.snapshots_skipped);
      std::fflush(stdout);
      continue;
    }
    std::printf(
        "seed %u: area %.1f m2 (target %.1f), %d frames, %zu blocks, %zu target voxels, "
        "%d snapshots written, %d skipped, %.1f s (scene %.1f, render %.1f, integrate %.1f, "
        "write %.1f)\n",
        seed, summary.floor_area_m2, summary.target_floor_area_m2, summary.frames_integrated,
        summary.last.num_blocks, summary.last.target_voxels, summary.snapshots_written,
        summary.snapshots_skipped, summary.seconds, summary.scene_seconds, summary.render_seconds,
        summary.integrate_seconds, summary.write_seconds);
    const asu::sim::KinectArtifactsStats& d = summary.dropouts;
    if (d.valid_in > 0) {
      const double pct = 100.0 / static_cast<double>(d.valid_in);
      std::printf(
          "  kinect_v1 dropped %.1f %% of the returns: shadow %.1f, edge %.1f, glancing %.1f, "
          "dark %.1f, speckle %.1f\n",
          pct * d.dropped(), pct * d.shadow, pct * d.edge, pct * d.glancing, pct * d.dark,
          pct * d.speckle);
    }
    std::fflush(stdout);
  }
  std::printf("done: %zu seeds, %zu snapshots written, %zu skipped, %.1f s, in %s/%s\n",
              seeds.size(), written, skipped, total.elapsedMs() / 1000.0, config.out_dir.c_str(),
              config.split.c_str());
  return 0;
}
