#include "asu_sim/model_library.h"

#include <gtest/gtest.h>

#include <cmath>

namespace asu::sim {
namespace {

Part Box(const Vector3d& centre, const Vector3d& size) {
  Part p;
  p.shape = ShapeType::kBox;
  p.T_map_part.translation() = centre;
  p.size_m = size;
  return p;
}

// A chair in a Gazebo-like frame: somewhere off the origin, seat 0.5 x 0.45 at 0.45 m, and its
// backrest on the side given (+x, -x, +y or -y as a unit vector).
std::vector<Part> Chair(const Eigen::Vector2d& back_dir) {
  const Vector3d at(2.0, -1.0, 0.3);  // the model's own offset, removed by the normalisation
  const bool along_x = std::abs(back_dir.x()) > 0.5;
  const Vector3d seat = along_x ? Vector3d(0.45, 0.5, 0.05) : Vector3d(0.5, 0.45, 0.05);
  std::vector<Part> parts = {Box(at + Vector3d(0, 0, 0.425), seat)};
  const Vector3d back_size = along_x ? Vector3d(0.04, 0.5, 0.5) : Vector3d(0.5, 0.04, 0.5);
  const Vector3d back_at(back_dir.x() * 0.205, back_dir.y() * 0.205, 0.7);
  parts.push_back(Box(at + back_at, back_size));
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      parts.push_back(Box(at + Vector3d(sx * 0.2, sy * 0.2, 0.2), {0.03, 0.03, 0.4}));
    }
  }
  return parts;
}

Eigen::AlignedBox3d Bounds(const LibraryModel& m) {
  Eigen::AlignedBox3d box;
  for (const Part& p : m.parts) box.extend(PartBounds(p));
  return box;
}

// The mean y of the vertices above 0.6 m (the backrest's).
double BackrestY(const LibraryModel& m) {
  double sum = 0.0;
  int n = 0;
  for (const Part& p : m.parts) {
    for (const Eigen::Vector3f& v : p.mesh->vertices) {
      if (v.z() > 0.6) sum += v.y(), ++n;
    }
  }
  return n > 0 ? sum / n : 0.0;
}

TEST(ModelLibrary, ChairsAreTurnedToHaveTheirBackAtMinusY) {
  const Eigen::Vector2d dirs[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  for (const Eigen::Vector2d& d : dirs) {
    SCOPED_TRACE("back at " + std::to_string(d.x()) + "," + std::to_string(d.y()));
    LibraryModel m;
    const Status s = MakeLibraryModel("test_chair", ToId(SemanticClass::kChair), Chair(d),
                                      LibraryModelOptions(), &m);
    ASSERT_TRUE(s.ok()) << s.message();
    EXPECT_LT(BackrestY(m), -0.15);
    // Seat 0.5 wide (x), 0.45 deep (y), in the furniture frame.
    EXPECT_NEAR(m.size_m.x(), 0.5, 1e-5);
    EXPECT_NEAR(m.size_m.y(), 0.45, 1e-5);
    EXPECT_NEAR(m.size_m.z(), 0.95, 1e-5);
    const Eigen::AlignedBox3d box = Bounds(m);
    EXPECT_NEAR(box.min().z(), 0.0, 1e-6);
    EXPECT_NEAR(box.center().x(), 0.0, 1e-6);
    EXPECT_NEAR(box.center().y(), 0.0, 1e-6);
    EXPECT_EQ(m.parts.size(), 6u);
    EXPECT_EQ(m.triangles, 72u);  // six boxes, welded
    EXPECT_EQ(m.source_triangles, 72u);
    EXPECT_DOUBLE_EQ(m.min_scale, 0.85);
    EXPECT_DOUBLE_EQ(m.max_scale, 1.15);
  }
}

TEST(ModelLibrary, OtherClassesPutTheLongerSideAlongX) {
  LibraryModel m;
  const std::vector<Part> cabinet = {Box({0, 0, 0.4}, {0.45, 1.2, 0.8})};
  ASSERT_TRUE(MakeLibraryModel("c", ToId(SemanticClass::kCabinet), cabinet,
                               LibraryModelOptions(), &m)
                  .ok());
  EXPECT_NEAR(m.size_m.x(), 1.2, 1e-5);
  EXPECT_NEAR(m.size_m.y(), 0.45, 1e-5);
  EXPECT_NEAR(std::abs(m.heading_rad), 0.5 * M_PI, 1e-12);
}

TEST(ModelLibrary, ScaleRangeKeepsTheHeightPlausible) {
  LibraryModel tall, tiny, normal;
  const LibraryModelOptions options;
  ASSERT_TRUE(MakeLibraryModel("tall", ToId(SemanticClass::kCabinet),
                               {Box({0, 0, 1.5}, {1, 0.5, 3.0})}, options, &tall)
                  .ok());
  EXPECT_NEAR(tall.min_scale, 0.8, 1e-6);  // 2.4 m / 3 m: brought into range, no spread left
  EXPECT_NEAR(tall.max_scale, 0.8, 1e-6);
  ASSERT_TRUE(MakeLibraryModel("tiny", ToId(SemanticClass::kChair),
                               {Box({0, 0, 0.1}, {0.1, 0.1, 0.2})}, options, &tiny)
                  .ok());
  EXPECT_NEAR(tiny.min_scale, 2.0, 1e-6);  // 0.4 m / 0.2 m
  EXPECT_NEAR(tiny.max_scale, 2.0, 1e-6);
  ASSERT_TRUE(MakeLibraryModel("normal", ToId(SemanticClass::kTable),
                               {Box({0, 0, 0.5}, {1.2, 0.8, 1.0})}, options, &normal)
                  .ok());
  EXPECT_NEAR(normal.min_scale, 0.85, 1e-6);
  EXPECT_NEAR(normal.max_scale, 1.1, 1e-6);  // 1.1 m is the highest table
}

TEST(ModelLibrary, DecimatesToTheCap) {
  // 40 x 40 cells of 1 cm: 3200 triangles in a 0.4 m square lying at 0.7 m, on four legs.
  auto grid = std::make_shared<TriangleMesh>();
  for (int i = 0; i <= 40; ++i) {
    for (int j = 0; j <= 40; ++j) grid->vertices.emplace_back(0.01f * i, 0.01f * j, 0.7f);
  }
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 40; ++j) {
      const int a = i * 41 + j;
      grid->triangles.emplace_back(a, a + 41, a + 42);
      grid->triangles.emplace_back(a, a + 42, a + 1);
    }
  }
  Part top;
  top.shape = ShapeType::kMesh;
  top.mesh = grid;
  std::vector<Part> parts = {top};
  for (double x : {0.02, 0.38}) {
    for (double y : {0.02, 0.38}) parts.push_back(Box({x, y, 0.35}, {0.03, 0.03, 0.7}));
  }
  LibraryModelOptions options;
  options.max_triangles = 500;
  LibraryModel m;
  const Status s = MakeLibraryModel("side_table", ToId(SemanticClass::kTable), parts, options, &m);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(m.source_triangles, 3200u + 48u);
  EXPECT_LE(m.triangles, 500u);
  EXPECT_GT(m.triangles, 50u);
  EXPECT_NEAR(m.size_m.z(), 0.7, 0.03);
  EXPECT_NEAR(m.size_m.x(), 0.41, 0.05);
}

TEST(ModelLibrary, RejectsWhatIsNoFurniture) {
  LibraryModel m;
  m.name = "untouched";
  const std::vector<Part> box = {Box({0, 0, 0.5}, {1, 1, 1})};
  Status s = MakeLibraryModel("w", ToId(SemanticClass::kWall), box, LibraryModelOptions(), &m);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("w: class wall"), std::string::npos) << s.message();
  s = MakeLibraryModel("none", ToId(SemanticClass::kChair), {}, LibraryModelOptions(), &m);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("none"), std::string::npos);
  s = MakeLibraryModel("flat", ToId(SemanticClass::kTable), {Box({0, 0, 0}, {1, 1, 0.001})},
                       LibraryModelOptions(), &m);
  EXPECT_FALSE(s.ok());
  LibraryModelOptions bad;
  bad.decimation_cell_m = 0.0;
  s = MakeLibraryModel("c", ToId(SemanticClass::kChair), box, bad, &m);
  EXPECT_NE(s.message().find("decimation_cell_m"), std::string::npos) << s.message();
  EXPECT_EQ(m.name, "untouched");
}

TEST(ModelLibrary, ModelsOfAClassKeepLibraryOrder) {
  ModelLibrary lib;
  for (const char* name : {"a", "b", "c"}) {
    LibraryModel m;
    m.name = name;
    m.class_id = ToId(name[0] == 'b' ? SemanticClass::kTable : SemanticClass::kChair);
    lib.models.push_back(m);
  }
  const auto chairs = LibraryModelsOfClass(lib, ToId(SemanticClass::kChair));
  ASSERT_EQ(chairs.size(), 2u);
  EXPECT_EQ(chairs[0]->name, "a");
  EXPECT_EQ(chairs[1]->name, "c");
  EXPECT_TRUE(LibraryModelsOfClass(lib, ToId(SemanticClass::kSofa)).empty());
  EXPECT_TRUE(IsFurnitureClass(ToId(SemanticClass::kBed)));
  EXPECT_TRUE(IsFurnitureClass(ToId(SemanticClass::kOtherFurniture)));
  EXPECT_FALSE(IsFurnitureClass(ToId(SemanticClass::kDoor)));
  EXPECT_FALSE(IsFurnitureClass(ToId(SemanticClass::kUnlabeled)));
}

}  // namespace
}  // namespace asu::sim
