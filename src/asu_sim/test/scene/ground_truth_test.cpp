#include "asu_sim/ground_truth.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>

namespace asu::sim {
namespace {

SceneObject Box(InstanceId id, SemanticClass c, const Vector3d& center_m, const Vector3d& size_m) {
  SceneObject o;
  o.instance_id = id;
  o.class_id = ToId(c);
  Part p;
  p.T_map_part.translation() = center_m;
  p.size_m = size_m;
  o.parts.push_back(p);
  return o;
}

TEST(GroundTruth, BoxSurfaceVoxelsCarryClassAndInstance) {
  Scene s;
  // A 0.5 m cube aligned to the grid: x, y in [1.0, 1.5], z in [0, 0.5].
  s.objects.push_back(Box(7, SemanticClass::kCabinet, Vector3d(1.25, 1.25, 0.25), Vector3d(0.5, 0.5, 0.5)));
  const GroundTruthGrid g = ComputeGroundTruth(s, 0.05);
  ASSERT_FALSE(g.voxels.empty());
  int top = 0;
  for (const LabeledVoxel& v : g.voxels) {
    EXPECT_EQ(v.class_id, ToId(SemanticClass::kCabinet));
    EXPECT_EQ(v.instance_id, 7);
    // Every voxel touches the cube's surface: inside the cube's bounds grown by one voxel.
    EXPECT_GE(v.index.x(), 19);
    EXPECT_LE(v.index.x(), 30);
    EXPECT_GE(v.index.z(), 0);  // nothing below the floor top
    if (v.index.z() == 10) ++top;
  }
  // The top face at z = 0.5 lands in voxel layer k = 10 (floor(0.5 / 0.05)), 11 x 11 cells there
  // because the faces at x = 1.5 and y = 1.5 fall into cells 30.
  EXPECT_EQ(top, 11 * 11);
}

TEST(GroundTruth, FurnitureWinsOverWall) {
  Scene s;
  s.objects.push_back(Box(1, SemanticClass::kWall, Vector3d(0, 0, 1), Vector3d(0.1, 4, 2)));
  s.objects.push_back(Box(2, SemanticClass::kBookshelf, Vector3d(0.2, 0, 1), Vector3d(0.3, 1, 2)));
  const GroundTruthGrid g = ComputeGroundTruth(s, 0.05);
  std::map<int, int> by_instance;
  for (const LabeledVoxel& v : g.voxels) {
    ++by_instance[v.instance_id];
    // The bookshelf back at x = 0.05 touches the wall face: the shared voxels are the bookshelf's.
    if (v.index.x() == 1 && std::abs(v.index.y()) < 8 && v.index.z() > 2 && v.index.z() < 38) {
      EXPECT_EQ(v.instance_id, 2);
    }
  }
  EXPECT_GT(by_instance[1], 0);
  EXPECT_GT(by_instance[2], 0);
}

TEST(GroundTruth, PlyRoundTripAndMalformedFiles) {
  Scene s;
  s.objects.push_back(Box(5, SemanticClass::kTable, Vector3d(-1.03, 2.2, 0.4), Vector3d(0.8, 0.6, 0.05)));
  const GroundTruthGrid g = ComputeGroundTruth(s, 0.05);
  const std::string path = ::testing::TempDir() + "/gt.ply";
  ASSERT_TRUE(SaveGroundTruthPly(g, path).ok());
  GroundTruthGrid r;
  const Status st = LoadGroundTruthPly(path, &r);
  ASSERT_TRUE(st.ok()) << st.message();
  EXPECT_DOUBLE_EQ(r.voxel_size_m, 0.05);
  ASSERT_EQ(r.voxels.size(), g.voxels.size());
  for (std::size_t i = 0; i < g.voxels.size(); ++i) {
    EXPECT_EQ(r.voxels[i].index, g.voxels[i].index);
    EXPECT_EQ(r.voxels[i].class_id, g.voxels[i].class_id);
    EXPECT_EQ(r.voxels[i].instance_id, g.voxels[i].instance_id);
  }
  // Truncated file.
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(path, std::ios::binary) << bytes.substr(0, bytes.size() - 10);
  const Status bad = LoadGroundTruthPly(path, &r);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("truncated"), std::string::npos) << bad.message();
  std::ofstream(path) << "not a ply\n";
  EXPECT_FALSE(LoadGroundTruthPly(path, &r).ok());
}

}  // namespace
}  // namespace asu::sim
