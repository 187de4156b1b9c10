// Projective TSDF integration of one depth image (with optional colour) into a TsdfVolume.
//
// Per frame: (1) the candidate blocks are found (band_candidates.h): every block holding a voxel
// centre within the truncation distance of the depth its pixel sees, found by walking truncation
// bands (of pixels, or of small pixel tiles) through the block grid; absent ones are allocated
// unless the volume is at max_blocks; (2) every voxel of every candidate block is projected into
// the depth image (nearest pixel) and, where the projective signed distance sdf = depth - z is
// >= -truncation, its weighted running average of min(sdf, truncation) and of colour is updated
// with weight 1 (saturating at max_weight). Colour is averaged only inside the band
// (|sdf| <= truncation), so free space does not take the colour of the surface behind it. Voxels
// more than the truncation behind the surface are never touched. Blocks allocated in this frame
// whose voxels all stayed untouched are freed again, so every allocated block holds at least one
// observed voxel. Allocated blocks that are not candidates are not visited: free space is carved
// only in blocks near a surface seen now. The changed list is exactly the blocks with an updated
// voxel.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "asu_core/depth_image.h"
#include "asu_core/pinhole_camera.h"
#include "asu_core/status.h"
#include "asu_core/transform.h"
#include "asu_fusion/band_candidates.h"
#include "asu_fusion/tsdf_volume.h"

namespace asu::fusion {

// Depth: asu_core's DepthImageView (metres; NaN, infinite, zero and negative values are invalid
// and skipped). The integrator does not own the pixels.

// An RGB image registered to the depth image (same size), 3 bytes per pixel R G B, row-major.
struct ColorImageView {
  int width_px = 0;
  int height_px = 0;
  const std::uint8_t* rgb = nullptr;
};

struct IntegrationResult {
  std::vector<BlockIndex> changed_blocks;  // blocks with at least one updated voxel, sorted
  std::size_t pixels_used = 0;             // valid depth inside [min_depth_m, max_depth_m]
  std::size_t pixels_invalid = 0;          // NaN, infinite, zero or negative depth
  std::size_t pixels_out_of_range = 0;     // valid but outside [min_depth_m, max_depth_m]
  std::size_t blocks_allocated = 0;        // new blocks kept in this frame
  std::size_t blocks_refused = 0;          // wanted blocks not allocated because of max_blocks
  std::size_t voxels_updated = 0;
};

class TsdfIntegrator {
 public:
  TsdfIntegrator();
  ~TsdfIntegrator();

  // Integrates the frame seen from T_map_optical. Errors (nothing is changed): an image whose size
  // differs from the camera's, a colour image of another size, invalid intrinsics, a non-finite or
  // out-of-range (|t| > 1e5 m) pose. A frame without one usable pixel is not an error: the result
  // reports zero pixels used and no change.
  Status integrate(const DepthImageView& depth, const ColorImageView* color,
                   const PinholeCamera& camera, const Isometry3d& T_map_optical, TsdfVolume* volume,
                   IntegrationResult* result);

 private:
  std::unique_ptr<BandCandidates> candidates_;  // scratch reused across frames
};

}  // namespace asu::fusion
