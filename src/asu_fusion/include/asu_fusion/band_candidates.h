// The candidate blocks of one frame: the blocks holding any voxel centre that lies within the
// truncation distance of a valid pixel's depth along that pixel's line of sight. Used by
// TsdfIntegrator.
//
// The image is cut into tiles of k x k pixels. A tile's band is the segment of its centre ray
// from (least depth - truncation) to (greatest depth + truncation) of its usable pixels; it
// contains every band of its pixels in depth, and passes within rho = 0.71 k pixel footprints
// (at the far end) of every voxel centre seen by one of them. Since a voxel centre lies half a
// voxel inside its block, the blocks the tile bands cross hold every such voxel as long as rho
// stays below half a voxel, which sets k (1 to 4; 3 for the Kinect at 0.05 m, 1 at 0.02 m). A
// tile whose depths spread wider than twice the truncation (a depth edge; noise alone rarely
// spreads that far) would cross free space, so its pixels are taken one by one instead.
//
// Per tile row, a first pass computes the blocks holding each band's two ends and the order in
// which it crosses block boundaries (in float, relative to the camera's own block so that
// precision does not depend on the distance from the map origin; branch-free so that it
// vectorises), and flags the tiles where any of that differs from the tile before. The second
// pass looks only at flagged tiles: a band whose ends lie along one axis crosses exactly the
// blocks between them, a band crossing one block edge crosses the block its first boundary
// crossing names, and longer bands take a 3-D DDA.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "asu_core/pinhole_camera.h"
#include "asu_core/transform.h"
#include "asu_fusion/block_key_set.h"
#include "asu_fusion/tsdf_config.h"

namespace asu::fusion {

struct PixelCounts {
  std::size_t used = 0;          // valid and inside [min_depth_m, max_depth_m]
  std::size_t invalid = 0;       // NaN, infinite, zero or negative
  std::size_t out_of_range = 0;  // valid but outside the range
};

// The tile edge k (pixels) for this camera and grid, as described above.
int BandTileSizePx(const PinholeCamera& camera, const TsdfConfig& config);

class BandCandidates {
 public:
  // depth_m: width x height row-major (the caller checked the size against the camera).
  void collect(const float* depth_m, const PinholeCamera& camera, const Isometry3d& T_map_optical,
               const TsdfConfig& config, PixelCounts* counts);
  // Packed block keys (block_key_set.h), in a deterministic order.
  const std::vector<std::uint64_t>& keys() const { return set_.keys(); }

 private:
  BlockKeySet set_;
  std::vector<float> lo_, hi_;        // per tile of a tile row: least and greatest usable depth
  std::vector<float> lo_px_, hi_px_;  // per pixel of a row: its depth where usable, else -+inf
  std::vector<int> rows_;             // per tile of a tile row: the first pass's 9 arrays
  std::vector<std::uint64_t> path_;   // scratch of the DDA walk
};

}  // namespace asu::fusion
