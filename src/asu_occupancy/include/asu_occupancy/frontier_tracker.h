// Frontier voxels: known free, with at least one unknown 6-neighbour, centre z within a band.
// Maintained incrementally: after a frame, only voxels whose class changed and, for voxels that
// became known, their 6 neighbours are re-checked (a neighbour can only stop being a frontier
// when its unknown neighbour becomes known; a free/occupied flip only concerns the voxel). The
// flags live in the LogOddsMirror's blocks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTree.h>

#include "asu_occupancy/log_odds_mirror.h"
#include "asu_occupancy/occupancy_config.h"

namespace asu::occupancy {

class FrontierTracker {
 public:
  explicit FrontierTracker(const OccupancyConfig& config);

  // To be called once the mirror holds the frame's values, for each voxel whose class changed.
  void onClassChange(const octomap::OcTreeKey& key, VoxelClass before, LogOddsMirror* mirror);

  // Recomputes the flag of one voxel from the mirror.
  void recheck(const octomap::OcTreeKey& key, LogOddsMirror* mirror);

  std::size_t size() const { return count_; }
  // Every frontier voxel, sorted by Morton code (deterministic order).
  std::vector<octomap::OcTreeKey> keys(const LogOddsMirror& mirror) const;
  bool isFrontier(const octomap::OcTreeKey& key, const LogOddsMirror& mirror) const;

 private:
  bool qualifies(const octomap::OcTreeKey& key, const LogOddsMirror& mirror) const;
  int min_key_z_, max_key_z_;  // keys whose centre z lies in the band
  std::size_t count_ = 0;
};

}  // namespace asu::occupancy
