// The 2-D per-pixel classifier of the image path (issue #19, the paper's 2-D module), loaded from
// ONNX and run by OpenCV DNN, as SemanticModel is.
//
// Contract of the ONNX file (fixed): input `rgb`, 1 x 3 x 120 x 160 float32, RGB in [0, 1] (the
// 640 x 480 frame downsampled by 4 with cv::INTER_AREA, i.e. 4 x 4 pixel means); output `logits`,
// 1 x kNumClasses x 120 x 160 (the classes of asu_core/class_catalog.h). Loading probes the network
// with one zero image and refuses it, naming the path, when it does not run, has no `rgb` input or
// `logits` output, or gives another shape or class count.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "asu_core/status.h"

namespace asu::semantic {

constexpr int kImageWidthPx = 160;  // the network's grid ("cells"), 1/4 of 640 x 480
constexpr int kImageHeightPx = 120;
constexpr int kImageCells = kImageWidthPx * kImageHeightPx;

struct ImageModelConfig {
  std::string path;     // the .onnx file
  int num_threads = 0;  // OpenCV threads (0 = leave OpenCV's default; the setting is process-wide)
  Status validate() const;  // names the field
};

class ImageModel {
 public:
  ~ImageModel();
  // Reads and probes the model; on failure *model is untouched and the message names the path.
  static Status Load(const ImageModelConfig& config, std::unique_ptr<ImageModel>* model);

  // Per-cell class probabilities (softmax of the logits) of an RGB image, 3 bytes per pixel
  // R G B, row-major, width_px x height_px with width_px * 3 == height_px * 4 (4:3) and at least
  // 160 x 120: resized to 160 x 120 with cv::INTER_AREA first unless it is that size already.
  // *prob receives kImageCells x kNumClasses floats, cell-major (cell = x + 160 * y), then class.
  // Errors (nothing written): a size that is not 4:3 or smaller than the grid, a failing forward.
  Status infer(const std::uint8_t* rgb, int width_px, int height_px, std::vector<float>* prob);

  const ImageModelConfig& config() const { return config_; }
  long forwardCalls() const { return forward_calls_; }

 private:
  ImageModel();
  Status forward(const float* chw, std::vector<float>* prob);
  struct Impl;
  std::unique_ptr<Impl> impl_;
  ImageModelConfig config_;
  long forward_calls_ = 0;
};

}  // namespace asu::semantic
