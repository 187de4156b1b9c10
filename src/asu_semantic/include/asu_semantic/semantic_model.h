// The semantic network (training/asu_semnet/model.py) loaded from ONNX and run by OpenCV DNN.
//
// The ONNX file takes the block's 24^3 cube and its 16^3 and 10^3 centre crops and returns three
// score tensors (coarse 0.20 m cells, mid 0.10 m cells, fine voxels); a voxel's logits are the sum
// of the three scores that cover it (model.py documents the layout). Loading checks the file
// against the catalog: the input channel count must be kInputChannels and the class count
// kNumClasses, or the model is refused with a message naming the path.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "asu_core/status.h"

namespace asu::semantic {

struct SemanticModelConfig {
  std::string path;        // the .onnx file
  int max_batch_blocks = 64;  // blocks per forward call (OpenCV DNN has a large per-call cost)
  int num_threads = 0;        // OpenCV threads (0 = leave OpenCV's default)
  Status validate() const;    // names the field
};

class SemanticModel {
 public:
  ~SemanticModel();
  // Reads and probes the model; on failure *model is untouched and the message names the path.
  static Status Load(const SemanticModelConfig& config, std::unique_ptr<SemanticModel>* model);

  // Logits of n blocks: cubes holds n * kInputFloats floats (EncodeBlockInput's layout); logits
  // receives n * kNumClasses * kBlockVoxels floats, block-major, then class, then voxel
  // (linear index x + 8 * (y + 8 * z)). Runs in batches of max_batch_blocks.
  Status infer(const float* cubes, int n, std::vector<float>* logits);

  const SemanticModelConfig& config() const { return config_; }
  // The number of forward calls made so far (for statistics).
  long forwardCalls() const { return forward_calls_; }

 private:
  SemanticModel();
  Status inferBatch(const float* cubes, int n, float* logits);
  struct Impl;
  std::unique_ptr<Impl> impl_;
  SemanticModelConfig config_;
  long forward_calls_ = 0;
};

// Softmax of kNumClasses logits (numerically stable).
void Softmax(const float* logits, int stride, float* prob);

}  // namespace asu::semantic
