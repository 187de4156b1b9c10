#include "asu_semantic/semantic_input.h"

#include <cmath>
#include <cstring>

namespace asu::semantic {

bool VolumeMatchesNetwork(const fusion::TsdfConfig& config) {
  return config.block_size_voxels == kBlockSizeVoxels;
}

namespace {

// Fills the input channels of the voxels of one (present) block that fall inside the cube.
// (ox, oy, oz): the block's first voxel in cube coordinates (may be negative or beyond the cube).
void CopyBlock(const fusion::TsdfBlock& block, int ox, int oy, int oz, float inv_trunc,
               float* out, int* nonfinite) {
  constexpr int s = kBlockSizeVoxels;
  constexpr int n = kInputSizeVoxels;
  float* c_tsdf = out;
  float* c_obs = out + kInputVoxels;
  float* c_r = out + 2 * kInputVoxels;
  float* c_g = out + 3 * kInputVoxels;
  float* c_b = out + 4 * kInputVoxels;
  for (int z = 0; z < s; ++z) {
    const int cz = oz + z;
    if (cz < 0 || cz >= n) continue;
    for (int y = 0; y < s; ++y) {
      const int cy = oy + y;
      if (cy < 0 || cy >= n) continue;
      for (int x = 0; x < s; ++x) {
        const int cx = ox + x;
        if (cx < 0 || cx >= n) continue;
        const int li = x + s * (y + s * z);
        const float w = block.weight[li];
        const float t = block.tsdf_m[li];
        if (!std::isfinite(w) || !std::isfinite(t)) {
          if (nonfinite) ++*nonfinite;
          continue;
        }
        if (!(w > 0.0f)) continue;
        const int ci = cx + n * (cy + n * cz);
        float v = t * inv_trunc;
        c_tsdf[ci] = v > 1.0f ? 1.0f : (v < -1.0f ? -1.0f : v);
        c_obs[ci] = 1.0f;
        c_r[ci] = block.rgb[3 * li] * (1.0f / 255.0f) - 0.5f;
        c_g[ci] = block.rgb[3 * li + 1] * (1.0f / 255.0f) - 0.5f;
        c_b[ci] = block.rgb[3 * li + 2] * (1.0f / 255.0f) - 0.5f;
      }
    }
  }
}

}  // namespace

void EncodeBlockInput(const fusion::TsdfVolume& volume, const BlockIndex& block_index, float* out,
                      int* nonfinite_voxels) {
  constexpr int s = kBlockSizeVoxels;
  constexpr int n = kInputSizeVoxels;
  const fusion::TsdfConfig& config = volume.config();
  std::memset(out, 0, sizeof(float) * 5 * kInputVoxels);
  // Height channel: a function of z only.
  float* c_h = out + 5 * kInputVoxels;
  const int z0 = block_index.z() * s - kHaloVoxels;
  for (int cz = 0; cz < n; ++cz) {
    const double z_m = (z0 + cz + 0.5) * config.voxel_size_m;
    const float h = static_cast<float>((z_m - kHeightOffsetM) / kHeightScaleM);
    float* plane = c_h + cz * n * n;
    for (int i = 0; i < n * n; ++i) plane[i] = h;
  }
  const float inv_trunc = static_cast<float>(1.0 / config.truncation_distance_m);
  int nonfinite = 0;
  // The cube spans the block and its 26 neighbours (halo = one block).
  static_assert(kHaloVoxels == kBlockSizeVoxels, "the cube is the 3x3x3 block neighbourhood");
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const BlockIndex b = block_index + BlockIndex(dx, dy, dz);
        const fusion::TsdfBlock* block = volume.findBlock(b);
        if (!block) continue;
        CopyBlock(*block, (dx + 1) * s, (dy + 1) * s, (dz + 1) * s, inv_trunc, out, &nonfinite);
      }
  if (nonfinite_voxels) *nonfinite_voxels = nonfinite;
}

namespace {

bool Usable(float tsdf_m, float weight) {
  return weight > 0.0f && std::isfinite(weight) && std::isfinite(tsdf_m);
}

}  // namespace

int SurfaceMask(const fusion::TsdfVolume& volume, const fusion::TsdfBlock& block,
                std::uint8_t* mask) {
  constexpr int s = kBlockSizeVoxels;
  const double voxel_size_m = volume.config().voxel_size_m;
  // Neighbouring blocks at the six faces: -x, +x, -y, +y, -z, +z.
  const BlockIndex offsets[6] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
  const fusion::TsdfBlock* face[6];
  for (int f = 0; f < 6; ++f) face[f] = volume.findBlock(block.index + offsets[f]);
  int count = 0;
  for (int z = 0; z < s; ++z)
    for (int y = 0; y < s; ++y)
      for (int x = 0; x < s; ++x) {
        const int v = x + s * (y + s * z);
        const float t = block.tsdf_m[v];
        mask[v] = 0;
        if (!Usable(t, block.weight[v])) continue;
        bool surface = IsInSurfaceBand(t, block.weight[v], voxel_size_m);
        const int c[3] = {x, y, z};
        for (int f = 0; f < 6 && !surface; ++f) {
          const int axis = f / 2, dir = (f % 2) ? 1 : -1;
          int n[3] = {x, y, z};
          n[axis] += dir;
          const fusion::TsdfBlock* nb = &block;
          if (n[axis] < 0 || n[axis] >= s) {
            nb = face[f];
            if (!nb) continue;
            n[axis] = c[axis] + dir - dir * s;  // wraps to the other side of the neighbour
          }
          const int u = n[0] + s * (n[1] + s * n[2]);
          const float tn = nb->tsdf_m[u];
          if (!Usable(tn, nb->weight[u])) continue;
          if ((t <= 0.0f) != (tn <= 0.0f) && std::fabs(t) <= std::fabs(tn)) surface = true;
        }
        mask[v] = surface ? 1 : 0;
        count += surface;
      }
  return count;
}

bool HasSurfaceVoxel(const fusion::TsdfVolume& volume, const fusion::TsdfBlock& block) {
  std::uint8_t mask[kBlockVoxels];
  return SurfaceMask(volume, block, mask) > 0;
}

}  // namespace asu::semantic
