#include "asu_fusion/band_candidates.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace asu::fusion {
namespace {

constexpr int kMaxTilePx = 4;

// floor() for values well inside the int range, without the library call that std::floor is on
// the baseline x86-64 instruction set, and vectorisable.
inline int FastFloor(float x) {
  const int i = static_cast<int>(x);
  return i - (x < static_cast<float>(i) ? 1 : 0);
}
inline int FastFloor(double x) {
  const int i = static_cast<int>(x);
  return i - (x < i ? 1 : 0);
}

// Appends the blocks crossed by the segment a -> b (block units relative to `origin`) with a
// 3-D DDA, from a's block to b's.
void WalkSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const int origin[3],
                 std::vector<std::uint64_t>* path) {
  int cell[3], end[3], step[3], manhattan = 0;
  for (int k = 0; k < 3; ++k) {
    cell[k] = FastFloor(a[k]);
    end[k] = FastFloor(b[k]);
    step[k] = end[k] >= cell[k] ? 1 : -1;
    manhattan += std::abs(end[k] - cell[k]);
  }
  auto push = [&](const int c[3]) {
    path->push_back(PackBlockIndex(c[0] + origin[0], c[1] + origin[1], c[2] + origin[2]));
  };
  push(cell);
  double t_max[3], t_delta[3];
  for (int k = 0; k < 3; ++k) {
    const double dir = b[k] - a[k];
    if (dir == 0.0) {
      t_max[k] = t_delta[k] = INFINITY;
    } else {
      t_delta[k] = std::abs(1.0 / dir);
      t_max[k] = (dir > 0.0 ? (cell[k] + 1 - a[k]) : (a[k] - cell[k])) * t_delta[k];
    }
  }
  // Exactly one step per block boundary crossed: the walk cannot overshoot the end block even
  // where rounding reorders near-simultaneous crossings.
  for (int n = 0; n < manhattan; ++n) {
    int axis = -1;
    for (int k = 0; k < 3; ++k) {
      if (cell[k] != end[k] && (axis < 0 || t_max[k] < t_max[axis])) axis = k;
    }
    cell[axis] += step[axis];
    t_max[axis] += t_delta[axis];
    push(cell);
  }
}

// The geometry of one band: its ray direction (block units per metre of depth, relative to the
// camera's block at `of`) and its depth interval.
struct Band {
  float rx, ry, rz, zn, zf;
  Eigen::Vector3f near(const Eigen::Vector3f& of) const {
    return Eigen::Vector3f(of.x() + zn * rx, of.y() + zn * ry, of.z() + zn * rz);
  }
  Eigen::Vector3f far(const Eigen::Vector3f& of) const {
    return Eigen::Vector3f(of.x() + zf * rx, of.y() + zf * ry, of.z() + zf * rz);
  }
};

// A band's end blocks and crossing-order bits. For each pair of axes (i, j) = (x, y), (x, z),
// (y, z): with t_k = (distance from the near end to its block's boundary along k) /
// |b_k - a_k|, bit 2p is t_i <= t_j and bit 2p+1 is t_j <= t_i (both at a tie). A band that steps
// once along each of two axes crosses the block named by those bits; other pairs' bits are
// cleared. Inline and branch-free, so that the tile loop vectorises.
inline int EndsOf(const Band& band, const Eigen::Vector3f& of, int ends[6]) {
  const Eigen::Vector3f a = band.near(of), b = band.far(of);
  const int ix = FastFloor(a.x()), iy = FastFloor(a.y()), iz = FastFloor(a.z());
  const int jx = FastFloor(b.x()), jy = FastFloor(b.y()), jz = FastFloor(b.z());
  ends[0] = ix;
  ends[1] = iy;
  ends[2] = iz;
  ends[3] = jx;
  ends[4] = jy;
  ends[5] = jz;
  const float dx = b.x() - a.x(), dy = b.y() - a.y(), dz = b.z() - a.z();
  const float tbx = dx > 0.0f ? static_cast<float>(ix + 1) - a.x() : a.x() - static_cast<float>(ix);
  const float tby = dy > 0.0f ? static_cast<float>(iy + 1) - a.y() : a.y() - static_cast<float>(iy);
  const float tbz = dz > 0.0f ? static_cast<float>(iz + 1) - a.z() : a.z() - static_cast<float>(iz);
  const float adx = std::abs(dx), ady = std::abs(dy), adz = std::abs(dz);
  // Only the bits of pairs along which both ends differ can matter; clearing the others keeps
  // noise in them from flagging a tile as changed.
  const bool sx = jx != ix, sy = jy != iy, sz = jz != iz;
  return ((sx && sy) ? ((tbx * ady <= tby * adx ? 1 : 0) | (tby * adx <= tbx * ady ? 2 : 0)) : 0) |
         ((sx && sz) ? ((tbx * adz <= tbz * adx ? 4 : 0) | (tbz * adx <= tbx * adz ? 8 : 0)) : 0) |
         ((sy && sz) ? ((tby * adz <= tbz * ady ? 16 : 0) | (tbz * ady <= tby * adz ? 32 : 0)) : 0);
}

// The first pass over a tile row (restrict parameters: GCC honours them on parameters, and
// vectorises the loop). usable: the tile has a usable pixel and its depths spread no more than
// split_spread (else it is split); changed: usable, and something differs from the tile before
// or the band is long enough to need the walk.
void TileEnds(const float* __restrict lo, const float* __restrict hi, int n,
              const Eigen::Vector3f& r0, const Eigen::Vector3f& dt, const Eigen::Vector3f& of,
              float trunc, float split_spread, int* __restrict usable, int* __restrict nx,
              int* __restrict ny, int* __restrict nz, int* __restrict fx, int* __restrict fy,
              int* __restrict fz, int* __restrict order, int* __restrict changed) {
  for (int t = 0; t < n; ++t) {
    const int ok = (lo[t] <= hi[t] ? 1 : 0) & (hi[t] - lo[t] <= split_spread ? 1 : 0);
    usable[t] = ok;
    const float l = ok ? lo[t] : 1.0f, h = ok ? hi[t] : 1.0f;  // finite arithmetic throughout
    Band band;
    band.rx = r0.x() + static_cast<float>(t) * dt.x();
    band.ry = r0.y() + static_cast<float>(t) * dt.y();
    band.rz = r0.z() + static_cast<float>(t) * dt.z();
    band.zn = std::max(l - trunc, 1e-3f);
    band.zf = h + trunc;
    int ends[6];
    order[t] = EndsOf(band, of, ends);
    nx[t] = ends[0];
    ny[t] = ends[1];
    nz[t] = ends[2];
    fx[t] = ends[3];
    fy[t] = ends[4];
    fz[t] = ends[5];
  }
  changed[0] = usable[0];
  for (int t = 1; t < n; ++t) {
    const int same = (usable[t - 1] == 1 ? 1 : 0) & (nx[t] == nx[t - 1] ? 1 : 0) &
                     (ny[t] == ny[t - 1] ? 1 : 0) & (nz[t] == nz[t - 1] ? 1 : 0) &
                     (fx[t] == fx[t - 1] ? 1 : 0) & (fy[t] == fy[t - 1] ? 1 : 0) &
                     (fz[t] == fz[t - 1] ? 1 : 0) & (order[t] == order[t - 1] ? 1 : 0);
    // A band longer than one block edge crosses blocks in an order the bits do not capture.
    const int walk =
        std::abs(fx[t] - nx[t]) + std::abs(fy[t] - ny[t]) + std::abs(fz[t] - nz[t]) > 2 ? 1 : 0;
    changed[t] = usable[t] & ((1 - same) | walk);
  }
}

// Inserts the blocks one band crosses, from its end blocks and crossing-order bits.
void InsertBand(const Band& band, const Eigen::Vector3f& of, const int ends[6], int order,
                const int origin[3], BlockKeySet* set, std::vector<std::uint64_t>* path) {
  auto pack = [&](int x, int y, int z) {
    return PackBlockIndex(x + origin[0], y + origin[1], z + origin[2]);
  };
  int differing = 0, manhattan = 0;
  for (int k = 0; k < 3; ++k) {
    const int n = std::abs(ends[3 + k] - ends[k]);
    manhattan += n;
    differing += n > 0 ? 1 : 0;
  }
  int cell[3] = {ends[0], ends[1], ends[2]};
  if (differing <= 1) {
    // Straight along one axis: every block from one end to the other.
    set->insert(pack(cell[0], cell[1], cell[2]));
    while (cell[0] != ends[3] || cell[1] != ends[4] || cell[2] != ends[5]) {
      for (int k = 0; k < 3; ++k)
        cell[k] += ends[3 + k] > cell[k] ? 1 : (ends[3 + k] < cell[k] ? -1 : 0);
      set->insert(pack(cell[0], cell[1], cell[2]));
    }
  } else if (manhattan == 2) {
    // One step along each of two axes i < j: the crossing-order bits of that pair name the block
    // between (both at a tie).
    const int i = ends[3] != ends[0] ? 0 : 1;
    const int j = ends[5] != ends[2] ? 2 : 1;
    const int pair = i == 0 ? (j == 1 ? 0 : 1) : 2;
    const int bits = (order >> (2 * pair)) & 3;
    set->insert(pack(cell[0], cell[1], cell[2]));
    for (int axis : {i, j}) {
      if (!(bits & (axis == i ? 1 : 2))) continue;
      int via[3] = {ends[0], ends[1], ends[2]};
      via[axis] = ends[3 + axis];
      set->insert(pack(via[0], via[1], via[2]));
    }
    set->insert(pack(ends[3], ends[4], ends[5]));
  } else {
    // Longer than one block edge (long bands, grazing rays): the full walk, from the same float
    // end points as the first pass.
    path->clear();
    WalkSegment(band.near(of).cast<double>(), band.far(of).cast<double>(), origin, path);
    for (std::uint64_t key : *path) set->insert(key);
  }
}

// Counts one image row's pixels by kind and writes each pixel's depth where usable, +inf (into
// lo) and -inf (into hi) elsewhere. Separate loops: GCC vectorises each alone, not together.
void MaskRow(const float* __restrict row, int w, float min_d, float max_d, float* __restrict lo,
             float* __restrict hi, PixelCounts* counts) {
  const float kInf = std::numeric_limits<float>::infinity();
  int invalid = 0, used = 0;
  for (int u = 0; u < w; ++u) {
    const float d = row[u];
    invalid += (d > 0.0f && d < kInf) ? 0 : 1;  // NaN fails every comparison
    used += (d >= min_d && d <= max_d) ? 1 : 0;
  }
  for (int u = 0; u < w; ++u) {
    const float d = row[u];
    const bool ok = (d >= min_d) & (d <= max_d);
    lo[u] = ok ? d : kInf;
    hi[u] = ok ? d : -kInf;
  }
  counts->invalid += invalid;
  counts->used += used;
  counts->out_of_range += w - invalid - used;
}

// Folds a masked row into the tiles' least and greatest usable depth (K known at compile time,
// so that the inner loop unrolls).
template <int K>
void FoldTiles(const float* __restrict lo_px, const float* __restrict hi_px, int w,
               float* __restrict lo, float* __restrict hi) {
  const int full = w / K;
  for (int t = 0; t < full; ++t) {
    float l = lo[t], h = hi[t];
    for (int j = 0; j < K; ++j) {
      l = std::min(l, lo_px[t * K + j]);
      h = std::max(h, hi_px[t * K + j]);
    }
    lo[t] = l;
    hi[t] = h;
  }
  for (int u = full * K; u < w; ++u) {
    lo[full] = std::min(lo[full], lo_px[u]);
    hi[full] = std::max(hi[full], hi_px[u]);
  }
}

}  // namespace

int BandTileSizePx(const PinholeCamera& camera, const TsdfConfig& config) {
  // rho = 0.71 k footprints at the far end must stay below half a voxel, with a 20 % margin.
  const double footprint_m =
      (config.max_depth_m + config.truncation_distance_m) / std::min(camera.fx_px, camera.fy_px);
  const double k = 0.8 * 0.5 * config.voxel_size_m / (0.71 * footprint_m);
  return std::clamp(static_cast<int>(k), 1, kMaxTilePx);
}

void BandCandidates::collect(const float* depth_m, const PinholeCamera& camera,
                             const Isometry3d& T_map_optical, const TsdfConfig& config,
                             PixelCounts* counts) {
  set_.clear();
  const int w = camera.width_px, h = camera.height_px;
  const int k = BandTileSizePx(camera, config);
  const int tiles = (w + k - 1) / k;
  lo_.resize(tiles);
  hi_.resize(tiles);
  lo_px_.resize(w);
  hi_px_.resize(w);
  rows_.resize(9 * static_cast<std::size_t>(tiles));
  int* usable = rows_.data();
  int* ends_of[6];
  for (int e = 0; e < 6; ++e) ends_of[e] = rows_.data() + (1 + e) * tiles;
  int* order = rows_.data() + 7 * tiles;
  int* changed = rows_.data() + 8 * tiles;
  const double inv_block_m = 1.0 / config.blockSizeM();
  // Everything in block units relative to the camera's block.
  const Eigen::Matrix3d R = T_map_optical.linear();
  const Eigen::Vector3d o = T_map_optical.translation() * inv_block_m;
  const int origin[3] = {FastFloor(o.x()), FastFloor(o.y()), FastFloor(o.z())};
  const Eigen::Vector3f of =
      Eigen::Vector3d(o.x() - origin[0], o.y() - origin[1], o.z() - origin[2]).cast<float>();
  const Eigen::Vector3d du = R.col(0) * (inv_block_m / camera.fx_px);
  const float trunc = static_cast<float>(config.truncation_distance_m);
  const float min_d = static_cast<float>(config.min_depth_m);
  const float max_d = static_cast<float>(config.max_depth_m);
  const float kInf = std::numeric_limits<float>::infinity();
  // The ray through pixel (u, v) in block units per metre of depth.
  // (The explicit return type matters: an Eigen expression would outlive its temporaries.)
  auto ray = [&](double u, double v) -> Eigen::Vector3f {
    const Eigen::Vector3d r =
        R * Eigen::Vector3d(0.0, (v - camera.cy_px) / camera.fy_px, 1.0) * inv_block_m +
        (u - camera.cx_px) * du;
    return r.cast<float>();
  };
  for (int tv = 0; tv * k < h; ++tv) {
    const int v0 = tv * k, v1 = std::min(v0 + k, h);
    std::fill(lo_.begin(), lo_.end(), kInf);
    std::fill(hi_.begin(), hi_.end(), -kInf);
    for (int v = v0; v < v1; ++v) {
      const float* row = depth_m + static_cast<std::size_t>(v) * w;
      MaskRow(row, w, min_d, max_d, lo_px_.data(), hi_px_.data(), counts);
      switch (k) {
        case 1:
          FoldTiles<1>(lo_px_.data(), hi_px_.data(), w, lo_.data(), hi_.data());
          break;
        case 2:
          FoldTiles<2>(lo_px_.data(), hi_px_.data(), w, lo_.data(), hi_.data());
          break;
        case 3:
          FoldTiles<3>(lo_px_.data(), hi_px_.data(), w, lo_.data(), hi_.data());
          break;
        default:
          FoldTiles<4>(lo_px_.data(), hi_px_.data(), w, lo_.data(), hi_.data());
          break;
      }
    }
    // Tile centres: ray(u0 + t k, vc) = r0 + t * dt.
    const double uc0 = 0.5 * (k - 1), vc = v0 + 0.5 * (v1 - v0 - 1);
    const Eigen::Vector3f r0 = ray(uc0, vc);
    const Eigen::Vector3f dt = (du * k).cast<float>();
    TileEnds(lo_.data(), hi_.data(), tiles, r0, dt, of, trunc, 2.0f * trunc, usable, ends_of[0],
             ends_of[1], ends_of[2], ends_of[3], ends_of[4], ends_of[5], order, changed);
    for (int t = 0; t < tiles; ++t) {
      if (!changed[t]) {
        // A tile at a depth edge: its pixels one by one.
        if (usable[t] || !(lo_[t] <= hi_[t])) continue;
        for (int v = v0; v < v1; ++v) {
          for (int u = t * k; u < std::min((t + 1) * k, w); ++u) {
            const float d = depth_m[static_cast<std::size_t>(v) * w + u];
            if (!(d >= min_d && d <= max_d)) continue;
            const Eigen::Vector3f r = ray(u, v);
            const Band band{r.x(), r.y(), r.z(), std::max(d - trunc, 1e-3f), d + trunc};
            int ends[6];
            const int bits = EndsOf(band, of, ends);
            InsertBand(band, of, ends, bits, origin, &set_, &path_);
          }
        }
        continue;
      }
      const Band band{
          r0.x() + static_cast<float>(t) * dt.x(), r0.y() + static_cast<float>(t) * dt.y(),
          r0.z() + static_cast<float>(t) * dt.z(), std::max(lo_[t] - trunc, 1e-3f), hi_[t] + trunc};
      int ends[6];
      for (int e = 0; e < 6; ++e) ends[e] = ends_of[e][t];
      InsertBand(band, of, ends, order[t], origin, &set_, &path_);
    }
  }
}

}  // namespace asu::fusion
