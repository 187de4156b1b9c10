// The one volumetric grid convention (ARCHITECTURE.md habit 9): voxels of voxel_size_m aligned
// to the world origin; voxel (i, j, k) covers [i*s, (i+1)*s) x [j*s, (j+1)*s) x [k*s, (k+1)*s)
// in the map frame. Blocks group block_size^3 voxels, aligned the same way.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace asu {

using VoxelIndex = Eigen::Vector3i;
using BlockIndex = Eigen::Vector3i;

inline VoxelIndex VoxelIndexOf(const Eigen::Vector3d& p_map_m, double voxel_size_m) {
  return VoxelIndex(static_cast<int>(std::floor(p_map_m.x() / voxel_size_m)),
                    static_cast<int>(std::floor(p_map_m.y() / voxel_size_m)),
                    static_cast<int>(std::floor(p_map_m.z() / voxel_size_m)));
}

inline Eigen::Vector3d VoxelCenter(const VoxelIndex& v, double voxel_size_m) {
  return (v.cast<double>() + Eigen::Vector3d::Constant(0.5)) * voxel_size_m;
}

// Floor division, correct for negative indices.
inline int FloorDiv(int a, int b) { return (a >= 0) ? a / b : -((-a + b - 1) / b); }

inline BlockIndex BlockIndexOf(const VoxelIndex& v, int block_size_voxels) {
  return BlockIndex(FloorDiv(v.x(), block_size_voxels), FloorDiv(v.y(), block_size_voxels),
                    FloorDiv(v.z(), block_size_voxels));
}

// Hash for Eigen::Vector3i keys in unordered containers.
struct IndexHash {
  std::size_t operator()(const Eigen::Vector3i& v) const {
    return static_cast<std::size_t>(v.x()) * 73856093u ^ static_cast<std::size_t>(v.y()) * 19349669u ^
           static_cast<std::size_t>(v.z()) * 83492791u;
  }
};

constexpr double kDefaultVoxelSizeM = 0.05;
constexpr int kDefaultBlockSizeVoxels = 8;

}  // namespace asu
