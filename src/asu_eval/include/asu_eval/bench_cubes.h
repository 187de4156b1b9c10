// The input of the inference-engine comparison of the semantic benchmark: a fixed, seeded set of
// real network inputs with OpenCV DNN's logits and its time per block, written for the
// onnxruntime peer (scripts/onnxruntime_peer.py), which runs the same .onnx on the same cubes.
//   <dir>/cubes.npy          float32 (N, 6, 24, 24, 24)  EncodeBlockInput of N blocks
//   <dir>/opencv_logits.npy  float32 (N, 17, 512)        SemanticModel::infer (voxel x+8(y+8z))
//   <dir>/opencv.json        model path, batch, threads, ms per block, the blocks' indices
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "asu_core/status.h"
#include "asu_core/voxel_grid.h"
#include "asu_fusion/tsdf_volume.h"
#include "asu_semantic/semantic_model.h"

namespace asu::semantic {

struct CubeDumpConfig {
  int num_cubes = 256;  // at most this many (fewer when the volume has fewer surface blocks)
  int batch = 64;       // blocks per timed forward call
  int threads = 1;      // OpenCV threads while timing (restored afterwards)
  int repeats = 3;      // timed passes over all cubes (after one warm-up call)
  std::uint32_t seed = 1;
  Status validate() const;  // names the field
};

struct CubeDumpResult {
  int num_cubes = 0;
  double ms_per_block = 0.0;     // median forward-call time / batch
  double batch_ms_median = 0.0;  // of the timed calls (full batches only)
  int timed_calls = 0;
};

// Chooses blocks with a surface voxel (seeded shuffle of the sorted list), encodes them, runs and
// times the model, writes the three files into dir (which must exist). The model's batch size
// must be >= config.batch so that a timed call is one forward pass.
Status DumpPeerCubes(const fusion::TsdfVolume& volume, SemanticModel* model,
                     const CubeDumpConfig& config, const std::string& dir, CubeDumpResult* result);

}  // namespace asu::semantic
