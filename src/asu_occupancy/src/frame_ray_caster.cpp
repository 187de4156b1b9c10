#include "asu_occupancy/frame_ray_caster.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "asu_occupancy/octree_keys.h"

namespace asu::occupancy {

FrameRayCaster::FrameRayCaster(double resolution_m, double max_ray_length_m, FreeRayMode mode)
    : resolution_m_(resolution_m),
      resolution_factor_(1.0 / resolution_m),
      integer_factor_(resolution_factor_ == std::floor(resolution_factor_) &&
                      resolution_factor_ <= 1024.0),
      half_side_(static_cast<int>(std::ceil(max_ray_length_m / resolution_m)) + 2),
      bricks_((2 * half_side_ + 1 + 3) / 4 + 1),
      per_end_voxel_(mode == FreeRayMode::kPerEndVoxel) {
  const std::size_t words = static_cast<std::size_t>(bricks_) * bricks_ * bricks_;
  free_bits_.assign(words, 0);
  hit_bits_.assign(words, 0);
  cut_end_bits_.assign(words, 0);
  coarse_bits_.assign(words, 0);
}

bool FrameRayCaster::keyOf(const octomap::point3d& p, int key[3]) const {
  for (int i = 0; i < 3; ++i) {
    const double x = resolution_factor_ * p(i);
    if (!(x >= -kKeyOffset && x < kKeyOffset)) return false;
    if (integer_factor_ && (x >= 1.0 || x <= -1.0)) {
      // x = factor * float is exact for a small integer factor, and so is x + 32768 (at most 53
      // bits when |x| >= 1): truncating that non-negative sum is floor(x) + 32768.
      key[i] = static_cast<int>(x + kKeyOffset);
    } else {
      const int truncated = static_cast<int>(x);
      key[i] = truncated - (x < truncated) + kKeyOffset;  // floor() without the libm call
    }
  }
  return true;
}

bool FrameRayCaster::originFits(const octomap::OcTree& tree, const octomap::point3d& origin) const {
  octomap::OcTreeKey key;
  if (!tree.coordToKeyChecked(origin, key)) return false;
  for (int i = 0; i < 3; ++i) {
    if (static_cast<int>(key[i]) - half_side_ < 0 || static_cast<int>(key[i]) + half_side_ > 65535)
      return false;
  }
  return true;
}

void FrameRayCaster::begin(const octomap::OcTree& tree, const octomap::point3d& origin,
                           FrameKeys* keys) {
  // Clear what the previous frame touched: its layers of bricks along z (rays of an indoor
  // frame span a third of the box's height or less).
  if (touched_max_bz_ >= touched_min_bz_) {
    for (std::vector<std::uint64_t>* bits :
         {&free_bits_, &hit_bits_, &cut_end_bits_, &coarse_bits_}) {
      std::fill(bits->begin() + slabBegin(touched_min_bz_),
                bits->begin() + slabBegin(touched_max_bz_ + 1), 0);
    }
  }
  keys->hits.clear();
  keys->free.clear();
  keys->rays_outside = 0;
  origin_ = origin;
  const octomap::OcTreeKey key_origin = tree.coordToKey(origin);
  for (int i = 0; i < 3; ++i) {
    key_origin_[i] = key_origin[i];
    box_min_[i] = (key_origin_[i] - half_side_) & ~3;  // bricks aligned to multiples of 4
  }
  touched_min_bz_ = touched_max_bz_ = (key_origin_[2] - box_min_[2]) >> 2;
}

void FrameRayCaster::finish(FrameKeys* keys) {
  // Hits win over misses within a frame (OccupancyOcTreeBase::computeUpdate).
  std::size_t n = 0;
  for (const octomap::OcTreeKey& k : keys->free) {
    const BoxIndex at = indexOf(k);
    if (!(hit_bits_[at.word] & at.bit)) keys->free[n++] = k;
  }
  keys->free.resize(n);
}

void FrameRayCaster::castRay(const PixelRay& ray, double max_range_m, bool full_walk,
                             FrameKeys* keys) {
  const octomap::point3d end = ray.kind == RayKind::kMaxRange
                                   ? CutAtRange(origin_, ray.point_map, max_range_m)
                                   : ray.point_map;
  // Keys as plain ints: an OcTreeKey built in memory and read back costs a store-forwarding
  // stall per pixel.
  int key_end[3];
  if (!keyOf(end, key_end) || !inBox(key_end)) {
    ++keys->rays_outside;
    return;
  }
  const int bz = (key_end[2] - box_min_[2]) >> 2;
  touched_min_bz_ = std::min(touched_min_bz_, bz);  // the walk stays between end and origin
  touched_max_bz_ = std::max(touched_max_bz_, bz);
  const BoxIndex at =
      indexOf(key_end[0] - box_min_[0], key_end[1] - box_min_[1], key_end[2] - box_min_[2]);
  if (ray.kind == RayKind::kHit) {
    const bool first = !(hit_bits_[at.word] & at.bit);
    if (first) {
      hit_bits_[at.word] |= at.bit;
      keys->hits.emplace_back(static_cast<octomap::key_type>(key_end[0]),
                              static_cast<octomap::key_type>(key_end[1]),
                              static_cast<octomap::key_type>(key_end[2]));
    }
    if (per_end_voxel_ && !first && !full_walk) return;
  } else if (per_end_voxel_ && !full_walk) {
    if (cut_end_bits_[at.word] & at.bit) return;
    cut_end_bits_[at.word] |= at.bit;
  }
  walkToOrigin(end, key_end, per_end_voxel_ && !full_walk ? kStopRun : -1, keys);
}

void FrameRayCaster::computeRays(const octomap::OcTree& tree, const octomap::point3d& origin,
                                 const std::vector<PixelRay>& rays, double max_range_m,
                                 FrameKeys* keys) {
  begin(tree, origin, keys);
  for (const PixelRay& ray : rays) castRay(ray, max_range_m, false, keys);
  finish(keys);
}

void FrameRayCaster::compute(const octomap::OcTree& tree, const DepthFrame& frame,
                             const Isometry3d& T_map_optical, double max_range_m,
                             double nan_clear_range_m, FrameKeys* keys, PixelCounts* counts) {
  const PinholeCamera& camera = frame.camera;
  const PixelGeometry geometry(camera, T_map_optical, max_range_m);
  begin(tree, geometry.origin(), keys);
  *counts = PixelCounts();
  const int w = camera.width_px, h = camera.height_px;
  const auto depth = [&](int u, int v) { return frame.depth.at(u, v); };
  PixelRay ray;
  if (!per_end_voxel_) {
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        if (geometry.ray(u, v, depth(u, v), nan_clear_range_m, &ray, counts)) {
          castRay(ray, max_range_m, true, keys);
        }
      }
    }
    finish(keys);
    return;
  }
  // Pass 1: the coarse grid and the image border, walked to the camera. Border rays bound the
  // frustum: only they cross the voxels along its sides.
  const double f = std::max(camera.fx_px, camera.fy_px);
  const int grid =
      std::max(1, static_cast<int>(std::lround(kCoarseSpacingVoxelsAt1m * resolution_m_ * f)));
  on_grid_column_.assign(w, 0);
  for (int u = 0; u < w; u += grid) on_grid_column_[u] = 1;
  const auto cast = [&](int u, int v, bool full_walk) {
    if (geometry.ray(u, v, depth(u, v), nan_clear_range_m, &ray, counts)) {
      castRay(ray, max_range_m, full_walk, keys);
    }
  };
  for (int v = 0; v < h; ++v) {
    if (v == 0 || v == h - 1) {
      for (int u = 0; u < w; ++u) cast(u, v, true);
      continue;
    }
    if (v % grid == 0) {
      for (int u = grid; u < w - 1; u += grid) cast(u, v, true);
    }
    cast(0, v, true);
    if (w > 1) cast(w - 1, v, true);
  }
  std::copy(free_bits_.begin() + slabBegin(touched_min_bz_),
            free_bits_.begin() + slabBegin(touched_max_bz_ + 1),
            coarse_bits_.begin() + slabBegin(touched_min_bz_));
  // Pass 2: every other pixel; one ray per end voxel, stopping in space the first pass covered.
  // Most returns fall in a voxel already hit this frame: that case is decided here with the
  // state in registers, the rest goes through castRay().
  std::size_t repeated_hits = 0;
  for (int v = 1; v < h - 1; ++v) {
    const bool grid_row = v % grid == 0;
    const float* row = frame.depth.row(v);
    for (int u = 1; u < w - 1; ++u) {
      if (grid_row && on_grid_column_[u]) continue;
      const float d = row[u];
      if (PixelGeometry::hasReturn(d)) {
        const octomap::point3d p = geometry.point(u, v, d);
        int key[3];
        if (geometry.inRange(p) && keyOf(p, key) && inBox(key)) {
          const BoxIndex at =
              indexOf(key[0] - box_min_[0], key[1] - box_min_[1], key[2] - box_min_[2]);
          if (hit_bits_[at.word] & at.bit) {
            ++repeated_hits;
            continue;
          }
        }
      }
      cast(u, v, false);
    }
  }
  counts->hit += repeated_hits;
  finish(keys);
}

// The voxels strictly between the end voxel and the origin voxel, plus the origin voxel: the set
// OcTreeBaseImpl::computeRayKeys(origin, end) returns, traversed from the end. Steps per axis are
// counted from the keys so the walk always arrives at the origin voxel.
void FrameRayCaster::walkToOrigin(const octomap::point3d& end, const int key[3], int stop_run,
                                  FrameKeys* keys) {
  const octomap::point3d& origin = origin_;
  const int* key_origin = key_origin_;
  int run = 0;  // consecutive voxels found free already
  if (key[0] == key_origin[0] && key[1] == key_origin[1] && key[2] == key_origin[2]) return;
  octomap::point3d direction = origin - end;
  const float length = static_cast<float>(direction.norm());
  direction /= length;
  constexpr double kNever = std::numeric_limits<double>::max();
  int step[3], remaining[3], local[3];
  double t_max[3], t_delta[3];
  int steps = 0;
  for (int i = 0; i < 3; ++i) {
    const int diff = key_origin[i] - key[i];
    remaining[i] = std::abs(diff);
    steps += remaining[i];
    step[i] = (diff > 0) - (diff < 0);
    local[i] = key[i] - box_min_[i];
    if (step[i] == 0) {
      t_max[i] = t_delta[i] = kNever;
    } else if (direction(i) == 0.0f) {
      // Rounding put the ray parallel to an axis it still has to cross: cross it first.
      t_max[i] = t_delta[i] = 0.0;
    } else {
      // As computeRayKeys: the voxel border in the step direction (keyToCoord arithmetic).
      double border = (static_cast<double>(key[i] - kKeyOffset) + 0.5) * resolution_m_;
      border += static_cast<float>(step[i] * resolution_m_ * 0.5);
      t_max[i] = (border - end(i)) / direction(i);
      t_delta[i] = resolution_m_ / std::fabs(direction(i));
    }
  }
  // The loop keeps the per-axis state in scalars (registers): it is the inserter's inner loop.
  double tx = t_max[0], ty = t_max[1], tz = t_max[2];
  const double dx = t_delta[0], dy = t_delta[1], dz = t_delta[2];
  int lx = local[0], ly = local[1], lz = local[2];
  int rx = remaining[0], ry = remaining[1], rz = remaining[2];
  const int sx = step[0], sy = step[1], sz = step[2];
  while (steps > 0) {
    // computeRayKeys' choice of axis (ties go to the later axis).
    if (tx < ty && tx < tz) {
      lx += sx;
      tx = (--rx == 0) ? kNever : tx + dx;
    } else if (!(tx < ty) && ty < tz) {
      ly += sy;
      ty = (--ry == 0) ? kNever : ty + dy;
    } else {
      lz += sz;
      tz = (--rz == 0) ? kNever : tz + dz;
    }
    --steps;
    const BoxIndex at = indexOf(lx, ly, lz);
    std::uint64_t& word = free_bits_[at.word];
    if (word == ~0ULL) {
      if (stop_run > 0 && coarse_bits_[at.word] == ~0ULL) return;
      // Every voxel of this brick is free already (the common case near the camera, where all
      // rays pass): jump to the first step that leaves the brick. Crossing times are then
      // t + n * delta instead of n sums, which can only matter for exact ties.
      const auto in_brick = [](int l, int s) { return s > 0 ? 3 - (l & 3) : (l & 3); };
      const int bx = in_brick(lx, sx), by = in_brick(ly, sy), bz = in_brick(lz, sz);
      const double leave_x = bx < rx ? tx + bx * dx : kNever;
      const double leave_y = by < ry ? ty + by * dy : kNever;
      const double leave_z = bz < rz ? tz + bz * dz : kNever;
      int ax;
      if (leave_x < leave_y && leave_x < leave_z) {
        ax = 0;
      } else if (!(leave_x < leave_y) && leave_y < leave_z) {
        ax = 1;
      } else {
        ax = 2;
      }
      const double t_leave = ax == 0 ? leave_x : ax == 1 ? leave_y : leave_z;
      if (t_leave == kNever) return;  // the ray ends (at the origin) inside this brick
      // Steps per axis up to and including the one that leaves: crossings before t_leave.
      const auto crossings = [t_leave](double t, double d, int r) {
        if (!(t < t_leave)) return 0;
        const int n = static_cast<int>((t_leave - t) / d) + 1;
        return n < r ? n : r;
      };
      const int nx = ax == 0 ? bx + 1 : std::min(crossings(tx, dx, rx), bx);
      const int ny = ax == 1 ? by + 1 : std::min(crossings(ty, dy, ry), by);
      const int nz = ax == 2 ? bz + 1 : std::min(crossings(tz, dz, rz), bz);
      lx += nx * sx;
      ly += ny * sy;
      lz += nz * sz;
      rx -= nx;
      ry -= ny;
      rz -= nz;
      tx = rx == 0 ? kNever : tx + nx * dx;
      ty = ry == 0 ? kNever : ty + ny * dy;
      tz = rz == 0 ? kNever : tz + nz * dz;
      steps -= nx + ny + nz;
      const BoxIndex next = indexOf(lx, ly, lz);
      std::uint64_t& next_word = free_bits_[next.word];
      if (!(next_word & next.bit)) {
        next_word |= next.bit;
        keys->free.emplace_back(static_cast<octomap::key_type>(lx + box_min_[0]),
                                static_cast<octomap::key_type>(ly + box_min_[1]),
                                static_cast<octomap::key_type>(lz + box_min_[2]));
      }
      continue;
    }
    if (!(word & at.bit)) {
      word |= at.bit;
      keys->free.emplace_back(static_cast<octomap::key_type>(lx + box_min_[0]),
                              static_cast<octomap::key_type>(ly + box_min_[1]),
                              static_cast<octomap::key_type>(lz + box_min_[2]));
      run = 0;
    } else if ((coarse_bits_[at.word] & at.bit) && ++run == stop_run) {
      return;
    }
  }
}

}  // namespace asu::occupancy
