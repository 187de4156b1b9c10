#include "asu_semantic/semantic_model.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/dnn.hpp>

#include "asu_core/class_catalog.h"
#include "asu_semantic/semantic_input.h"

namespace asu::semantic {

namespace {

constexpr int kMidSize = 16;   // centre crop of the mid path
constexpr int kFineSize = 10;  // centre crop of the fine path
constexpr int kCoarseCell = 4;
constexpr int kMidCell = 2;
const char* const kInputNames[3] = {"cube24", "cube16", "cube10"};
const std::vector<cv::String> kOutputNames = {"coarse_scores", "mid_scores", "fine_scores"};

// Copies the centre crop of side `size` of every channel of n cubes.
void CropCubes(const float* cubes, int n, int size, float* out) {
  const int a = (kInputSizeVoxels - size) / 2;
  constexpr int s = kInputSizeVoxels;
  for (int b = 0; b < n; ++b)
    for (int c = 0; c < kInputChannels; ++c) {
      const float* src = cubes + (static_cast<long>(b) * kInputChannels + c) * kInputVoxels;
      for (int z = 0; z < size; ++z)
        for (int y = 0; y < size; ++y) {
          std::memcpy(out, src + (a + z) * s * s + (a + y) * s + a, sizeof(float) * size);
          out += size;
        }
    }
}

cv::Mat Blob(int n, int size, const float* data) {
  const int dims[5] = {n, kInputChannels, size, size, size};
  return cv::Mat(5, dims, CV_32F, const_cast<float*>(data));
}

bool HasShape(const cv::Mat& m, int n, int channels, int cells) {
  return m.dims == 5 && m.size[0] == n && m.size[1] == channels && m.size[2] == cells &&
         m.size[3] == cells && m.size[4] == cells && m.type() == CV_32F && m.isContinuous();
}

}  // namespace

struct SemanticModel::Impl {
  cv::dnn::Net net;
  std::vector<float> mid, fine;  // crop scratch
};

Status SemanticModelConfig::validate() const {
  if (path.empty()) return Status::Error("model_path: empty");
  if (max_batch_blocks < 1 || max_batch_blocks > 4096)
    return Status::Error("max_batch_blocks: must be in [1, 4096], got " +
                         std::to_string(max_batch_blocks));
  if (num_threads < 0 || num_threads > 256)
    return Status::Error("num_threads: must be in [0, 256], got " + std::to_string(num_threads));
  return Status::Ok();
}

SemanticModel::SemanticModel() : impl_(std::make_unique<Impl>()) {}
SemanticModel::~SemanticModel() = default;

Status SemanticModel::Load(const SemanticModelConfig& config,
                           std::unique_ptr<SemanticModel>* model) {
  if (Status s = config.validate(); !s.ok()) return s;
  const std::string& path = config.path;
  if (!std::ifstream(path).good()) return Status::Error("model " + path + ": cannot open the file");
  std::unique_ptr<SemanticModel> m(new SemanticModel());
  m->config_ = config;
  try {
    m->impl_->net = cv::dnn::readNetFromONNX(path);
  } catch (const cv::Exception& e) {
    return Status::Error("model " + path + ": not a readable ONNX network (" + e.what() + ")");
  }
  if (m->impl_->net.empty()) return Status::Error("model " + path + ": empty network");
  if (config.num_threads > 0) cv::setNumThreads(config.num_threads);
  // Probe with one all-unobserved cube: this checks the input channel count and the outputs.
  // OpenCV logs its own errors of a failing probe; our message says what matters.
  std::vector<float> cube(kInputFloats, 0.0f);
  const cv::utils::logging::LogLevel level =
      cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  Status probe = Status::Ok();
  try {
    if (Status s = m->inferBatch(cube.data(), 1, nullptr); !s.ok())
      probe = Status::Error("model " + path + ": " + s.message());
  } catch (const cv::Exception& e) {
    probe = Status::Error("model " + path + ": does not run on " + std::to_string(kInputChannels) +
                          "-channel 24^3 cubes (the input of semantic_input.h): " + e.msg);
  }
  cv::utils::logging::setLogLevel(level);
  if (!probe.ok()) return probe;
  m->forward_calls_ = 0;
  *model = std::move(m);
  return Status::Ok();
}

Status SemanticModel::inferBatch(const float* cubes, int n, float* logits) {
  Impl& d = *impl_;
  d.mid.resize(static_cast<std::size_t>(n) * kInputChannels * kMidSize * kMidSize * kMidSize);
  d.fine.resize(static_cast<std::size_t>(n) * kInputChannels * kFineSize * kFineSize * kFineSize);
  CropCubes(cubes, n, kMidSize, d.mid.data());
  CropCubes(cubes, n, kFineSize, d.fine.data());
  d.net.setInput(Blob(n, kInputSizeVoxels, cubes), kInputNames[0]);
  d.net.setInput(Blob(n, kMidSize, d.mid.data()), kInputNames[1]);
  d.net.setInput(Blob(n, kFineSize, d.fine.data()), kInputNames[2]);
  std::vector<cv::Mat> out;
  d.net.forward(out, kOutputNames);
  ++forward_calls_;
  constexpr int K = kNumClasses;
  constexpr int s = kBlockSizeVoxels;
  const int coarse_cells = s / kCoarseCell, mid_cells = s / kMidCell;
  if (out.size() != 3 || !HasShape(out[0], n, K * 64, coarse_cells) ||
      !HasShape(out[1], n, K * 8, mid_cells) || !HasShape(out[2], n, K, s)) {
    const cv::Mat& f = out.empty() ? cv::Mat() : out.back();
    return Status::Error("outputs do not match the catalog's " + std::to_string(K) +
                         " classes (fine scores have " +
                         std::to_string(f.dims >= 2 ? f.size[1] : 0) + " channels)");
  }
  if (!logits) return Status::Ok();
  const float* coarse = out[0].ptr<float>();
  const float* mid = out[1].ptr<float>();
  const float* fine = out[2].ptr<float>();
  const int cc3 = coarse_cells * coarse_cells * coarse_cells;
  const int mc3 = mid_cells * mid_cells * mid_cells;
  for (int b = 0; b < n; ++b) {
    float* lb = logits + static_cast<long>(b) * K * kBlockVoxels;
    std::memcpy(lb, fine + static_cast<long>(b) * K * kBlockVoxels, sizeof(float) * K * kBlockVoxels);
    const float* cb = coarse + static_cast<long>(b) * K * 64 * cc3;
    const float* mb = mid + static_cast<long>(b) * K * 8 * mc3;
    for (int z = 0; z < s; ++z)
      for (int y = 0; y < s; ++y)
        for (int x = 0; x < s; ++x) {
          const int v = x + s * (y + s * z);
          const int ccell = (x / 4) + coarse_cells * ((y / 4) + coarse_cells * (z / 4));
          const int csub = ((z % 4) * 4 + (y % 4)) * 4 + (x % 4);
          const int mcell = (x / 2) + mid_cells * ((y / 2) + mid_cells * (z / 2));
          const int msub = ((z % 2) * 2 + (y % 2)) * 2 + (x % 2);
          for (int k = 0; k < K; ++k) {
            lb[k * kBlockVoxels + v] += cb[(k * 64 + csub) * cc3 + ccell] + mb[(k * 8 + msub) * mc3 + mcell];
          }
        }
  }
  return Status::Ok();
}

Status SemanticModel::infer(const float* cubes, int n, std::vector<float>* logits) {
  logits->resize(static_cast<std::size_t>(n) * kNumClasses * kBlockVoxels);
  const int batch = config_.max_batch_blocks;
  for (int i = 0; i < n; i += batch) {
    const int m = std::min(batch, n - i);
    try {
      if (Status s = inferBatch(cubes + static_cast<long>(i) * kInputFloats, m,
                                logits->data() + static_cast<long>(i) * kNumClasses * kBlockVoxels);
          !s.ok())
        return s;
    } catch (const cv::Exception& e) {
      return Status::Error(std::string("network forward failed: ") + e.what());
    }
  }
  return Status::Ok();
}

void Softmax(const float* logits, int stride, float* prob) {
  float m = logits[0];
  for (int k = 1; k < kNumClasses; ++k) m = std::max(m, logits[k * stride]);
  float sum = 0.0f;
  for (int k = 0; k < kNumClasses; ++k) {
    prob[k] = std::exp(logits[k * stride] - m);
    sum += prob[k];
  }
  const float inv = 1.0f / sum;
  for (int k = 0; k < kNumClasses; ++k) prob[k] *= inv;
}

}  // namespace asu::semantic
