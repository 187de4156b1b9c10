// asu_semantic_image_dataset: writes the training frames of the 2-D appearance network
// (asu_semantic/training/train_image.py; issue #19): per seed, the house and survey of
// asu_semantic_dataset, every k-th frame's RGB and class image downsampled to 160x120 (see
// asu_eval/image_dataset_export.h for the files). Resumable: existing seeds are skipped.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "asu_core/timing.h"
#include "asu_eval/image_dataset_export.h"
#include "asu_eval/image_dataset_options.h"

int main(int argc, char** argv) {
  asu::semantic::ImageDatasetToolOptions options;
  if (asu::Status s = asu::semantic::ParseImageDatasetToolArgs(
          std::vector<std::string>(argv + 1, argv + argc), &options);
      !s.ok()) {
    std::cerr << "asu_semantic_image_dataset: " << s.message() << "\n"
              << asu::semantic::ImageDatasetToolUsage();
    return 2;
  }
  if (options.help) {
    std::cout << asu::semantic::ImageDatasetToolUsage();
    return 0;
  }
  asu::semantic::DatasetExportConfig& dataset = options.config.dataset;
  if (!dataset.model_library_dir.empty()) {  // once for all seeds
    std::vector<std::string> warnings;
    if (asu::Status s = asu::semantic::LoadDatasetModelLibrary(&dataset, &warnings); !s.ok()) {
      std::cerr << "asu_semantic_image_dataset: --model-library: " << s.message() << "\n";
      return 2;
    }
    for (const std::string& w : warnings) std::cerr << "model library: " << w << "\n";
    std::fprintf(stderr, "model library %s: %zu models\n", dataset.model_library_dir.c_str(),
                 dataset.model_library->models.size());
  }
  asu::Stopwatch total;
  std::size_t written = 0, skipped = 0, frames = 0;
  for (std::uint32_t seed : options.seeds) {
    asu::semantic::ImageExportSummary summary;
    if (asu::Status s = asu::semantic::ExportSceneImages(options.config, seed, &summary);
        !s.ok()) {
      std::cerr << "asu_semantic_image_dataset: " << s.message() << "\n";
      return 1;
    }
    if (summary.skipped) {
      ++skipped;
      std::printf("seed %u: exists already\n", seed);
    } else {
      ++written;
      frames += summary.frames_written;
      std::printf("seed %u: area %.1f m2, %d frames, %.1f s (scene %.1f, render %.1f)\n", seed,
                  summary.floor_area_m2, summary.frames_written, summary.seconds,
                  summary.scene_seconds, summary.render_seconds);
    }
    std::fflush(stdout);
  }
  std::printf("done: %zu seeds written (%zu frames), %zu skipped, %.1f s, in %s/%s\n", written,
              frames, skipped, total.elapsedMs() / 1000.0, dataset.out_dir.c_str(),
              dataset.split.c_str());
  return 0;
}
