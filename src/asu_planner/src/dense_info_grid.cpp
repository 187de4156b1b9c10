#include "asu_planner/dense_info_grid.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace asu::planner {

DenseInfoGrid::DenseInfoGrid(const InfoGrid& grid, const CellIndex& lo, const CellIndex& hi,
                             const InfoWeights& weights, int opaque_min_occupied)
    : lo_(lo),
      nx_(std::max(0, hi.x() - lo.x() + 1)),
      ny_(std::max(0, hi.y() - lo.y() + 1)),
      nz_(std::max(0, hi.z() - lo.z() + 1)),
      weights_(weights),
      opaque_min_occupied_(opaque_min_occupied) {
  const std::size_t n = static_cast<std::size_t>(nx_) * ny_ * nz_;
  assert(n < (std::size_t{1} << 31));  // casts keep cell offsets in 32 bits
  info_.assign(n, std::llround(grid.information(nullptr, weights_) * kInfoQuantaPerNat));
  frontier_.assign(n, 0);
  state_.assign(n, 0);
  marks_.assign(n, 0);
  for (const auto& [c, cell] : grid.cells()) {
    if (contains(c)) set(linear(c), grid, &cell);
  }
}

void DenseInfoGrid::set(std::int64_t i, const InfoGrid& grid, const InfoCell* cell) {
  info_[i] = std::llround(grid.information(cell, weights_) * kInfoQuantaPerNat);
  frontier_[i] = cell ? cell->frontier : 0;
  const bool opaque = cell && cell->occupied >= opaque_min_occupied_;
  state_[i] = (state_[i] & kStampMask) | (opaque ? kOpaque : 0u);
}

DenseInfoGrid::Difference DenseInfoGrid::refresh(const InfoGrid& grid, const CellIndex& c) {
  const std::int64_t i = linear(c);
  const std::int64_t info = info_[i];
  const std::int32_t frontier = frontier_[i];
  const bool was_opaque = opaque(i);
  set(i, grid, grid.find(c));
  Difference d;
  d.info = info_[i] - info;
  d.frontier = frontier_[i] - frontier;
  d.opacity = opaque(i) != was_opaque;
  return d;
}

std::uint32_t DenseInfoGrid::nextStamp() {
  if (++stamp_ > kStampMask) {  // wrapped: an old stamp could equal a new one
    for (std::uint32_t& s : state_) s &= kOpaque;
    stamp_ = 1;
  }
  return stamp_;
}

}  // namespace asu::planner
