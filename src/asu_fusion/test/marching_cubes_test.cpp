// The generated case table and the meshes it gives: closed, oriented, on the surface.
#include "asu_fusion/marching_cubes.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <map>
#include <random>
#include <set>

#include "asu_fusion/mesh_extractor.h"

namespace asu::fusion {
namespace {

// Fills every voxel of the blocks in [lo, hi] (block indices) with f(voxel centre).
template <typename F>
void FillVolume(TsdfVolume* volume, const BlockIndex& lo, const BlockIndex& hi, F f) {
  const int s = volume->config().block_size_voxels;
  for (int bz = lo.z(); bz <= hi.z(); ++bz) {
    for (int by = lo.y(); by <= hi.y(); ++by) {
      for (int bx = lo.x(); bx <= hi.x(); ++bx) {
        TsdfBlock* b = volume->allocateBlock(BlockIndex(bx, by, bz));
        for (int i = 0; i < s * s * s; ++i) {
          const VoxelIndex vi = b->index * s + VoxelIndex(i % s, (i / s) % s, i / (s * s));
          Voxel v;
          v.weight = 1.0f;
          v.tsdf_m = f(vi, VoxelCenter(vi, volume->config().voxel_size_m));
          v.rgb = {static_cast<std::uint8_t>(vi.x() & 255), 100, 200};
          b->setVoxel(i, v);
        }
      }
    }
  }
}

// Every undirected edge is used by exactly two triangles, once in each direction.
void ExpectClosedAndOriented(const TriangleMesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      ASSERT_NE(t[k], t[(k + 1) % 3]);
      ++directed[{t[k], t[(k + 1) % 3]}];
    }
  }
  int bad = 0;
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    if (count != 1 || reverse == directed.end() || reverse->second != 1) ++bad;
  }
  EXPECT_EQ(bad, 0) << "of " << directed.size() << " directed edges";
}

TEST(MarchingCubesTable, EveryCaseUsesExactlyItsCrossingEdges) {
  const auto& table = MarchingCubesTable();
  EXPECT_TRUE(table[0].triangles.empty());
  EXPECT_TRUE(table[255].triangles.empty());
  EXPECT_EQ(table[1].triangles.size(), 1u);  // one corner cut off
  EXPECT_EQ(table[3].triangles.size(), 2u);  // two adjacent corners: a quad
  for (int mask = 1; mask < 255; ++mask) {
    std::set<int> crossing, used;
    for (int e = 0; e < kNumCubeEdges; ++e) {
      if (((mask >> kEdgeCorners[e][0]) & 1) != ((mask >> kEdgeCorners[e][1]) & 1))
        crossing.insert(e);
    }
    for (const auto& t : table[mask].triangles) {
      for (std::uint8_t v : t) {
        if (v < kFirstCentreVertex) used.insert(v);
      }
    }
    for (const auto& p : table[mask].centred_polygons) used.insert(p.begin(), p.end());
    EXPECT_EQ(used, crossing) << "case " << mask;
  }
}

TEST(MarchingCubes, SphereMeshIsClosedOnTheSphereAndFacesOutward) {
  TsdfVolume volume(TsdfConfig{});
  const double s = volume.config().voxel_size_m;
  const double trunc = volume.config().truncation_distance_m;
  const Eigen::Vector3d centre(0.13, -0.21, 0.37);
  const double radius = 0.7;
  FillVolume(&volume, BlockIndex(-3, -3, -2), BlockIndex(2, 2, 3),
             [&](const VoxelIndex&, const Eigen::Vector3d& p) {
               return static_cast<float>(std::clamp((p - centre).norm() - radius, -trunc, trunc));
             });
  MeshExtractor extractor;
  extractor.rebuildAll(volume);
  const TriangleMesh mesh = extractor.wholeMesh();
  ASSERT_GT(mesh.triangles.size(), 1000u);
  ExpectClosedAndOriented(mesh);
  // A sphere: Euler characteristic V - E + F = 2.
  const long long V = static_cast<long long>(mesh.vertices_m.size());
  const long long F = static_cast<long long>(mesh.triangles.size());
  EXPECT_EQ(V - 3 * F / 2 + F, 2);
  double worst = 0.0;
  for (const Eigen::Vector3f& v : mesh.vertices_m) {
    worst = std::max(worst, std::abs((v.cast<double>() - centre).norm() - radius));
  }
  EXPECT_LT(worst, 0.5 * s);
  int inward = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices_m[t[0]].cast<double>(),
                          b = mesh.vertices_m[t[1]].cast<double>(),
                          c = mesh.vertices_m[t[2]].cast<double>();
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-12) continue;  // degenerate (a vertex on a voxel centre)
    if (n.dot((a + b + c) / 3.0 - centre) <= 0.0) ++inward;
  }
  EXPECT_EQ(inward, 0);
}

TEST(MarchingCubes, RandomFieldMeshIsClosedThroughAmbiguousFaces) {
  // Noise makes every ambiguous face configuration appear; the outer layer is positive so the
  // surface must close inside the filled region.
  TsdfVolume volume(TsdfConfig{});
  std::mt19937 rng(5);
  // Inside (-truncation, truncation): no corner is clamped, so every cube is meshed.
  std::uniform_real_distribution<float> noise(-0.14f, 0.14f);
  const int s = volume.config().block_size_voxels;
  FillVolume(&volume, BlockIndex(0, 0, 0), BlockIndex(2, 1, 1),
             [&](const VoxelIndex& v, const Eigen::Vector3d&) {
               const bool border = v.x() == 0 || v.y() == 0 || v.z() == 0 || v.x() == 3 * s - 1 ||
                                   v.y() == 2 * s - 1 || v.z() == 2 * s - 1;
               const float r = noise(rng);
               return border ? 0.1f : (r == 0.0f ? 0.01f : r);
             });
  MeshExtractor extractor;
  extractor.rebuildAll(volume);
  const TriangleMesh mesh = extractor.wholeMesh();
  ASSERT_GT(mesh.triangles.size(), 1000u);
  ExpectClosedAndOriented(mesh);
  int centred_cases = 0;
  for (const auto& c : MarchingCubesTable()) centred_cases += c.centred_polygons.empty() ? 0 : 1;
  EXPECT_GT(centred_cases, 0);
}

TEST(MarchingCubes, CubesWithACornerClampedAtTheTruncationAreSkipped) {
  // A plane x = 0.52 m, observed, but with the voxels in front of it clamped at +truncation (as a
  // grazing or inconsistent view leaves them): no measured crossing, so no surface by default.
  TsdfVolume volume(TsdfConfig{});
  const float trunc = static_cast<float>(volume.config().truncation_distance_m);
  FillVolume(&volume, BlockIndex(0, 0, 0), BlockIndex(2, 1, 1),
             [&](const VoxelIndex&, const Eigen::Vector3d& p) {
               return p.x() < 0.52 ? trunc : static_cast<float>(0.52 - p.x());
             });
  MeshExtractor skipping;
  skipping.rebuildAll(volume);
  EXPECT_EQ(skipping.numTriangles(), 0u);
  MeshConfig keep;
  keep.skip_truncated_corners = false;
  MeshExtractor keeping(keep);
  keeping.rebuildAll(volume);
  EXPECT_GT(keeping.numTriangles(), 100u);
}

}  // namespace
}  // namespace asu::fusion
