#include "asu_sim/scene_io.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace asu::sim {
namespace {

std::string TempPath(const std::string& name) { return ::testing::TempDir() + "/" + name; }

Scene SampleScene() {
  Scene s;
  s.name = "sample";
  s.source = "test";
  s.seed = 42;
  s.floor_area_m2 = 12.5;
  s.start_pose = {1.0, 2.0, 0.5};
  s.rooms.push_back({"office", Eigen::Vector2d(0, 0), Eigen::Vector2d(5, 2.5)});
  SceneObject chair;
  chair.instance_id = 3;
  chair.class_id = ToId(SemanticClass::kChair);
  chair.name = "chair_3";
  Part seat;
  seat.T_map_part = MakeIsometryRpy(Vector3d(1, 1, 0.45), 0.1, -0.2, 0.7);
  seat.size_m = Vector3d(0.45, 0.4, 0.05);
  seat.rgb = {{10, 20, 30}};
  Part leg = seat;
  leg.shape = ShapeType::kCylinder;
  leg.size_m = Vector3d(0.02, 0.02, 0.42);
  Part mesh_part;
  mesh_part.shape = ShapeType::kMesh;
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0.25f}};
  mesh->triangles = {{0, 1, 2}};
  mesh_part.mesh = mesh;
  chair.parts = {seat, leg, mesh_part};
  s.objects.push_back(chair);
  return s;
}

void WriteFile(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(SceneIo, RoundTripIsExact) {
  const Scene s = SampleScene();
  const std::string path = TempPath("scene_roundtrip.yaml");
  ASSERT_TRUE(SaveScene(s, path).ok());
  Scene r;
  const Status st = LoadScene(path, &r);
  ASSERT_TRUE(st.ok()) << st.message();
  EXPECT_EQ(r.name, s.name);
  EXPECT_EQ(r.seed, 42u);
  EXPECT_DOUBLE_EQ(r.start_pose.yaw_rad, 0.5);
  ASSERT_EQ(r.rooms.size(), 1u);
  EXPECT_EQ(r.rooms[0].max_m, Eigen::Vector2d(5, 2.5));
  ASSERT_EQ(r.objects.size(), 1u);
  const SceneObject& o = r.objects[0];
  EXPECT_EQ(o.instance_id, 3);
  EXPECT_EQ(o.class_id, ToId(SemanticClass::kChair));
  ASSERT_EQ(o.parts.size(), 3u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(o.parts[i].T_map_part.matrix().isApprox(s.objects[0].parts[i].T_map_part.matrix(), 1e-12));
    EXPECT_EQ(o.parts[i].size_m, s.objects[0].parts[i].size_m);
    EXPECT_EQ(o.parts[i].rgb, s.objects[0].parts[i].rgb);
  }
  EXPECT_EQ(o.parts[1].shape, ShapeType::kCylinder);
  ASSERT_TRUE(o.parts[2].mesh);
  EXPECT_EQ(o.parts[2].mesh->vertices[2], Eigen::Vector3f(0, 1, 0.25f));
  EXPECT_EQ(o.parts[2].mesh->triangles[0], Eigen::Vector3i(0, 1, 2));
}

TEST(SceneIo, ErrorsNameFileAndField) {
  const std::string path = TempPath("scene_bad.yaml");
  ASSERT_TRUE(SaveScene(SampleScene(), path).ok());
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Unknown class name.
  std::string bad = text;
  bad.replace(bad.find("class: chair"), 12, "class: spaceship");
  WriteFile(path, bad);
  Scene r;
  Status st = LoadScene(path, &r);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find(path), std::string::npos) << st.message();
  EXPECT_NE(st.message().find("objects[0].class"), std::string::npos) << st.message();
  EXPECT_NE(st.message().find("line "), std::string::npos) << st.message();
  // Wrong version.
  bad = text;
  bad.replace(bad.find("asu_scene_version: 1"), 20, "asu_scene_version: 9");
  WriteFile(path, bad);
  st = LoadScene(path, &r);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("unsupported version 9"), std::string::npos) << st.message();
  // Broken YAML syntax.
  WriteFile(path, "asu_scene_version: 1\nobjects: [\n  {a: 1\n");
  st = LoadScene(path, &r);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("line "), std::string::npos) << st.message();
  // Negative size and missing file.
  bad = text;
  bad.replace(bad.find("size_m: [0.45"), 13, "size_m: [-0.4");
  WriteFile(path, bad);
  st = LoadScene(path, &r);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("size_m"), std::string::npos) << st.message();
  EXPECT_FALSE(LoadScene(TempPath("does_not_exist.yaml"), &r).ok());
  // The output scene is untouched by failed loads.
  EXPECT_TRUE(r.objects.empty());
}

}  // namespace
}  // namespace asu::sim
