// Incremental meshing after each integration equals a full re-mesh; the neighbours matter.
#include "asu_fusion/mesh_extractor.h"

#include <gtest/gtest.h>

#include <set>

#include "asu_fusion/tsdf_integrator.h"
#include "synthetic_scene.h"

namespace asu::fusion {
namespace {

using testing::Box;
using testing::LookAt;
using testing::Plane;
using testing::RenderDepth;
using testing::SmallCamera;

void ExpectSameMeshes(const MeshExtractor& a, const MeshExtractor& b) {
  ASSERT_EQ(a.blockMeshes().size(), b.blockMeshes().size());
  for (const auto& [index, mesh] : a.blockMeshes()) {
    const BlockMesh* other = b.blockMesh(index);
    ASSERT_NE(other, nullptr) << index.transpose();
    EXPECT_TRUE(mesh == *other) << index.transpose();
  }
  EXPECT_TRUE(a.wholeMesh() == b.wholeMesh());
}

TEST(MeshExtractor, IncrementalEqualsFullRemesh) {
  const PinholeCamera cam = SmallCamera();
  TsdfVolume volume(TsdfConfig{});
  const Plane floor{Eigen::Vector3d::UnitZ(), 0.013};
  const Box box{{2.0, -0.31, 0.013}, {2.6, 0.37, 0.77}};
  const Plane wall{Eigen::Vector3d::UnitX(), 3.52};
  TsdfIntegrator integrator;
  MeshExtractor incremental;
  std::size_t neighbours_that_changed = 0;
  for (int f = 0; f < 8; ++f) {
    const Isometry3d T = LookAt({0.2 * f, -1.0 + 0.15 * f, 1.2}, {2.3, 0.3 * f - 1.0, 0.4});
    const std::vector<float> depth = RenderDepth(cam, T, floor, box, wall);
    std::vector<std::uint8_t> rgb(3 * depth.size());
    for (std::size_t i = 0; i < rgb.size(); ++i)
      rgb[i] = static_cast<std::uint8_t>((i * 7 + f * 31) & 255);
    const ColorImageView color{cam.width_px, cam.height_px, rgb.data()};
    IntegrationResult r;
    ASSERT_TRUE(
        integrator
            .integrate({cam.width_px, cam.height_px, depth.data()}, &color, cam, T, &volume, &r)
            .ok());
    const auto before = incremental.blockMeshes();
    const std::vector<BlockIndex> remeshed = incremental.update(volume, r.changed_blocks);
    const std::set<BlockIndex, BlockIndexLess> changed(r.changed_blocks.begin(),
                                                       r.changed_blocks.end());
    for (const BlockIndex& b : remeshed) {
      if (changed.count(b)) continue;
      auto it = before.find(b);
      const BlockMesh* now = incremental.blockMesh(b);
      if (it == before.end() || !now || !(it->second == *now)) ++neighbours_that_changed;
    }
    MeshExtractor full;
    full.rebuildAll(volume);
    ExpectSameMeshes(incremental, full);
  }
  // Blocks that did not change themselves but whose cubes read a changed neighbour got new
  // meshes: re-meshing only the changed blocks would have been wrong.
  EXPECT_GT(neighbours_that_changed, 0u);
  EXPECT_GT(incremental.numTriangles(), 1000u);
}

TEST(MeshExtractor, RemovedBlocksLoseTheirMesh) {
  const PinholeCamera cam = SmallCamera();
  TsdfVolume volume(TsdfConfig{});
  const Plane wall{Eigen::Vector3d::UnitX(), 2.03};
  const Isometry3d T = LookAt({0.0, 0.1, 1.0}, {3.0, 0.1, 1.0});
  const std::vector<float> depth = RenderDepth(cam, T, wall);
  TsdfIntegrator integrator;
  IntegrationResult r;
  ASSERT_TRUE(
      integrator
          .integrate({cam.width_px, cam.height_px, depth.data()}, nullptr, cam, T, &volume, &r)
          .ok());
  MeshExtractor extractor;
  extractor.update(volume, r.changed_blocks);
  ASSERT_GT(extractor.numTriangles(), 0u);
  const std::vector<BlockIndex> all = volume.blockIndices();
  volume.clear();
  extractor.update(volume, all);
  EXPECT_EQ(extractor.numTriangles(), 0u);
  EXPECT_TRUE(extractor.blockMeshes().empty());
}

}  // namespace
}  // namespace asu::fusion
