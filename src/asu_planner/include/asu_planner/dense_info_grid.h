// The information grid flattened over a box of cells, in the form the view scoring field's casts
// read it (view_scoring_field.h): per cell the information I(c) in fixed point, the frontier
// voxels, and one state word holding the opaque flag and the stamp of the last cast that counted
// the cell (a cast reads both at every step, so they share a cache line). Cells the InfoGrid does
// not store hold the unknown cell's information. Fixed point (2^-24 nats) makes sums of cell
// values exact integers: adding a changed cell's difference to a sum gives what summing afresh
// gives, in any order.
#pragma once

#include <cstdint>
#include <vector>

#include "asu_planner/info_grid.h"

namespace asu::planner {

class DenseInfoGrid {
 public:
  static constexpr double kInfoQuantaPerNat = 16777216.0;   // 2^24: 1e5 cells of 1e4 nats fit
  static constexpr std::uint32_t kOpaque = 0x80000000u;     // state: the opaque flag
  static constexpr std::uint32_t kStampMask = 0x7fffffffu;  // state: the stamp

  // What a refresh changed in a cell (new - old).
  struct Difference {
    std::int64_t info = 0;
    std::int32_t frontier = 0;
    bool opacity = false;
    bool any() const { return info != 0 || frontier != 0 || opacity; }
  };

  // The box [lo, hi] (inclusive) read from grid; cells with occupied >= opaque_min_occupied
  // block the view.
  DenseInfoGrid(const InfoGrid& grid, const CellIndex& lo, const CellIndex& hi,
                const InfoWeights& weights, int opaque_min_occupied);

  bool contains(const CellIndex& c) const {
    return c.x() >= lo_.x() && c.y() >= lo_.y() && c.z() >= lo_.z() && c.x() < lo_.x() + nx_ &&
           c.y() < lo_.y() + ny_ && c.z() < lo_.z() + nz_;
  }
  // Row-major (x fastest) index of a cell inside the box, and the offset of a relative cell.
  std::int64_t linear(const CellIndex& c) const { return offset(c - lo_); }
  std::int64_t offset(const Eigen::Vector3i& d) const {
    return d.x() +
           static_cast<std::int64_t>(nx_) * (d.y() + static_cast<std::int64_t>(ny_) * d.z());
  }
  std::size_t size() const { return info_.size(); }

  // Re-reads cell c (inside the box) from grid.
  Difference refresh(const InfoGrid& grid, const CellIndex& c);

  // A new stamp for a cast (stamps wrap: then every cell's stamp is cleared).
  std::uint32_t nextStamp();

  std::int64_t info(std::int64_t i) const { return info_[i]; }
  std::int32_t frontier(std::int64_t i) const { return frontier_[i]; }
  bool opaque(std::int64_t i) const { return state_[i] & kOpaque; }
  const std::int64_t* infoData() const { return info_.data(); }
  const std::int32_t* frontierData() const { return frontier_.data(); }
  std::uint32_t* stateData() { return state_.data(); }
  // Per cell, free for the field's bookkeeping during an update (0 otherwise).
  std::vector<std::uint32_t>& marks() { return marks_; }
  const std::vector<std::uint32_t>& marks() const { return marks_; }

 private:
  void set(std::int64_t i, const InfoGrid& grid, const InfoCell* cell);
  CellIndex lo_;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  InfoWeights weights_;
  int opaque_min_occupied_ = 1;
  std::vector<std::int64_t> info_;
  std::vector<std::int32_t> frontier_;
  std::vector<std::uint32_t> state_, marks_;
  std::uint32_t stamp_ = 0;
};

}  // namespace asu::planner
