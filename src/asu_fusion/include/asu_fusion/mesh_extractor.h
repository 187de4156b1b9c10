// Incremental marching cubes over a TsdfVolume (table: marching_cubes.h). The zero level set is
// extracted per block; a cube is meshed only when its eight voxels are observed (weight above
// MeshConfig::min_weight) and none is clamped at the truncation distance. Vertices are placed on
// the grid edges by linear interpolation of the signed distance, coloured by interpolating the
// voxel colours.
//
// Incremental rule: a block's cubes read its own voxels and those of the blocks at +x, +y, +z
// (and their diagonal combinations), so when block B changes, B and the seven blocks at
// B - (dx, dy, dz), d in {0, 1}^3, are re-meshed. This gives exactly the meshes a full re-mesh
// gives, since a block's mesh is a deterministic function of the voxels it reads.
#pragma once

#include <cstddef>
#include <unordered_map>
#include <vector>

#include "asu_fusion/mesh.h"
#include "asu_fusion/tsdf_volume.h"

namespace asu::fusion {

struct MeshConfig {
  float min_weight = 0.0f;  // voxels with weight <= this are treated as unobserved
  // Cubes with a corner at the truncation distance (+ or -) are skipped: between such corners
  // the zero crossing is not measured but an artefact of clamping (e.g. free space seen from
  // one side next to a surface's back seen from another).
  bool skip_truncated_corners = true;
};

// Meshes one block of the volume (the block need not exist: then the mesh is empty).
void MeshBlock(const TsdfVolume& volume, const BlockIndex& index, const MeshConfig& config,
               BlockMesh* out);

class MeshExtractor {
 public:
  explicit MeshExtractor(const MeshConfig& config = MeshConfig()) : config_(config) {}

  // Re-meshes the changed blocks and the blocks whose cubes read them; blocks that no longer
  // exist lose their mesh. Returns the re-meshed block indices (sorted).
  std::vector<BlockIndex> update(const TsdfVolume& volume, const std::vector<BlockIndex>& changed);
  // Re-meshes every block from scratch (after a volume was loaded or replaced).
  void rebuildAll(const TsdfVolume& volume);
  void clear() { meshes_.clear(); }

  // The mesh of one block; nullptr when it has no triangles.
  const BlockMesh* blockMesh(const BlockIndex& index) const;
  const std::unordered_map<BlockIndex, BlockMesh, IndexHash>& blockMeshes() const {
    return meshes_;
  }
  std::size_t numTriangles() const;

  // Every block's mesh stitched into one (vertices on shared edges merged), blocks in
  // BlockIndexLess order, so the result is deterministic.
  TriangleMesh wholeMesh() const;

 private:
  MeshConfig config_;
  int block_size_voxels_ = kDefaultBlockSizeVoxels;  // of the volume last meshed
  std::unordered_map<BlockIndex, BlockMesh, IndexHash> meshes_;
};

}  // namespace asu::fusion
