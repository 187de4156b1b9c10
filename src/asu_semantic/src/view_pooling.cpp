#include "asu_semantic/view_pooling.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "asu_semantic/image_model.h"

namespace asu::semantic {

namespace {

constexpr int K = kNumClasses;

// Voxel indices within +-2^20 (52 km at 5 cm) pack into 63 bits, ordered like (x, y, z).
constexpr int kKeyBits = 21;
constexpr int kKeyOffset = 1 << (kKeyBits - 1);
constexpr std::uint64_t kKeyMask = (1ull << kKeyBits) - 1;

bool Packable(const VoxelIndex& v) {
  return (v.array() >= -kKeyOffset).all() && (v.array() < kKeyOffset).all();
}
std::uint64_t Pack(const VoxelIndex& v) {
  return (static_cast<std::uint64_t>(v.x() + kKeyOffset) << (2 * kKeyBits)) |
         (static_cast<std::uint64_t>(v.y() + kKeyOffset) << kKeyBits) |
         static_cast<std::uint64_t>(v.z() + kKeyOffset);
}
VoxelIndex Unpack(std::uint64_t k) {
  return VoxelIndex(static_cast<int>((k >> (2 * kKeyBits)) & kKeyMask) - kKeyOffset,
                    static_cast<int>((k >> kKeyBits) & kKeyMask) - kKeyOffset,
                    static_cast<int>(k & kKeyMask) - kKeyOffset);
}

// The 26 neighbour offsets by ring: 6 faces, 12 edges, 8 corners (a fixed order).
struct Rings {
  std::vector<VoxelIndex> ring[3];
  Rings() {
    for (int z = -1; z <= 1; ++z)
      for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x) {
          const int n = std::abs(x) + std::abs(y) + std::abs(z);
          if (n > 0) ring[n - 1].push_back(VoxelIndex(x, y, z));
        }
  }
};
const Rings kRings;

}  // namespace

ViewPoolingConfig ViewPoolingConfig::ForVolume(const fusion::TsdfConfig& tsdf) {
  ViewPoolingConfig c;
  c.voxel_size_m = tsdf.voxel_size_m;
  c.block_size_voxels = tsdf.block_size_voxels;
  c.min_depth_m = tsdf.min_depth_m;
  c.max_depth_m = tsdf.max_depth_m;
  return c;
}

Status ViewPoolingConfig::validate() const {
  if (!(voxel_size_m > 0.0 && std::isfinite(voxel_size_m)))
    return Status::Error("voxel_size_m: must be > 0, got " + std::to_string(voxel_size_m));
  if (block_size_voxels < 1 || block_size_voxels > 32)
    return Status::Error("block_size_voxels: must be in [1, 32], got " +
                         std::to_string(block_size_voxels));
  if (!(min_depth_m >= 0.0 && max_depth_m > min_depth_m && std::isfinite(max_depth_m)))
    return Status::Error("min_depth_m/max_depth_m: need 0 <= min < max, got " +
                         std::to_string(min_depth_m) + ", " + std::to_string(max_depth_m));
  if (!(min_valid_fraction > 0.0 && min_valid_fraction <= 1.0))
    return Status::Error("min_valid_fraction: must be in (0, 1], got " +
                         std::to_string(min_valid_fraction));
  return Status::Ok();
}

ViewPooling::ViewPooling(const ViewPoolingConfig& config) : config_(config) {
  assert(config.validate().ok());
}

Status ViewPooling::addView(const DepthImageView& depth, const PinholeCamera& camera,
                            const Isometry3d& T_map_optical, const float* prob, ViewStats* stats) {
  if (Status s = camera.validate(); !s.ok()) return Status::Error("camera: " + s.message());
  if (depth.width_px != camera.width_px || depth.height_px != camera.height_px) {
    return Status::Error("depth image " + std::to_string(depth.width_px) + "x" +
                         std::to_string(depth.height_px) + " differs from the camera's " +
                         std::to_string(camera.width_px) + "x" + std::to_string(camera.height_px));
  }
  const int f = depth.width_px / kImageWidthPx;
  if (f < 1 || depth.width_px != f * kImageWidthPx || depth.height_px != f * kImageHeightPx) {
    return Status::Error("depth image " + std::to_string(depth.width_px) + "x" +
                         std::to_string(depth.height_px) +
                         ": expected a multiple of the 160x120 grid with square cells");
  }
  if (!T_map_optical.matrix().allFinite()) return Status::Error("pose: not finite");
  ViewStats st;
  const int min_valid =
      std::max(1, static_cast<int>(std::ceil(config_.min_valid_fraction * f * f - 1e-9)));
  const double s = config_.voxel_size_m;
  hits_.clear();
  depths_.resize(static_cast<std::size_t>(f) * f);
  for (int cy = 0; cy < kImageHeightPx; ++cy)
    for (int cx = 0; cx < kImageWidthPx; ++cx) {
      int n = 0;
      for (int v = cy * f; v < (cy + 1) * f; ++v) {
        const float* row = depth.row(v);
        for (int u = cx * f; u < (cx + 1) * f; ++u) {
          const float d = row[u];
          if (std::isfinite(d) && d > 0.0f) depths_[n++] = d;
        }
      }
      if (n < min_valid) {
        ++st.cells_invalid;
        continue;
      }
      auto mid = depths_.begin() + (n - 1) / 2;
      std::nth_element(depths_.begin(), mid, depths_.begin() + n);
      const double z = *mid;
      if (z < config_.min_depth_m || z > config_.max_depth_m) {
        ++st.cells_out_of_range;
        continue;
      }
      const double centre = 0.5 * (f - 1);
      const Eigen::Vector3d p_map =
          T_map_optical * camera.backProject(cx * f + centre, cy * f + centre, z);
      const VoxelIndex voxel = VoxelIndexOf(p_map, s);
      if (!Packable(voxel)) {  // beyond +-52 km at 5 cm: not a room
        ++st.cells_out_of_range;
        continue;
      }
      hits_.push_back({Pack(voxel), cx + kImageWidthPx * cy});
      ++st.cells_used;
    }
  std::sort(hits_.begin(), hits_.end());  // (voxel, cell) keys are unique: a total order
  float mean[K];
  for (std::size_t i = 0; i < hits_.size();) {
    std::size_t j = i;
    std::fill(mean, mean + K, 0.0f);
    while (j < hits_.size() && hits_[j].key == hits_[i].key) {
      const float* p = prob + static_cast<std::size_t>(hits_[j].cell) * K;
      for (int k = 0; k < K; ++k) mean[k] += p[k];
      ++j;
    }
    const float inv = 1.0f / static_cast<float>(j - i);
    for (int k = 0; k < K; ++k) mean[k] *= inv;
    accumulate(Unpack(hits_[i].key), mean);
    ++st.voxels_hit;
    i = j;
  }
  ++num_views_;
  if (stats) *stats = st;
  return Status::Ok();
}

void ViewPooling::accumulate(const VoxelIndex& v, const float* view_mean) {
  const int b = config_.block_size_voxels;
  const BlockIndex bi = BlockIndexOf(v, b);
  const VoxelIndex local = v - bi * b;
  const int linear = local.x() + b * (local.y() + b * local.z());
  if (!last_block_ || last_index_ != bi) {
    last_block_ = &blocks_[bi];
    last_index_ = bi;
  }
  Block& block = *last_block_;
  if (block.slot.empty()) block.slot.assign(static_cast<std::size_t>(b) * b * b, -1);
  std::int16_t& slot = block.slot[linear];
  if (slot < 0) {
    slot = static_cast<std::int16_t>(block.views.size());
    block.views.push_back(0);
    block.acc.resize(block.acc.size() + K, 0.0f);
    ++num_voxels_;
  }
  float* acc = block.acc.data() + static_cast<std::size_t>(slot) * K;
  if (config_.mode == ViewPoolingMode::kMean) {
    for (int k = 0; k < K; ++k) acc[k] += view_mean[k];
  } else {
    for (int k = 0; k < K; ++k) acc[k] = std::max(acc[k], view_mean[k]);
  }
  ++block.views[slot];
}

const float* ViewPooling::find(const VoxelIndex& v, std::uint32_t* views) const {
  const int b = config_.block_size_voxels;
  const BlockIndex bi = BlockIndexOf(v, b);
  const auto it = blocks_.find(bi);
  if (it == blocks_.end()) return nullptr;
  const VoxelIndex local = v - bi * b;
  const std::int16_t slot = it->second.slot[local.x() + b * (local.y() + b * local.z())];
  if (slot < 0) return nullptr;
  *views = it->second.views[slot];
  return it->second.acc.data() + static_cast<std::size_t>(slot) * K;
}

namespace {

// acc (sum of view means, or maxima) -> a distribution.
void Normalise(const float* acc, float* out) {
  double sum = 0.0;
  for (int k = 0; k < K; ++k) sum += acc[k];
  if (!(sum > 0.0)) {
    std::fill(out, out + K, 1.0f / K);
    return;
  }
  for (int k = 0; k < K; ++k) out[k] = static_cast<float>(acc[k] / sum);
}

}  // namespace

bool ViewPooling::pooled(const VoxelIndex& v, float* out, int* views) const {
  std::uint32_t n = 0;
  const float* acc = find(v, &n);
  *views = 0;
  if (!acc) return false;
  Normalise(acc, out);
  *views = static_cast<int>(n);
  return true;
}

bool ViewPooling::pooledNear(const VoxelIndex& v, float* out, int* views, int* ring) const {
  if (pooled(v, out, views)) {
    if (ring) *ring = 0;
    return true;
  }
  float merged[K];
  for (int r = 0; r < 3; ++r) {
    std::fill(merged, merged + K, 0.0f);
    std::uint32_t total = 0;
    for (const VoxelIndex& d : kRings.ring[r]) {
      std::uint32_t n = 0;
      const float* acc = find(v + d, &n);
      if (!acc) continue;
      total += n;
      if (config_.mode == ViewPoolingMode::kMean) {
        for (int k = 0; k < K; ++k) merged[k] += acc[k];
      } else {
        for (int k = 0; k < K; ++k) merged[k] = std::max(merged[k], acc[k]);
      }
    }
    if (total == 0) continue;
    Normalise(merged, out);
    *views = static_cast<int>(total);
    if (ring) *ring = r + 1;
    return true;
  }
  return false;
}

std::size_t ViewPooling::memoryBytes() const {
  std::size_t bytes = blocks_.bucket_count() * sizeof(void*);
  for (const auto& kv : blocks_) {
    const Block& b = kv.second;
    bytes += sizeof(kv) + 2 * sizeof(void*) + b.slot.capacity() * sizeof(std::int16_t) +
             b.acc.capacity() * sizeof(float) + b.views.capacity() * sizeof(std::uint32_t);
  }
  return bytes;
}

void ViewPooling::clear() {
  blocks_.clear();
  last_block_ = nullptr;
  num_views_ = 0;
  num_voxels_ = 0;
}

void CombineViewEvidence(const float* p3d, const float* pooled, int views, double weight,
                         float* out, double eps) {
  if (views <= 0 || weight == 0.0) {
    std::copy(p3d, p3d + K, out);
    return;
  }
  double l[K];
  double m = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < K; ++k) {
    l[k] = p3d[k] > 0.0f ? std::log(static_cast<double>(p3d[k])) +
                               weight * std::log(static_cast<double>(pooled[k]) + eps)
                         : -std::numeric_limits<double>::infinity();
    m = std::max(m, l[k]);
  }
  double sum = 0.0;
  for (int k = 0; k < K; ++k) {
    l[k] = std::exp(l[k] - m);
    sum += l[k];
  }
  for (int k = 0; k < K; ++k) out[k] = static_cast<float>(l[k] / sum);
}

}  // namespace asu::semantic
