#include "asu_planner/info_grid.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <iterator>
#include <string>
#include <tuple>

namespace asu::planner {
namespace {

bool SameCell(const InfoCell& a, const InfoCell& b) {
  return a.known == b.known && a.occupied == b.occupied && a.frontier == b.frontier &&
         a.geometry_info_nats == b.geometry_info_nats &&
         a.semantic_info_nats == b.semantic_info_nats;
}

bool IsEmpty(const InfoCell& c) { return c.known == 0 && c.semantic_info_nats == 0.f; }

// Fixed point (2^-32 nats, as asu_occupancy's entropy totals) makes the total independent of
// the hash map's iteration order: integer addition is associative, double addition is not.
constexpr double kQuantaPerNat = 4294967296.0;
std::int64_t Quantize(double nats) { return std::llround(nats * kQuantaPerNat); }

}  // namespace

Status InfoWeights::validate() const {
  if (!std::isfinite(alpha) || alpha < 0.0) return Status::Error("alpha must be >= 0");
  if (!std::isfinite(beta) || beta < 0.0) return Status::Error("beta must be >= 0");
  if (!std::isfinite(unknown_voxel_info_nats) || unknown_voxel_info_nats < 0.0) {
    return Status::Error("unknown_voxel_info_nats must be >= 0");
  }
  return Status::Ok();
}

InfoGrid::InfoGrid(int cell_voxels, double voxel_size_m)
    : cell_voxels_(cell_voxels),
      voxel_size_m_(voxel_size_m),
      cell_size_m_(cell_voxels * voxel_size_m) {
  assert(cell_voxels >= 1 && cell_voxels <= 40);  // counts are uint16: 40^3 = 64000 voxels
  assert(voxel_size_m > 0.0);
}

void InfoGrid::touch(const CellIndex& c) { changed_.push_back(c); }

void InfoGrid::setGeometry(const CellIndex& c, std::uint16_t known, std::uint16_t occupied,
                           std::uint16_t frontier, float geometry_info_nats) {
  auto it = cells_.find(c);
  InfoCell next = (it == cells_.end()) ? InfoCell() : it->second;
  next.known = known;
  next.occupied = occupied;
  next.frontier = frontier;
  next.geometry_info_nats = geometry_info_nats;
  if (it == cells_.end()) {
    if (IsEmpty(next)) return;  // nothing stored, nothing to store
    cells_.emplace(c, next);
    touch(c);
    return;
  }
  if (SameCell(it->second, next)) return;
  if (IsEmpty(next)) {
    cells_.erase(it);
  } else {
    it->second = next;
  }
  touch(c);
}

void InfoGrid::setSemantic(const CellIndex& c, float semantic_info_nats) {
  auto it = cells_.find(c);
  if (it == cells_.end()) {
    if (semantic_info_nats == 0.f) return;
    InfoCell cell;
    cell.semantic_info_nats = semantic_info_nats;
    cells_.emplace(c, cell);
    touch(c);
    return;
  }
  if (it->second.semantic_info_nats == semantic_info_nats) return;
  it->second.semantic_info_nats = semantic_info_nats;
  if (IsEmpty(it->second)) cells_.erase(it);
  touch(c);
}

void InfoGrid::clearSemantic() {
  for (auto it = cells_.begin(); it != cells_.end();) {
    if (it->second.semantic_info_nats == 0.f) {
      ++it;
      continue;
    }
    touch(it->first);
    it->second.semantic_info_nats = 0.f;
    it = IsEmpty(it->second) ? cells_.erase(it) : std::next(it);
  }
}

const InfoCell* InfoGrid::find(const CellIndex& c) const {
  auto it = cells_.find(c);
  return it == cells_.end() ? nullptr : &it->second;
}

double InfoGrid::information(const CellIndex& c, const InfoWeights& w) const {
  return information(find(c), w);
}

double InfoGrid::information(const InfoCell* cell, const InfoWeights& w) const {
  const double volume = cellVolumeVoxels();
  if (cell == nullptr) return w.beta * volume * w.unknown_voxel_info_nats;
  // Unknown voxels of a partly known cell count only when the cell has frontier voxels (known free
  // next to unknown): otherwise they lie inside walls and objects, behind their observed surface,
  // where no view will ever see them (a wall would keep attracting the robot).
  const double unknown = cell->frontier > 0 ? std::max(0.0, volume - cell->known) : 0.0;
  return w.alpha * cell->semantic_info_nats +
         w.beta * (cell->geometry_info_nats + unknown * w.unknown_voxel_info_nats);
}

double InfoGrid::totalKnownInformation(const InfoWeights& w) const {
  std::int64_t semantic = 0, geometry = 0;
  for (const auto& [index, cell] : cells_) {
    semantic += Quantize(cell.semantic_info_nats);
    geometry += Quantize(cell.geometry_info_nats);
  }
  return w.alpha * (semantic / kQuantaPerNat) + w.beta * (geometry / kQuantaPerNat);
}

std::size_t InfoGrid::numFrontierVoxels() const {
  std::size_t n = 0;
  for (const auto& [index, cell] : cells_) n += cell.frontier;
  return n;
}

std::vector<CellIndex> InfoGrid::takeChanged() {
  std::vector<CellIndex> out;
  out.swap(changed_);
  auto less = [](const CellIndex& a, const CellIndex& b) {
    return std::make_tuple(a.x(), a.y(), a.z()) < std::make_tuple(b.x(), b.y(), b.z());
  };
  std::sort(out.begin(), out.end(), less);
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

CellIndex InfoGrid::cellOfVoxel(const VoxelIndex& v) const {
  return CellIndex(FloorDiv(v.x(), cell_voxels_), FloorDiv(v.y(), cell_voxels_),
                   FloorDiv(v.z(), cell_voxels_));
}

CellIndex InfoGrid::cellOfPoint(const Eigen::Vector3d& p_map_m) const {
  return cellOfVoxel(VoxelIndexOf(p_map_m, voxel_size_m_));
}

}  // namespace asu::planner
