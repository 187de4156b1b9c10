// Turns one frame into its set of hit keys and free keys, as OcTree::computeUpdate does (each
// key once per frame; a key hit by any ray of the frame is not free: hits win), with
// frame-local dense bitmaps over the box the rays can reach instead of hash sets. Free rays are
// walked from their end towards the camera with the Amanatides-Woo traversal of
// computeRayKeys (the same voxels).
//
// FreeRayMode::kPerEndVoxel casts far fewer rays for nearly the same free set:
//  1. the pixels of a coarse grid (every 8th pixel for a Kinect v1 at 5 cm: their rays pass
//     every 0.3 voxel at 1 m) and of the image border (only they reach the voxels along the
//     frustum's sides) are walked all the way to the camera;
//  2. of the other pixels, only the first whose return falls in a voxel casts a ray (a voxel
//     spans some 170 pixels at 2 m), and that ray stops after kStopRun consecutive voxels that
//     pass 1 crossed: from there on towards the camera the grid's rays are denser than voxels.
// On rendered 640x480 frames this walks about 20 000 rays instead of 300 000, for about 98% of
// the free voxels of a frame and about 99.5% agreement of the maps after many frames.
#pragma once

#include <cstdint>
#include <vector>

#include <octomap/OcTree.h>

#include "asu_core/pinhole_camera.h"
#include "asu_occupancy/depth_frame.h"
#include "asu_occupancy/occupancy_config.h"

namespace asu::occupancy {

struct FrameKeys {
  std::vector<octomap::OcTreeKey> hits;  // unique
  std::vector<octomap::OcTreeKey> free;  // unique, disjoint from hits
  std::size_t rays_outside = 0;          // end points outside the tree or beyond the ray length
};

class FrameRayCaster {
 public:
  // max_ray_length_m bounds every ray (max(max_range_m, nan_clear_range_m)); the local box of the
  // bitmaps spans that much around the sensor.
  FrameRayCaster(double resolution_m, double max_ray_length_m, FreeRayMode mode);

  // Computes the keys of one validated frame, reading its depth image directly (pixels are
  // classified by PixelGeometry, as PixelRaysOf does). The sensor must lie inside the tree's
  // key range with the ray length to spare (see originFits()).
  void compute(const octomap::OcTree& tree, const DepthFrame& frame,
               const Isometry3d& T_map_optical, double max_range_m, double nan_clear_range_m,
               FrameKeys* keys, PixelCounts* counts);

  // The same for a list of rays from one origin (for tests and tools), cast in list order:
  // no coarse pass and no early stop; kPerEndVoxel still casts one ray per end voxel.
  void computeRays(const octomap::OcTree& tree, const octomap::point3d& origin,
                   const std::vector<PixelRay>& rays, double max_range_m, FrameKeys* keys);

  // Whether the local box around this origin lies inside the tree.
  bool originFits(const octomap::OcTree& tree, const octomap::point3d& origin) const;

 private:
  static constexpr double kCoarseSpacingVoxelsAt1m = 0.3;
  static constexpr int kStopRun = 16;

  // The local box is stored in bricks of 4x4x4 voxels, one 64-bit word per brick, so that a ray
  // stays in one word for several steps and a frame's bits fit in cache.
  struct BoxIndex {
    std::size_t word;
    std::uint64_t bit;
  };
  BoxIndex indexOf(int lx, int ly, int lz) const {
    return {((static_cast<std::size_t>(lz >> 2) * bricks_ + (ly >> 2)) * bricks_ + (lx >> 2)),
            1ULL << ((lx & 3) | ((ly & 3) << 2) | ((lz & 3) << 4))};
  }
  // The first word of the layer of bricks bz (words run x fastest, then y, then z).
  std::ptrdiff_t slabBegin(int bz) const {
    return static_cast<std::ptrdiff_t>(bz) * bricks_ * bricks_;
  }
  BoxIndex indexOf(const octomap::OcTreeKey& k) const {
    return indexOf(k[0] - box_min_[0], k[1] - box_min_[1], k[2] - box_min_[2]);
  }
  bool inBox(const int key[3]) const {
    for (int i = 0; i < 3; ++i) {
      const int local = key[i] - box_min_[i];
      if (local < 0 || local >= 4 * bricks_) return false;
    }
    return true;
  }
  // OcTreeBaseImpl::coordToKeyChecked with the same arithmetic, as plain ints.
  bool keyOf(const octomap::point3d& p, int key[3]) const;
  void begin(const octomap::OcTree& tree, const octomap::point3d& origin, FrameKeys* keys);
  void finish(FrameKeys* keys);
  // full_walk: walk to the camera whatever the end voxel (pass 1, every-pixel mode).
  void castRay(const PixelRay& ray, double max_range_m, bool full_walk, FrameKeys* keys);
  // stop_run < 0: no early stop.
  void walkToOrigin(const octomap::point3d& end, const int key[3], int stop_run, FrameKeys* keys);

  double resolution_m_;
  double resolution_factor_;  // 1 / resolution, as OctoMap computes it
  bool integer_factor_;       // 20 for 5 cm: keys take a faster exact floor
  int half_side_;             // voxels from the origin voxel to the box border
  int bricks_;                // bricks per box side
  bool per_end_voxel_;
  // Per frame.
  int box_min_[3] = {0, 0, 0};
  int key_origin_[3] = {0, 0, 0};
  octomap::point3d origin_;
  std::vector<std::uint64_t> free_bits_, hit_bits_, cut_end_bits_;
  std::vector<std::uint64_t> coarse_bits_;  // the free bits after pass 1
  std::vector<unsigned char> on_grid_column_;
  int touched_min_bz_ = 0, touched_max_bz_ = -1;  // layers of bricks the frame touched
};

}  // namespace asu::occupancy
