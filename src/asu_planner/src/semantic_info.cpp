#include "asu_planner/semantic_info.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <tuple>

namespace asu::planner {
namespace {

constexpr double kQuantaPerNat = 4294967296.0;  // 2^32, as InfoGrid's total

bool CellLess(const CellIndex& a, const CellIndex& b) {
  return std::make_tuple(a.x(), a.y(), a.z()) < std::make_tuple(b.x(), b.y(), b.z());
}

int ArgMax(const float* p, int n) {
  int best = 0;  // ties: the lowest class id, as asu_semantic's labelling
  for (int s = 1; s < n; ++s) {
    if (p[s] > p[best]) best = s;
  }
  return best;
}

}  // namespace

double DistributionEntropyNats(const float* p, int num_classes) {
  double h = 0.0;
  for (int s = 0; s < num_classes; ++s) {
    const double ps = p[s];
    if (ps > 0.0) h -= ps * std::log(ps);
  }
  return h;
}

double SemanticInformationNats(const float* prev, const float* current, int num_classes) {
  if (num_classes <= 0) return 0.0;
  const double h_new = DistributionEntropyNats(current, num_classes);
  if (prev == nullptr) return h_new;  // first labelling: from nothing to p_new
  const int label_prev = ArgMax(prev, num_classes);
  const int label_new = ArgMax(current, num_classes);
  if (label_prev == label_new) {
    return std::max(0.0, DistributionEntropyNats(prev, num_classes) - h_new);
  }
  if (current[label_new] > prev[label_prev]) return h_new;
  return 0.0;
}

SemanticInfoLayer::SemanticInfoLayer(InfoGrid* grid) : grid_(grid) { assert(grid_ != nullptr); }

void SemanticInfoLayer::setBlock(const SemanticBlockView& block) {
  if (blocks_.empty()) block_size_voxels_ = block.block_size_voxels;
  assert(block.block_size_voxels == block_size_voxels_);  // one grid convention (habit 9)
  const int bs = block.block_size_voxels;
  const std::size_t block_volume = static_cast<std::size_t>(bs) * bs * bs;

  Contribution next;
  for (std::size_t i = 0; i < block.num_voxels && block.num_classes > 0; ++i) {
    const std::size_t linear = block.voxels[i];
    if (linear >= block_volume) continue;  // malformed voxel index: not ours to guess
    const float* p = block.prob + i * block.num_classes;
    const bool has_prev =
        block.prev_prob != nullptr && (block.has_prev == nullptr || block.has_prev[i] != 0);
    const float* prev = has_prev ? block.prev_prob + i * block.num_classes : nullptr;
    const double nats = SemanticInformationNats(prev, p, block.num_classes);
    const int lx = static_cast<int>(linear % bs);
    const int ly = static_cast<int>((linear / bs) % bs);
    const int lz = static_cast<int>(linear / (static_cast<std::size_t>(bs) * bs));
    const CellIndex cell = grid_->cellOfVoxel(block.index * bs + VoxelIndex(lx, ly, lz));
    // A block spans few cells (8 when aligned): a linear search beats a map here.
    auto it = std::find_if(next.cells.begin(), next.cells.end(),
                           [&](const auto& entry) { return entry.first == cell; });
    if (it == next.cells.end()) {
      next.cells.emplace_back(cell, nats);
    } else {
      it->second += nats;
    }
    next.total_quanta += std::llround(nats * kQuantaPerNat);
    ++next.voxels;
  }
  std::sort(next.cells.begin(), next.cells.end(),
            [](const auto& a, const auto& b) { return CellLess(a.first, b.first); });

  std::vector<CellIndex> affected;
  auto old = blocks_.find(block.index);
  if (old != blocks_.end()) {
    for (const auto& entry : old->second.cells) affected.push_back(entry.first);
    total_quanta_ -= old->second.total_quanta;
    num_voxels_ -= old->second.voxels;
    blocks_.erase(old);
  }
  for (const auto& entry : next.cells) affected.push_back(entry.first);
  total_quanta_ += next.total_quanta;
  num_voxels_ += next.voxels;
  if (next.voxels > 0) blocks_.emplace(block.index, std::move(next));

  std::sort(affected.begin(), affected.end(), CellLess);
  affected.erase(std::unique(affected.begin(), affected.end()), affected.end());
  for (const CellIndex& c : affected) writeCell(c);
}

void SemanticInfoLayer::removeBlock(const BlockIndex& index) {
  auto it = blocks_.find(index);
  if (it == blocks_.end()) return;
  const Contribution gone = std::move(it->second);
  blocks_.erase(it);
  total_quanta_ -= gone.total_quanta;
  num_voxels_ -= gone.voxels;
  for (const auto& entry : gone.cells) writeCell(entry.first);
}

void SemanticInfoLayer::clear() {
  blocks_.clear();
  total_quanta_ = 0;
  num_voxels_ = 0;
  grid_->clearSemantic();
}

double SemanticInfoLayer::totalNats() const { return total_quanta_ / kQuantaPerNat; }

void SemanticInfoLayer::writeCell(const CellIndex& c) {
  const int cv = grid_->cellVoxels();
  const int bs = block_size_voxels_;
  const VoxelIndex lo = c * cv;
  const VoxelIndex hi = lo + VoxelIndex::Constant(cv - 1);
  const BlockIndex b0 = BlockIndexOf(lo, bs), b1 = BlockIndexOf(hi, bs);
  double sum = 0.0;
  for (int x = b0.x(); x <= b1.x(); ++x) {
    for (int y = b0.y(); y <= b1.y(); ++y) {
      for (int z = b0.z(); z <= b1.z(); ++z) {
        auto it = blocks_.find(BlockIndex(x, y, z));
        if (it == blocks_.end()) continue;
        const auto& cells = it->second.cells;
        auto entry = std::lower_bound(
            cells.begin(), cells.end(), c,
            [](const auto& e, const CellIndex& key) { return CellLess(e.first, key); });
        if (entry != cells.end() && entry->first == c) sum += entry->second;
      }
    }
  }
  grid_->setSemantic(c, static_cast<float>(sum));
}

}  // namespace asu::planner
