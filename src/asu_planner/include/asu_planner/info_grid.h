// The planner's information map on a coarse grid (paper Section 3.3, "entropy map H"): cells of
// info_cell_voxels^3 voxels of the shared grid (4 -> 0.2 m cells, aligned to the map origin;
// cell c covers voxels [4c, 4c + 4)). Per cell it holds what the view scoring field needs:
//   - geometry (from asu_occupancy's CoarseInfoLayer): known, occupied and frontier voxel counts
//     and the summed expected geometric information gain of its known voxels (eq. 3-5);
//   - semantics (from SemanticInfoLayer): the summed semantic information of its surface voxels
//     (eq. 6).
// A cell's information is I(c) = alpha * I_semantic(c) + beta * (I_geometry(c) + unknown(c) *
// I_unknown), with I_unknown the expected gain of one observation of an unknown voxel; unknown(c)
// counts the cell's unknown voxels when it has no known voxel or has frontier voxels (otherwise
// they are enclosed: inside walls and objects, behind their observed surface). The grid
// records which cells changed since the last takeChanged() (the VSF's incremental update).
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "asu_core/status.h"
#include "asu_core/voxel_grid.h"

namespace asu::planner {

using CellIndex = Eigen::Vector3i;  // coarse cell index (voxel index / info_cell_voxels, floor)

struct InfoCell {
  std::uint16_t known = 0;         // voxels with an occupancy value
  std::uint16_t occupied = 0;      // of those, occupied
  std::uint16_t frontier = 0;      // frontier voxels (known free with an unknown 6-neighbour)
  float geometry_info_nats = 0.f;  // sum over known voxels of the expected geometric gain
  float semantic_info_nats = 0.f;  // sum over surface voxels of I_semantic (eq. 6)
};

struct InfoWeights {
  double alpha = 1.0;  // semantic term (paper: 1.0)
  double beta = 0.3;   // geometric term (paper: 0.3)
  // Expected gain of one observation of an unknown voxel (asu_occupancy ExpectedGainNats with the default
  // sensor model: 0.0512 nats); counted for the unknown voxels of a cell the camera sees.
  double unknown_voxel_info_nats = 0.0512;
  Status validate() const;
};

class InfoGrid {
 public:
  explicit InfoGrid(int cell_voxels = 4, double voxel_size_m = kDefaultVoxelSizeM);

  // Geometry of one cell (replaces what the cell had); a cell with known == 0 and no semantic
  // information is erased.
  void setGeometry(const CellIndex& c, std::uint16_t known, std::uint16_t occupied,
                   std::uint16_t frontier, float geometry_info_nats);
  void setSemantic(const CellIndex& c, float semantic_info_nats);
  void clearSemantic();  // every cell's semantic information to 0 (a semantic resync)

  const InfoCell* find(const CellIndex& c) const;  // nullptr: nothing known there
  // I(c) with the given weights; a cell that is not stored is fully unknown.
  double information(const CellIndex& c, const InfoWeights& w) const;
  double information(const InfoCell* cell, const InfoWeights& w) const;
  // Sum over stored cells of alpha * semantic + beta * geometry (unknown space not counted): the
  // "total remaining information" of the stopping rule.
  double totalKnownInformation(const InfoWeights& w) const;
  std::size_t numFrontierVoxels() const;

  // Cells whose values changed since the last call (sorted, unique), and resets the record.
  std::vector<CellIndex> takeChanged();
  bool hasChanges() const { return !changed_.empty(); }

  int cellVoxels() const { return cell_voxels_; }
  int cellVolumeVoxels() const { return cell_voxels_ * cell_voxels_ * cell_voxels_; }
  double cellSizeM() const { return cell_size_m_; }
  double voxelSizeM() const { return voxel_size_m_; }
  CellIndex cellOfVoxel(const VoxelIndex& v) const;
  CellIndex cellOfPoint(const Eigen::Vector3d& p_map_m) const;
  const std::unordered_map<CellIndex, InfoCell, IndexHash>& cells() const { return cells_; }

 private:
  void touch(const CellIndex& c);
  int cell_voxels_;
  double voxel_size_m_, cell_size_m_;
  std::unordered_map<CellIndex, InfoCell, IndexHash> cells_;
  std::vector<CellIndex> changed_;
};

}  // namespace asu::planner
