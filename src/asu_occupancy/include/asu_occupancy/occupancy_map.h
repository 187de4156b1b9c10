// The occupancy map: an OctoMap OcTree on the shared 5 cm grid, updated by a fast frame inserter,
// with the layers derived from it kept incrementally per frame: frontier voxels, the 2-D
// obstacle map (and its distance field on request), the occupancy entropy totals, and the coarse
// information cells of the planner.
//
// One frame: PixelRaysOf -> FrameRayCaster (hit / free keys, frame-local bitmaps) -> the mirror
// decides which updates can change a node (a miss on a voxel clamped at the minimum, or a hit at
// the maximum, cannot) and computes the new values -> the changed keys, sorted by Morton code,
// go into the tree in one pass (ApplySortedUpdates) -> class changes feed the frontier and the
// 2-D layers, value changes the entropy total; the cells of changed voxels (and of the
// neighbours whose frontier flag was rechecked) are recomputed in the coarse information layer.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <octomap/OcTree.h>

#include "asu_core/status.h"
#include "asu_core/transform.h"
#include "asu_occupancy/coarse_info_layer.h"
#include "asu_occupancy/depth_frame.h"
#include "asu_occupancy/frame_ray_caster.h"
#include "asu_occupancy/frontier_tracker.h"
#include "asu_occupancy/log_odds_mirror.h"
#include "asu_occupancy/obstacle_map_2d.h"
#include "asu_occupancy/occupancy_config.h"
#include "asu_occupancy/occupancy_entropy.h"
#include "asu_occupancy/octree_batch_update.h"

namespace asu::occupancy {

struct InsertStats {
  PixelCounts pixels;
  std::size_t rays_outside = 0;     // rays ending outside the tree's key range
  std::size_t hit_voxels = 0;       // distinct end voxels of the frame
  std::size_t free_voxels = 0;      // distinct free voxels of the frame
  std::size_t updates_applied = 0;  // voxels whose value changed
  std::size_t updates_skipped = 0;  // at their clamping bound already
  std::size_t voxels_refused = 0;   // new voxels not created: max_nodes reached
  std::size_t class_changes = 0;
  double insert_ms = 0.0;
};

class OccupancyMap {
 public:
  // config must pass validate() (asserted).
  explicit OccupancyMap(const OccupancyConfig& config);

  // Inserts one depth frame seen from T_map_optical. Errors (invalid frame, non-finite pose, a
  // sensor outside the tree, no usable pixel) leave the map unchanged.
  Status insertFrame(const DepthFrame& frame, const Isometry3d& T_map_optical,
                     InsertStats* stats = nullptr);

  // Applies one frame's worth of hit and free voxels (hits win where both are listed); the
  // building block of insertFrame, public for hand-made maps in tests and tools.
  void integrate(const FrameKeys& keys, InsertStats* stats = nullptr);
  void integrateVoxels(const std::vector<VoxelIndex>& hits, const std::vector<VoxelIndex>& free,
                       InsertStats* stats = nullptr);

  // Per-voxel queries at map resolution.
  float logOdds(const VoxelIndex& v) const;  // NaN when unknown
  VoxelClass classOf(const VoxelIndex& v) const;
  double occupancyProbability(const VoxelIndex& v) const;  // 0.5 when unknown
  double entropyNats(const VoxelIndex& v) const;           // ln 2 when unknown
  bool isFrontier(const VoxelIndex& v) const;

  // Totals over known voxels (paper eq. 3-5), kept incrementally.
  const EntropyTotals& entropy() const { return entropy_; }
  std::size_t numOccupied() const { return num_occupied_; }
  std::size_t numFree() const { return num_free_; }
  std::size_t numFrontier() const { return frontiers_.size(); }
  std::vector<VoxelIndex> frontierVoxels() const;  // sorted by Morton code

  // Coarse information cells (coarse_info_layer.h), up to date after every insertFrame/integrate.
  const CoarseInfoLayer& infoLayer() const { return info_; }
  // Cells whose information changed since the last call, sorted by (x, y, z).
  std::vector<Eigen::Vector3i> takeChangedInfoCells() { return info_.takeChanged(); }

  ObstacleGrid obstacleGrid() const { return columns_.grid(); }
  // The exact distance field of the current obstacle grid (recomputed when the grid changed).
  const DistanceField& obstacleDistance();
  // Metres from (x, y) to the nearest obstacle cell centre; NaN outside the mapped grid.
  double distanceToObstacleM(double x_m, double y_m);

  const octomap::OcTree& tree() const { return *tree_; }
  std::size_t numNodes() const { return tree_->size(); }
  bool memoryLimitReached() const { return tree_->size() >= config_.max_nodes; }
  const OccupancyConfig& config() const { return config_; }
  const LogOddsMirror& mirror() const { return mirror_; }

 private:
  struct Change {
    octomap::OcTreeKey key;
    float before;  // NaN when the voxel was unknown
    float after;
  };
  void stage(const octomap::OcTreeKey& key, float delta, bool may_create, InsertStats* stats);

  OccupancyConfig config_;
  std::unique_ptr<octomap::OcTree> tree_;
  float hit_log_odds_, miss_log_odds_, clamp_min_, clamp_max_;
  FrameRayCaster caster_;
  LogOddsMirror mirror_;
  FrontierTracker frontiers_;
  ObstacleColumns columns_;
  EntropyTotals entropy_;
  CoarseInfoLayer info_;
  std::size_t num_occupied_ = 0, num_free_ = 0;
  bool distance_stale_ = true;
  DistanceField distance_;
  // Per-frame scratch, kept to avoid reallocation.
  FrameKeys keys_;
  std::vector<KeyUpdate> updates_, sort_scratch_;
  std::vector<Change> changes_;
};

}  // namespace asu::occupancy
