// The image path's evidence in the volume (issue #19, the paper's 2-D module): the 2-D network's
// per-cell class probabilities (image_model.h) back-projected into the voxels of the TSDF grid
// and pooled over views, and their late fusion with the 3-D network's distribution.
//
// addView: the depth image is cut into the 160 x 120 cells of the 2-D network's grid (a cell is
// f x f depth pixels, f = depth width / 160, 4 for 640 x 480). A cell takes the median of its
// valid depths (finite, > 0; the lower median, so an actual return, never a mix of two surfaces at
// a depth edge) when at least min_valid_fraction of its pixels are valid and that depth lies in
// [min_depth_m, max_depth_m] (the TSDF's range); the point on the ray through the cell's centre at
// that depth, in the map frame, names the voxel (asu_core voxel_grid.h: the TSDF's voxels and
// blocks). Within one view, the cells that land in the same voxel are averaged first, so a view
// counts once per voxel however close it was; across views the voxel keeps the sum of those view
// means (mode kMean: pooled = the mean over views) or their per-class maximum (kMax: pooled = the
// maxima renormalised), and its view count.
//
// Lookup: pooled(v) is the voxel's own evidence. pooledNear(v) falls back, when v got no hit, on
// the nearest ring of its 26-neighbourhood that has any (the 6 face neighbours, else the 12 edge
// neighbours, else the 8 corners), merged (sums and views added, or maxima taken): depth noise puts
// a return next to the zero crossing the surface voxel holds, not always in it.
//
// Storage: a hash map BlockIndex -> block; a block holds a slot table of its voxels (int16, -1 =
// no evidence) and, per voxel with evidence, kNumClasses floats and a view count (memoryBytes()).
// Everything is deterministic: views are added in the caller's order, voxels of a view in
// lexicographic order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "asu_core/class_catalog.h"
#include "asu_core/depth_image.h"
#include "asu_core/pinhole_camera.h"
#include "asu_core/status.h"
#include "asu_core/transform.h"
#include "asu_core/voxel_grid.h"
#include "asu_fusion/tsdf_config.h"

namespace asu::semantic {

enum class ViewPoolingMode { kMean, kMax };

struct ViewPoolingConfig {
  double voxel_size_m = kDefaultVoxelSizeM;  // the TSDF volume's grid
  int block_size_voxels = kDefaultBlockSizeVoxels;
  double min_depth_m = 0.5;  // a cell's depth outside [min, max] is not used (the TSDF's range)
  double max_depth_m = 4.5;
  double min_valid_fraction = 0.5;  // of a cell's depth pixels, in (0, 1]
  ViewPoolingMode mode = ViewPoolingMode::kMean;

  // The geometry and depth range of a TSDF volume, the other fields as above.
  static ViewPoolingConfig ForVolume(const fusion::TsdfConfig& tsdf);
  Status validate() const;  // names the field
};

struct ViewStats {
  std::size_t cells_used = 0;          // cells back-projected into a voxel
  std::size_t cells_invalid = 0;       // too few valid depth pixels
  std::size_t cells_out_of_range = 0;  // median depth outside [min_depth_m, max_depth_m]
  std::size_t voxels_hit = 0;          // distinct voxels this view added to
};

class ViewPooling {
 public:
  explicit ViewPooling(const ViewPoolingConfig& config);  // the config must validate (asserted)

  // Adds one view: depth (metres, NaN/inf/<= 0 invalid) of `camera`'s size, a multiple of the
  // 160 x 120 grid in both directions with square cells; T_map_optical the camera's pose; prob
  // kImageCells x kNumClasses floats (ImageModel::infer's layout). Errors (nothing added): a depth
  // size that differs from the camera's or is not such a multiple, invalid intrinsics, a
  // non-finite pose.
  Status addView(const DepthImageView& depth, const PinholeCamera& camera,
                 const Isometry3d& T_map_optical, const float* prob, ViewStats* stats = nullptr);

  // The voxel's pooled distribution (kNumClasses floats, sums to 1) and its view count; false
  // (out untouched, *views = 0) when no view hit it.
  bool pooled(const VoxelIndex& v, float* out, int* views) const;
  // pooled(v), or else the nearest neighbour ring with evidence (header comment); *ring = 0 own,
  // 1 faces, 2 edges, 3 corners (when given). False when none within one voxel has evidence.
  bool pooledNear(const VoxelIndex& v, float* out, int* views, int* ring = nullptr) const;

  std::size_t numViews() const { return num_views_; }
  std::size_t numBlocks() const { return blocks_.size(); }
  std::size_t numVoxels() const { return num_voxels_; }
  std::size_t memoryBytes() const;  // the blocks' arrays and the hash map's nodes, estimated
  const ViewPoolingConfig& config() const { return config_; }
  void clear();

 private:
  struct Block {
    std::vector<std::int16_t> slot;    // block voxels: entry of the voxel, -1 = none
    std::vector<float> acc;            // entries x kNumClasses: sum of view means, or maxima
    std::vector<std::uint32_t> views;  // entries
  };
  struct Hit {
    std::uint64_t key;  // the voxel's indices, 21 bits each (offset), ordered x, y, z
    int cell;
    bool operator<(const Hit& o) const { return key != o.key ? key < o.key : cell < o.cell; }
  };
  // The voxel's accumulator and views, or nullptr.
  const float* find(const VoxelIndex& v, std::uint32_t* views) const;
  void accumulate(const VoxelIndex& v, const float* view_mean);
  Block* last_block_ = nullptr;  // accumulate's cache (pointers into blocks_ stay valid)
  BlockIndex last_index_;

  ViewPoolingConfig config_;
  std::unordered_map<BlockIndex, Block, IndexHash> blocks_;
  std::size_t num_views_ = 0, num_voxels_ = 0;
  std::vector<Hit> hits_;      // scratch of addView
  std::vector<float> depths_;  // scratch of a cell's depths
};

// Late fusion of the 3-D network's distribution p3d with a voxel's pooled image evidence (both
// kNumClasses floats): out_k proportional to exp(log p3d_k + weight * log(pooled_k + eps)),
// renormalised. views <= 0 (no evidence) or weight == 0 copies p3d unchanged (bit for bit), and a
// uniform pooled distribution leaves p3d as it is (up to rounding). eps bounds how strongly a
// class the image rules out is vetoed. A read-time function of stored values: the semantic map
// itself stays exact and untouched. out may not alias p3d or pooled.
constexpr double kViewEvidenceEps = 1e-3;
void CombineViewEvidence(const float* p3d, const float* pooled, int views, double weight,
                         float* out, double eps = kViewEvidenceEps);

}  // namespace asu::semantic
