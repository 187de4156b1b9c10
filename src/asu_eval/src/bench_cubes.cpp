#include "asu_eval/bench_cubes.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <random>

#include "asu_core/class_catalog.h"
#include "asu_core/timing.h"
#include "asu_eval/npy_writer.h"
#include "asu_semantic/semantic_input.h"

namespace asu::semantic {

Status CubeDumpConfig::validate() const {
  if (num_cubes < 1) return Status::Error("num_cubes: must be >= 1");
  if (batch < 1) return Status::Error("batch: must be >= 1");
  if (threads < 1) return Status::Error("threads: must be >= 1");
  if (repeats < 1) return Status::Error("repeats: must be >= 1");
  return Status::Ok();
}

namespace {

// The first n of a seeded Fisher-Yates shuffle (the raw generator: std::shuffle's use of it is
// not specified).
std::vector<BlockIndex> ChooseBlocks(std::vector<BlockIndex> blocks, int n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  for (std::size_t i = blocks.size(); i > 1; --i) {
    std::swap(blocks[i - 1], blocks[rng() % static_cast<std::uint32_t>(i)]);
  }
  blocks.resize(std::min(blocks.size(), static_cast<std::size_t>(n)));
  std::sort(blocks.begin(), blocks.end(), fusion::BlockIndexLess());
  return blocks;
}

}  // namespace

Status DumpPeerCubes(const fusion::TsdfVolume& volume, SemanticModel* model,
                     const CubeDumpConfig& config, const std::string& dir, CubeDumpResult* result) {
  *result = CubeDumpResult();
  if (Status s = config.validate(); !s.ok()) return s;
  if (model->config().max_batch_blocks < config.batch) {
    return Status::Error("batch: the model runs at most " +
                         std::to_string(model->config().max_batch_blocks) + " blocks per call");
  }
  std::vector<BlockIndex> surface;
  for (const BlockIndex& b : volume.blockIndices()) {
    if (HasSurfaceVoxel(volume, *volume.findBlock(b))) surface.push_back(b);
  }
  const std::vector<BlockIndex> blocks = ChooseBlocks(surface, config.num_cubes, config.seed);
  const int n = static_cast<int>(blocks.size());
  if (n == 0) return Status::Error("the volume has no block with a surface voxel");
  std::vector<float> cubes(static_cast<std::size_t>(n) * kInputFloats);
  for (int i = 0; i < n; ++i) EncodeBlockInput(volume, blocks[i], cubes.data() + i * kInputFloats);

  const int threads_before = cv::getNumThreads();
  cv::setNumThreads(config.threads);
  std::vector<float> logits, scratch;
  Status status = model->infer(cubes.data(), std::min(n, config.batch), &scratch);  // warm-up
  std::vector<double> call_ms;
  for (int r = 0; r < config.repeats && status.ok(); ++r) {
    for (int i = 0; i + config.batch <= n && status.ok(); i += config.batch) {
      Stopwatch watch;
      status = model->infer(cubes.data() + static_cast<std::size_t>(i) * kInputFloats, config.batch,
                            &scratch);
      call_ms.push_back(watch.elapsedMs());
    }
  }
  if (status.ok()) status = model->infer(cubes.data(), n, &logits);
  cv::setNumThreads(threads_before);
  if (!status.ok()) return status;
  if (!call_ms.empty()) {
    std::sort(call_ms.begin(), call_ms.end());
    result->batch_ms_median = call_ms[call_ms.size() / 2];
    result->ms_per_block = result->batch_ms_median / config.batch;
  }
  result->num_cubes = n;
  result->timed_calls = static_cast<int>(call_ms.size());

  namespace fs = std::filesystem;
  const std::size_t un = static_cast<std::size_t>(n);
  const std::size_t side = kInputSizeVoxels;
  if (Status s = WriteNpy((fs::path(dir) / "cubes.npy").string(),
                          {un, std::size_t{kInputChannels}, side, side, side}, cubes);
      !s.ok()) {
    return s;
  }
  if (Status s = WriteNpy((fs::path(dir) / "opencv_logits.npy").string(),
                          {un, std::size_t{kNumClasses}, std::size_t{kBlockVoxels}}, logits);
      !s.ok()) {
    return s;
  }
  nlohmann::json meta;
  meta["model_path"] = model->config().path;
  meta["num_cubes"] = n;
  meta["batch"] = config.batch;
  meta["threads"] = config.threads;
  meta["repeats"] = config.repeats;
  meta["seed"] = config.seed;
  meta["timed_calls"] = result->timed_calls;
  meta["opencv_batch_ms_median"] = result->batch_ms_median;
  meta["opencv_ms_per_block"] = result->ms_per_block;
  meta["opencv_version"] = CV_VERSION;
  meta["crops"] = {{"cube16_offset", (kInputSizeVoxels - 16) / 2},
                   {"cube10_offset", (kInputSizeVoxels - 10) / 2}};
  for (const BlockIndex& b : blocks) meta["blocks"].push_back({b.x(), b.y(), b.z()});
  const fs::path meta_path = fs::path(dir) / "opencv.json";
  std::ofstream out(meta_path);
  out << meta.dump(2) << "\n";
  if (!out) return Status::Error(meta_path.string() + ": write failed");
  return Status::Ok();
}

}  // namespace asu::semantic
