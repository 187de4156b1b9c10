#include "asu_semantic/semantic_map.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "asu_core/timing.h"
#include "asu_semantic/semantic_input.h"

namespace asu::semantic {

namespace {

bool AllFinite(const fusion::TsdfBlock& block) {
  for (std::size_t i = 0; i < block.tsdf_m.size(); ++i)
    if (!std::isfinite(block.tsdf_m[i]) || !std::isfinite(block.weight[i])) return false;
  return true;
}

double EntropyNats(const float* p) {
  double h = 0.0;
  for (int k = 0; k < kNumClasses; ++k)
    if (p[k] > 0.0f) h -= static_cast<double>(p[k]) * std::log(static_cast<double>(p[k]));
  return h;
}

// Result of one block from its logits (kNumClasses x kBlockVoxels), keeping the history of `old`.
void StoreBlock(const fusion::TsdfVolume& volume, const fusion::TsdfBlock& tsdf,
                const float* logits, std::uint64_t update, const SemanticBlock* old,
                SemanticBlock* out) {
  out->index = tsdf.index;
  out->updated = update;
  out->voxels.clear();
  std::uint8_t mask[kBlockVoxels];
  SurfaceMask(volume, tsdf, mask);
  for (int v = 0; v < kBlockVoxels; ++v)
    if (mask[v]) out->voxels.push_back(static_cast<std::uint16_t>(v));
  const std::size_t n = out->voxels.size();
  out->prob.assign(n * kNumClasses, 0.0f);
  out->prev_prob.assign(n * kNumClasses, 0.0f);
  out->has_prev.assign(n, 0);
  out->label.assign(n, 0);
  out->entropy_nats = 0.0;
  std::size_t j = 0;  // walks old->voxels (both sorted)
  for (std::size_t i = 0; i < n; ++i) {
    const int v = out->voxels[i];
    float* p = out->prob.data() + i * kNumClasses;
    Softmax(logits + v, kBlockVoxels, p);
    out->label[i] = static_cast<ClassId>(std::max_element(p, p + kNumClasses) - p);
    out->entropy_nats += EntropyNats(p);
    if (!old) continue;
    while (j < old->voxels.size() && old->voxels[j] < v) ++j;
    if (j == old->voxels.size() || old->voxels[j] != v) continue;
    const float* p_old = old->probOf(j);
    float* prev = out->prev_prob.data() + i * kNumClasses;
    if (std::memcmp(p_old, p, sizeof(float) * kNumClasses) != 0) {
      std::memcpy(prev, p_old, sizeof(float) * kNumClasses);
      out->has_prev[i] = 1;
    } else if (old->has_prev[j]) {
      std::memcpy(prev, old->prevProbOf(j), sizeof(float) * kNumClasses);
      out->has_prev[i] = 1;
    }
  }
}

}  // namespace

Status SemanticMapConfig::validate() const {
  if (!(relabel_min_input_change >= 0.0 && relabel_min_input_change < 1.0)) {
    return Status::Error("relabel_min_input_change must be in [0, 1) (got " +
                         std::to_string(relabel_min_input_change) + ")");
  }
  return Status::Ok();
}

SemanticMap::SemanticMap(std::shared_ptr<SemanticModel> model, const SemanticMapConfig& config)
    : model_(std::move(model)), config_(config) {}

void SemanticMap::markNeighbourhood(const BlockIndex& b) {
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) dirty_.insert(b + BlockIndex(dx, dy, dz));
}

void SemanticMap::markChanged(const std::vector<BlockIndex>& changed) {
  for (const BlockIndex& b : changed) markNeighbourhood(b);
}

bool SemanticMap::changedBeyondGate(const fusion::TsdfVolume& volume,
                                    const fusion::TsdfBlock* block) const {
  auto it = snapshots_.find(block->index);
  if (it == snapshots_.end()) return true;
  const InputSnapshot& snap = it->second;
  if (snap.tsdf_m.size() != block->tsdf_m.size()) return true;
  const float max_tsdf_m = static_cast<float>(config_.relabel_min_input_change *
                                              volume.config().truncation_distance_m);
  const int max_rgb = static_cast<int>(config_.relabel_min_input_change * 255.0);
  for (std::size_t v = 0; v < block->tsdf_m.size(); ++v) {
    const float w = block->weight[v], d = block->tsdf_m[v], ref = snap.tsdf_m[v];
    if (!std::isfinite(w) || !std::isfinite(d)) return true;  // update() reports it
    const bool observed = w > 0.0f;
    if (observed != !std::isnan(ref)) return true;
    if (!observed) continue;
    if (std::fabs(d - ref) > max_tsdf_m) return true;
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(block->rgb[3 * v + c]) - int(snap.rgb[3 * v + c])) > max_rgb) return true;
  }
  return false;
}

void SemanticMap::takeSnapshot(const fusion::TsdfBlock& block) {
  InputSnapshot& snap = snapshots_[block.index];
  snap.tsdf_m.resize(block.tsdf_m.size());
  for (std::size_t v = 0; v < block.tsdf_m.size(); ++v)
    snap.tsdf_m[v] = block.weight[v] > 0.0f ? block.tsdf_m[v] : std::nanf("");
  snap.rgb = block.rgb;
}

void SemanticMap::markChanged(const fusion::TsdfVolume& volume,
                              const std::vector<BlockIndex>& changed) {
  if (config_.relabel_min_input_change <= 0.0) {
    markChanged(changed);
    return;
  }
  for (const BlockIndex& b : changed) {
    const fusion::TsdfBlock* block = volume.findBlock(b);
    if (!block) {
      snapshots_.erase(b);
      markNeighbourhood(b);
    } else if (changedBeyondGate(volume, block)) {
      takeSnapshot(*block);
      markNeighbourhood(b);
    } else {
      ++changes_gated_;
    }
  }
}

void SemanticMap::markAll(const fusion::TsdfVolume& volume) {
  for (const auto& kv : volume.blocks()) dirty_.insert(kv.first);
  for (const auto& kv : blocks_) dirty_.insert(kv.first);
  if (config_.relabel_min_input_change > 0.0) {
    snapshots_.clear();
    for (const auto& kv : volume.blocks()) takeSnapshot(*kv.second);
  }
}

void SemanticMap::clear() {
  blocks_.clear();
  dirty_.clear();
  snapshots_.clear();
  changes_gated_ = 0;
  surface_voxels_ = 0;
  total_entropy_ = 0.0;
}

const SemanticBlock* SemanticMap::findBlock(const BlockIndex& index) const {
  auto it = blocks_.find(index);
  return it == blocks_.end() ? nullptr : &it->second;
}

std::vector<BlockIndex> SemanticMap::blockIndices() const {
  std::vector<BlockIndex> out;
  out.reserve(blocks_.size());
  for (const auto& kv : blocks_) out.push_back(kv.first);
  std::sort(out.begin(), out.end(), fusion::BlockIndexLess());
  return out;
}

Status SemanticMap::update(const fusion::TsdfVolume& volume, SemanticUpdateStats* stats,
                           std::vector<BlockIndex>* updated) {
  Stopwatch total;
  SemanticUpdateStats st;
  if (!VolumeMatchesNetwork(volume.config()))
    return Status::Error("the TSDF volume has " + std::to_string(volume.config().block_size_voxels) +
                         "^3 blocks; the network labels 8^3 blocks");
  if (updated) updated->clear();
  // Choose the work: blocks to drop, blocks to compute (in block order).
  std::vector<const fusion::TsdfBlock*> work;
  std::vector<BlockIndex> done;
  for (const BlockIndex& b : dirty_) {
    if (config_.max_blocks_per_update && work.size() >= config_.max_blocks_per_update) break;
    done.push_back(b);
    const fusion::TsdfBlock* block = volume.findBlock(b);
    if (block && !AllFinite(*block)) {
      ++st.nan_blocks_skipped;
      continue;
    }
    if (!block || !HasSurfaceVoxel(volume, *block)) {
      auto it = blocks_.find(b);
      if (it != blocks_.end()) {
        surface_voxels_ -= it->second.numVoxels();
        total_entropy_ -= it->second.entropy_nats;
        blocks_.erase(it);
        ++st.blocks_removed;
        if (updated) updated->push_back(b);
      }
      continue;
    }
    work.push_back(block);
  }
  // Run the network chunk by chunk (bounded scratch), then store.
  const std::size_t chunk = static_cast<std::size_t>(model_->config().max_batch_blocks);
  std::vector<SemanticBlock> results(work.size());
  for (std::size_t i = 0; i < work.size(); i += chunk) {
    const std::size_t m = std::min(chunk, work.size() - i);
    Stopwatch enc;
    cubes_.resize(m * kInputFloats);
    for (std::size_t j = 0; j < m; ++j) {
      int nonfinite = 0;
      EncodeBlockInput(volume, work[i + j]->index, cubes_.data() + j * kInputFloats, &nonfinite);
      st.nonfinite_voxels += static_cast<std::size_t>(nonfinite);
    }
    st.encode_ms += enc.elapsedMs();
    Stopwatch net;
    if (Status s = model_->infer(cubes_.data(), static_cast<int>(m), &logits_); !s.ok()) return s;
    st.network_ms += net.elapsedMs();
    Stopwatch store;
    for (std::size_t j = 0; j < m; ++j) {
      const fusion::TsdfBlock& block = *work[i + j];
      StoreBlock(volume, block, logits_.data() + j * kNumClasses * kBlockVoxels,
                 update_count_ + 1, findBlock(block.index), &results[i + j]);
    }
    st.store_ms += store.elapsedMs();
  }
  // Commit: nothing above changed the map, so a network error leaves it as it was.
  ++update_count_;
  for (SemanticBlock& r : results) {
    auto it = blocks_.find(r.index);
    if (it != blocks_.end()) {
      surface_voxels_ -= it->second.numVoxels();
      total_entropy_ -= it->second.entropy_nats;
    }
    surface_voxels_ += r.numVoxels();
    total_entropy_ += r.entropy_nats;
    if (updated) updated->push_back(r.index);
    const BlockIndex index = r.index;
    blocks_[index] = std::move(r);
  }
  for (const BlockIndex& b : done) dirty_.erase(b);
  if (total_entropy_ < 0.0) total_entropy_ = 0.0;  // rounding of the running sum
  if (updated) std::sort(updated->begin(), updated->end(), fusion::BlockIndexLess());
  st.blocks_recomputed = work.size();
  st.blocks_reused = blocks_.size() - std::min(blocks_.size(), work.size());
  st.blocks_pending = dirty_.size();
  st.changes_gated = changes_gated_;
  changes_gated_ = 0;
  st.surface_voxels = surface_voxels_;
  st.total_ms = total.elapsedMs();
  if (stats) *stats = st;
  return Status::Ok();
}

}  // namespace asu::semantic
