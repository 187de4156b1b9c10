// The AWS RoboMaker bookstore (../shared/worlds/aws_bookstore), read from the shared folder and
// skipped when it is absent. Loaded once for all tests (sdformat needs seconds for 139 includes).
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "asu_core/timing.h"
#include "asu_sim/world_loader.h"

namespace asu::sim {
namespace {

const char kWorldPath[] = ASU_SHARED_DIR "/worlds/aws_bookstore/worlds/bookstore.world";

struct Loaded {
  Status status = Status::Ok();
  Scene scene;
  WorldLoadReport report;
  double load_ms = 0.0;
};

class BookstoreTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!std::filesystem::exists(kWorldPath)) return;
    loaded_ = std::make_unique<Loaded>();
    ClassMap map;
    loaded_->status = ClassMap::Load(ASU_SIM_CONFIG_DIR "/class_map.yaml", &map);
    if (!loaded_->status.ok()) return;
    const Stopwatch watch;
    loaded_->status =
        LoadGazeboWorld(kWorldPath, map, WorldLoadOptions(), &loaded_->scene, &loaded_->report);
    loaded_->load_ms = watch.elapsedMs();
    PrintSummary(*loaded_);
  }
  static void TearDownTestSuite() { loaded_.reset(); }

  void SetUp() override {
    if (!loaded_) GTEST_SKIP() << "bookstore world not found at " << kWorldPath;
    ASSERT_TRUE(loaded_->status.ok()) << loaded_->status.message();
  }

  static void PrintSummary(const Loaded& l) {
    std::map<std::string, int> classes;
    for (const SceneObject& o : l.scene.objects) ++classes[ClassName(o.class_id)];
    std::cout << "bookstore: " << l.report.models_loaded << " models, " << l.report.parts_loaded
              << " parts, " << l.report.triangles << " mesh triangles, " << l.report.mesh_files_read
              << " mesh files, loaded in " << l.load_ms << " ms\n  classes:";
    for (const auto& [name, n] : classes) std::cout << " " << name << "=" << n;
    std::cout << "\n  wall height " << l.scene.wall_height_m << " m, floor "
              << l.scene.floor_area_m2 << " m2 (free " << l.report.free_floor_area_m2
              << "), start (" << l.scene.start_pose.x_m << ", " << l.scene.start_pose.y_m << ")\n";
    for (const std::string& s : l.report.skipped) std::cout << "  skipped: " << s << "\n";
    for (const std::string& s : l.report.fallbacks) std::cout << "  fallback: " << s << "\n";
    for (const std::string& s : l.report.warnings) std::cout << "  warning: " << s << "\n";
  }

  static const SceneObject* Find(const std::string& name) {
    for (const SceneObject& o : loaded_->scene.objects) {
      if (o.name == name) return &o;
    }
    return nullptr;
  }

  static Eigen::AlignedBox3d Bounds(const SceneObject& o) {
    Eigen::AlignedBox3d box;
    for (const Part& p : o.parts) box.extend(PartBounds(p));
    return box;
  }

  static std::unique_ptr<Loaded> loaded_;
};

std::unique_ptr<Loaded> BookstoreTest::loaded_;

// 139 models in the file; one book sits 343 km up (an artefact of the original file) and is
// skipped; every other model loads, one object each, with a class.
TEST_F(BookstoreTest, LoadsEveryModelButTheStrayBook) {
  const WorldLoadReport& r = loaded_->report;
  EXPECT_EQ(r.models_loaded, 138);
  EXPECT_EQ(loaded_->scene.objects.size(), 138u);
  ASSERT_EQ(r.skipped.size(), 1u);
  EXPECT_NE(r.skipped[0].find("BookE_01_009"), std::string::npos) << r.skipped[0];
  EXPECT_GE(r.parts_loaded, r.models_loaded);
  EXPECT_GT(r.triangles, 50000u);
  EXPECT_EQ(loaded_->scene.name, "default");
  EXPECT_EQ(loaded_->scene.source, kWorldPath);
}

TEST_F(BookstoreTest, BookshelfAVisualFallsBackToItsCollisionMesh) {
  const std::vector<std::string>& fallbacks = loaded_->report.fallbacks;
  ASSERT_EQ(fallbacks.size(), 4u);  // four BookshelfA instances
  for (const std::string& f : fallbacks) {
    EXPECT_NE(f.find("BookshelfA_01"), std::string::npos) << f;
    EXPECT_NE(f.find("aws_BookshelfA_01_visual.DAE"), std::string::npos) << f;
    EXPECT_NE(f.find("aws_BookshelfA_01_collision.DAE"), std::string::npos) << f;
  }
  const SceneObject* shelf = Find("BookshelfA_01_001");
  ASSERT_NE(shelf, nullptr);
  EXPECT_GT(Bounds(*shelf).sizes().z(), 2.0);
}

TEST_F(BookstoreTest, ClassesComeFromModelNames) {
  std::map<ClassId, int> count;
  for (const SceneObject& o : loaded_->scene.objects) ++count[o.class_id];
  EXPECT_EQ(count[ToId(SemanticClass::kChair)], 16);
  EXPECT_EQ(count[ToId(SemanticClass::kBookshelf)], 16);
  EXPECT_EQ(count[ToId(SemanticClass::kDesk)], 8);  // 5 DeskA, 2 DeskB, 1 InfoDesk
  EXPECT_EQ(count[ToId(SemanticClass::kFloor)], 1);
  EXPECT_EQ(count[ToId(SemanticClass::kDoor)], 1);
  EXPECT_EQ(count[ToId(SemanticClass::kWall)], 3);  // shop wall, window front, column
  EXPECT_EQ(Find("ChairB_01_001")->class_id, ToId(SemanticClass::kChair));
  EXPECT_EQ(Find("TabletB_01_001")->class_id, ToId(SemanticClass::kOtherFurniture));
}

// BookshelfB's visual: node matrix scale 2.654299, unit 1 cm, raw vertices x +-50.2536,
// y +-6.27029, z 0..80.7753: 2.668 x 0.333 x 2.144 m, standing on its base. Placed at
// z = -0.0089 with yaw -0.032 rad (world file), it spans z -0.009..2.135 in the map.
// Read on its side (Assimp's Y-up default) it would be 0.33 m tall.
TEST_F(BookstoreTest, MeshesStandUprightInMetres) {
  const SceneObject* shelf = Find("BookshelfB_01_001");
  ASSERT_NE(shelf, nullptr);
  const Eigen::AlignedBox3d b = Bounds(*shelf);
  EXPECT_NEAR(b.min().z(), -0.009, 0.01);
  EXPECT_NEAR(b.max().z(), 2.135, 0.01);
  EXPECT_NEAR(b.sizes().x(), 2.677, 0.02);
  EXPECT_NEAR(b.sizes().y(), 0.333 + 2.668 * 0.032, 0.02);

  // ChairB: raw height 0.7458 m, placed at z = 0.022.
  const SceneObject* chair = Find("ChairB_01_001");
  ASSERT_NE(chair, nullptr);
  const Eigen::AlignedBox3d c = Bounds(*chair);
  EXPECT_NEAR(c.min().z(), 0.022, 0.01);
  EXPECT_NEAR(c.max().z(), 0.768, 0.01);

  // Every bookshelf, chair and desk stands on the floor with its authored height (read on its
  // side, a model would reach half its depth below its base and be as tall as it is deep).
  for (const SceneObject& o : loaded_->scene.objects) {
    const ClassId id = o.class_id;
    if (id != ToId(SemanticClass::kBookshelf) && id != ToId(SemanticClass::kChair) &&
        id != ToId(SemanticClass::kDesk)) {
      continue;
    }
    const Eigen::AlignedBox3d box = Bounds(o);
    EXPECT_GT(box.min().z(), -0.2) << o.name;
    EXPECT_LT(box.min().z(), 0.1) << o.name;
    EXPECT_GT(box.sizes().z(), 0.7) << o.name;
  }
}

TEST_F(BookstoreTest, EverythingIsAboveTheFloorAndInsideTheShop) {
  const SceneObject* floor = Find("RetailShopFloor_01_001");
  ASSERT_NE(floor, nullptr);
  EXPECT_NEAR(Bounds(*floor).max().z(), 0.0, 0.01);  // the walkable surface is z = 0
  const Eigen::AlignedBox3d shop = Bounds(*Find("RetailShopWall_01_001"));
  for (const SceneObject& o : loaded_->scene.objects) {
    const Eigen::AlignedBox3d box = Bounds(o);
    EXPECT_GT(box.min().z(), -0.3) << o.name;
    EXPECT_GT(box.max().z(), -0.01) << o.name;
    EXPECT_LT(box.max().z(), 3.5) << o.name;
    EXPECT_TRUE(shop.exteriorDistance(box.center()) < 0.5) << o.name;
  }
}

TEST_F(BookstoreTest, LayoutFieldsDescribeTheShop) {
  const Scene& scene = loaded_->scene;
  EXPECT_NEAR(scene.wall_height_m, 3.44, 0.02);
  // The floor mesh's upward faces cover 197.5 m2 (of a 15.5 x 14.5 m bounding box).
  EXPECT_NEAR(scene.floor_area_m2, 197.5, 2.0);
  EXPECT_GT(loaded_->report.free_floor_area_m2, 100.0);
  EXPECT_LT(loaded_->report.free_floor_area_m2, scene.floor_area_m2);
  EXPECT_TRUE(loaded_->report.start_pose_free);
  EXPECT_TRUE(scene.rooms.empty());
  EXPECT_EQ(scene.skipped, loaded_->report.skipped);
}

}  // namespace
}  // namespace asu::sim
