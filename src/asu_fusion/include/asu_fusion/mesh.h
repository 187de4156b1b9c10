// Triangle meshes extracted from the TSDF: one per block (with the edge each vertex sits on, so
// that blocks can be stitched) and the stitched whole.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace asu::fusion {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices_m;              // map frame
  std::vector<std::array<std::uint8_t, 3>> colors_rgb;  // one per vertex
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from free space
  bool operator==(const TriangleMesh& other) const {
    return vertices_m == other.vertices_m && colors_rgb == other.colors_rgb &&
           triangles == other.triangles;
  }
};

// The mesh of the cubes a block owns: the cubes whose lowest corner is a voxel centre of the
// block (they read voxels of the +x/+y/+z neighbour blocks too).
struct BlockMesh {
  TriangleMesh mesh;
  // Per vertex: the grid edge it lies on, as ((z * n + y) * n + x) * 3 + axis with (x, y, z) the
  // edge's lower voxel relative to the block's first voxel (each in 0..block_size, n =
  // block_size + 1), or kCentreVertex for a polygon centre (never shared with another block).
  std::vector<std::uint32_t> edge_ids;
  static constexpr std::uint32_t kCentreVertex = 0xFFFFFFFFu;
  bool operator==(const BlockMesh& other) const {
    return mesh == other.mesh && edge_ids == other.edge_ids;
  }
};

}  // namespace asu::fusion
