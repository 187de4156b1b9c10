#include "asu_semantic/image_model.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include "asu_core/class_catalog.h"

namespace asu::semantic {

namespace {

const char* const kInputName = "rgb";
const char* const kOutputName = "logits";

std::string ShapeText(const cv::Mat& m) {
  std::string s;
  for (int d = 0; d < m.dims; ++d) s += (d ? "x" : "") + std::to_string(m.size[d]);
  return s.empty() ? "empty" : s;
}

}  // namespace

struct ImageModel::Impl {
  cv::dnn::Net net;
  cv::Mat small;           // 160 x 120 RGB bytes (resize scratch)
  std::vector<float> chw;  // the input blob
};

Status ImageModelConfig::validate() const {
  if (path.empty()) return Status::Error("image_model_path: empty");
  if (num_threads < 0 || num_threads > 256)
    return Status::Error("num_threads: must be in [0, 256], got " + std::to_string(num_threads));
  return Status::Ok();
}

ImageModel::ImageModel() : impl_(std::make_unique<Impl>()) {}
ImageModel::~ImageModel() = default;

Status ImageModel::Load(const ImageModelConfig& config, std::unique_ptr<ImageModel>* model) {
  if (Status s = config.validate(); !s.ok()) return s;
  const std::string& path = config.path;
  if (!std::ifstream(path).good()) {
    return Status::Error("image model " + path + ": cannot open the file");
  }
  std::unique_ptr<ImageModel> m(new ImageModel());
  m->config_ = config;
  const cv::utils::logging::LogLevel level =
      cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  Status probe = Status::Ok();
  try {
    m->impl_->net = cv::dnn::readNetFromONNX(path);
    if (m->impl_->net.empty()) {
      probe = Status::Error("image model " + path + ": empty network");
    } else {
      if (config.num_threads > 0) cv::setNumThreads(config.num_threads);
      // Probe with one black image: checks the input and output names, channels and shapes.
      const std::vector<float> zeros(3 * kImageCells, 0.0f);
      std::vector<float> prob;
      if (Status s = m->forward(zeros.data(), &prob); !s.ok()) {
        probe = Status::Error("image model " + path + ": " + s.message());
      }
    }
  } catch (const cv::Exception& e) {
    probe = Status::Error("image model " + path + ": not a readable ONNX network taking `" +
                          kInputName + "` 1x3x120x160 and giving `" + kOutputName + "` (" + e.msg +
                          ")");
  }
  cv::utils::logging::setLogLevel(level);
  if (!probe.ok()) return probe;
  m->forward_calls_ = 0;
  *model = std::move(m);
  return Status::Ok();
}

Status ImageModel::forward(const float* chw, std::vector<float>* prob) {
  const int dims[4] = {1, 3, kImageHeightPx, kImageWidthPx};
  impl_->net.setInput(cv::Mat(4, dims, CV_32F, const_cast<float*>(chw)), kInputName);
  cv::Mat out = impl_->net.forward(kOutputName);
  ++forward_calls_;
  constexpr int K = kNumClasses;
  if (out.dims != 4 || out.size[0] != 1 || out.size[1] != K || out.size[2] != kImageHeightPx ||
      out.size[3] != kImageWidthPx || out.type() != CV_32F || !out.isContinuous()) {
    return Status::Error("output `logits` is " + ShapeText(out) + ", expected 1x" +
                         std::to_string(K) + "x120x160 (the catalog's " + std::to_string(K) +
                         " classes at 160x120)");
  }
  prob->resize(static_cast<std::size_t>(kImageCells) * K);
  const float* logits = out.ptr<float>();  // class-major planes
  float* p = prob->data();
  for (int c = 0; c < kImageCells; ++c, p += K) {
    float m = logits[c];
    for (int k = 1; k < K; ++k) m = std::max(m, logits[k * kImageCells + c]);
    float sum = 0.0f;
    for (int k = 0; k < K; ++k) {
      p[k] = std::exp(logits[k * kImageCells + c] - m);
      sum += p[k];
    }
    const float inv = 1.0f / sum;
    for (int k = 0; k < K; ++k) p[k] *= inv;
  }
  return Status::Ok();
}

Status ImageModel::infer(const std::uint8_t* rgb, int width_px, int height_px,
                         std::vector<float>* prob) {
  if (width_px < kImageWidthPx || height_px < kImageHeightPx ||
      static_cast<long>(width_px) * 3 != static_cast<long>(height_px) * 4) {
    return Status::Error("image " + std::to_string(width_px) + "x" + std::to_string(height_px) +
                         ": expected 4:3 and at least 160x120");
  }
  Impl& d = *impl_;
  const cv::Mat full(height_px, width_px, CV_8UC3, const_cast<std::uint8_t*>(rgb));
  const cv::Mat* src = &full;
  if (width_px != kImageWidthPx) {
    cv::resize(full, d.small, cv::Size(kImageWidthPx, kImageHeightPx), 0, 0, cv::INTER_AREA);
    src = &d.small;
  }
  d.chw.resize(3 * kImageCells);
  for (int y = 0; y < kImageHeightPx; ++y) {
    const std::uint8_t* row = src->ptr<std::uint8_t>(y);
    for (int x = 0; x < kImageWidthPx; ++x)
      for (int c = 0; c < 3; ++c)
        d.chw[c * kImageCells + y * kImageWidthPx + x] = row[3 * x + c] * (1.0f / 255.0f);
  }
  try {
    return forward(d.chw.data(), prob);
  } catch (const cv::Exception& e) {
    return Status::Error(std::string("image network forward failed: ") + e.what());
  }
}

}  // namespace asu::semantic
