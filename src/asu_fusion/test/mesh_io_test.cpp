// PLY output is read back by PCL's PLY reader with the same vertices, colours and faces.
#include "asu_fusion/mesh_io.h"

#include <gtest/gtest.h>
#include <pcl/PolygonMesh.h>
#include <pcl/conversions.h>
#include <pcl/io/ply_io.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "asu_fusion/surface_points.h"

namespace asu::fusion {
namespace {

TriangleMesh Tetrahedron() {
  TriangleMesh m;
  m.vertices_m = {{0.f, 0.f, 0.f}, {1.f, 0.f, 0.f}, {0.f, 1.f, 0.f}, {0.f, 0.f, 1.25f}};
  m.colors_rgb = {{{255, 0, 0}}, {{0, 255, 0}}, {{0, 0, 255}}, {{10, 20, 30}}};
  m.triangles = {{{0, 2, 1}}, {{0, 1, 3}}, {{1, 2, 3}}, {{2, 0, 3}}};
  return m;
}

TEST(MeshIo, PlyIsReadableByPcl) {
  const std::string path = "/tmp/asu_fusion_test_" + std::to_string(getpid()) + "_mesh.ply";
  const TriangleMesh mesh = Tetrahedron();
  ASSERT_TRUE(SaveMeshPly(mesh, path).ok());
  std::ifstream in(path, std::ios::binary);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "ply");
  std::getline(in, first);
  EXPECT_EQ(first, "format binary_little_endian 1.0");

  pcl::PolygonMesh read;
  ASSERT_EQ(pcl::io::loadPLYFile(path, read), 0);
  ASSERT_EQ(read.polygons.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    ASSERT_EQ(read.polygons[i].vertices.size(), 3u);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(read.polygons[i].vertices[k], mesh.triangles[i][k]);
  }
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  pcl::fromPCLPointCloud2(read.cloud, cloud);
  ASSERT_EQ(cloud.size(), 4u);
  EXPECT_FLOAT_EQ(cloud[3].z, 1.25f);
  EXPECT_EQ(cloud[3].r, 10);
  EXPECT_EQ(cloud[3].g, 20);
  EXPECT_EQ(cloud[3].b, 30);
  EXPECT_EQ(cloud[0].r, 255);
  std::remove(path.c_str());
}

TEST(MeshIo, SurfacePointsCarryPositionsAndColours) {
  const pcl::PointCloud<pcl::PointXYZRGB> cloud = SurfacePointCloud(Tetrahedron());
  ASSERT_EQ(cloud.size(), 4u);
  EXPECT_EQ(cloud.width, 4u);
  EXPECT_FLOAT_EQ(cloud[1].x, 1.0f);
  EXPECT_EQ(cloud[2].b, 255);
}

TEST(MeshIo, UnwritablePathNamesTheFile) {
  const Status s = SaveMeshPly(Tetrahedron(), "/nonexistent_dir/mesh.ply");
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/nonexistent_dir/mesh.ply"), std::string::npos);
}

}  // namespace
}  // namespace asu::fusion
