// Missing and broken inputs: visual meshes that are missing or unreadable fall back to the
// link's collision geometry (and the report says so), unusable geometry is skipped with a
// reason, and bad world files return errors naming the file and line.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>

#include "asu_sim/world_loader.h"

namespace asu::sim {
namespace {

namespace fs = std::filesystem;

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Finds the report line that mentions all the given words.
bool AnyLineHas(const std::vector<std::string>& lines, const std::vector<std::string>& words) {
  for (const std::string& line : lines) {
    bool all = true;
    for (const std::string& w : words) all = all && Contains(line, w);
    if (all) return true;
  }
  return false;
}

const char kAsciiStl[] =
    "solid tri\n"
    " facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n"
    "  endloop\n endfacet\n"
    "endsolid tri\n";

// BrokenShelf: its visual mesh is absent; the collision box at (0, 0, 1) stands in.
// BadLamp: its visual mesh is garbage; the collision STL stands in.
// Ghost: neither its visual nor its collision mesh exists: skipped.
// ground_plane: a plane only. Odd: a polyline visual next to a box.
const char kWorld[] = R"(<?xml version="1.0"?>
<sdf version="1.7">
  <world name="broken_bits">
    <model name="BrokenShelf">
      <pose>5 0 0 0 0 0</pose>
      <link name="link">
        <visual name="visual">
          <geometry><mesh><uri>meshes/missing.dae</uri></mesh></geometry>
          <material><diffuse>0 1 0 1</diffuse></material>
        </visual>
        <collision name="collision">
          <pose>0 0 1 0 0 0</pose>
          <geometry><box><size>0.4 1 2</size></box></geometry>
        </collision>
      </link>
    </model>
    <model name="BadLamp">
      <link name="link">
        <visual name="visual">
          <geometry><mesh><uri>file://meshes/garbage.dae</uri></mesh></geometry>
        </visual>
        <collision name="collision">
          <geometry><mesh><uri>meshes/tri.stl</uri><scale>3 3 3</scale></mesh></geometry>
        </collision>
      </link>
    </model>
    <model name="Ghost">
      <link name="link">
        <visual name="visual"><geometry><mesh><uri>meshes/nothing.obj</uri></mesh></geometry></visual>
        <collision name="collision"><geometry><mesh><uri>meshes/nothing.stl</uri></mesh></geometry></collision>
      </link>
    </model>
    <model name="ground_plane">
      <static>true</static>
      <link name="link">
        <visual name="visual">
          <geometry><plane><normal>0 0 1</normal><size>20 10</size></plane></geometry>
        </visual>
      </link>
    </model>
    <model name="Odd">
      <link name="link">
        <visual name="outline">
          <geometry><polyline><point>0 0</point><point>1 0</point><point>0 1</point>
            <height>1</height></polyline></geometry>
        </visual>
        <visual name="body"><geometry><box><size>1 1 1</size></box></geometry></visual>
      </link>
    </model>
  </world>
</sdf>
)";

class WorldFallbackTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir() + "asu_world_fb_XXXXXX";
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    root_ = pattern;
    write("worlds/bits.world", kWorld);
    write("worlds/meshes/garbage.dae", "<COLLADA this is not a mesh");
    write("worlds/meshes/tri.stl", kAsciiStl);
    map_.setDefault(false, ToId(SemanticClass::kOtherFurniture));
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string write(const std::string& rel, const std::string& text) {
    const fs::path path = fs::path(root_) / rel;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path.string();
  }

  Status load(const std::string& rel, const WorldLoadOptions& options = WorldLoadOptions()) {
    return LoadGazeboWorld(root_ + "/" + rel, map_, options, &scene_, &report_);
  }

  std::string root_;
  ClassMap map_;
  Scene scene_;
  WorldLoadReport report_;
};

TEST_F(WorldFallbackTest, MissingOrUnreadableVisualsUseCollisions) {
  const Status s = load("worlds/bits.world");
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(report_.models_loaded, 3);  // BrokenShelf, BadLamp, Odd
  EXPECT_EQ(scene_.objects[0].name, "BrokenShelf");
  EXPECT_EQ(scene_.objects[1].name, "BadLamp");
  EXPECT_EQ(scene_.objects[2].name, "Odd");
  EXPECT_EQ(scene_.objects[2].instance_id, 3);

  ASSERT_EQ(report_.fallbacks.size(), 2u);
  EXPECT_TRUE(AnyLineHas(report_.fallbacks, {"BrokenShelf/link/visual", "missing.dae", "missing",
                                             "used collision collision (box)"}))
      << report_.fallbacks[0];
  EXPECT_TRUE(AnyLineHas(report_.fallbacks,
                         {"BadLamp/link/visual", "garbage.dae", "unreadable", "tri.stl"}))
      << report_.fallbacks[1];

  // The collision box keeps its own pose and the visual's material colour.
  const SceneObject& shelf = scene_.objects[0];
  ASSERT_EQ(shelf.parts.size(), 1u);
  EXPECT_EQ(shelf.parts[0].shape, ShapeType::kBox);
  EXPECT_LT((shelf.parts[0].T_map_part.translation() - Vector3d(5, 0, 1)).norm(), 1e-9);
  EXPECT_LT((shelf.parts[0].size_m - Vector3d(0.4, 1, 2)).norm(), 1e-9);
  EXPECT_EQ(shelf.parts[0].rgb, (Rgb{{0, 255, 0}}));

  // The STL triangle scaled by 3; no material anywhere: grey.
  const SceneObject& lamp = scene_.objects[1];
  ASSERT_EQ(lamp.parts.size(), 1u);
  ASSERT_EQ(lamp.parts[0].shape, ShapeType::kMesh);
  const Eigen::AlignedBox3d box = PartBounds(lamp.parts[0]);
  EXPECT_LT((box.max() - Vector3d(3, 3, 0)).norm(), 1e-6);
  EXPECT_LT(box.min().norm(), 1e-6);
  EXPECT_EQ(lamp.parts[0].rgb, (Rgb{{128, 128, 128}}));
  EXPECT_EQ(report_.triangles, 1u);

  EXPECT_TRUE(AnyLineHas(
      report_.skipped, {"Ghost/link/visual", "nothing.obj", "no usable collision", "nothing.stl"}));
  EXPECT_TRUE(AnyLineHas(report_.skipped, {"Ghost", "no loadable geometry"}));
  EXPECT_TRUE(AnyLineHas(report_.skipped, {"ground_plane/link/visual", "plane skipped"}));
  EXPECT_TRUE(AnyLineHas(report_.skipped, {"Odd/link/outline", "polyline"}));
  EXPECT_EQ(scene_.objects[2].parts.size(), 1u);
  EXPECT_EQ(scene_.skipped, report_.skipped);
}

TEST_F(WorldFallbackTest, GroundPlaneKeptAsSlabWhenAsked) {
  WorldLoadOptions options;
  options.skip_ground_plane = false;
  ASSERT_TRUE(load("worlds/bits.world", options).ok());
  ASSERT_EQ(report_.models_loaded, 4);
  const SceneObject& ground = scene_.objects[2];
  EXPECT_EQ(ground.name, "ground_plane");
  ASSERT_EQ(ground.parts.size(), 1u);
  const Eigen::AlignedBox3d box = PartBounds(ground.parts[0]);
  EXPECT_NEAR(box.max().z(), 0.0, 1e-9);
  EXPECT_NEAR(box.sizes().x(), 20.0, 1e-9);
  EXPECT_NEAR(box.sizes().y(), 10.0, 1e-9);
}

TEST_F(WorldFallbackTest, FarAwayModelsAreSkipped) {
  write("worlds/far.world", R"(<?xml version="1.0"?>
<sdf version="1.7"><world name="far">
  <model name="near"><link name="l"><visual name="v">
    <geometry><box><size>1 1 1</size></box></geometry></visual></link></model>
  <model name="lost"><pose>0 0 343582.7 0 0 0</pose><link name="l"><visual name="v">
    <geometry><box><size>1 1 1</size></box></geometry></visual></link></model>
</world></sdf>
)");
  ASSERT_TRUE(load("worlds/far.world").ok());
  EXPECT_EQ(report_.models_loaded, 1);
  EXPECT_TRUE(AnyLineHas(report_.skipped, {"lost", "343583", "max_coordinate_m"}));
}

TEST_F(WorldFallbackTest, MissingWorldFileIsAnError) {
  const Status s = load("worlds/nope.world");
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(Contains(s.message(), "nope.world")) << s.message();
  EXPECT_TRUE(Contains(s.message(), "not found")) << s.message();
}

TEST_F(WorldFallbackTest, BrokenXmlNamesFileAndLine) {
  write("worlds/broken.world",
        "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\">\n  <world name=\"w\">\n"
        "    <model name=\"a\"><link name=\"l\">\n  </world>\n</sdf>\n");
  const Status s = load("worlds/broken.world");
  ASSERT_FALSE(s.ok());
  // tinyxml2 names the line of the element left open.
  EXPECT_TRUE(Contains(s.message(), "broken.world:4")) << s.message();
  EXPECT_TRUE(Contains(s.message(), "link")) << s.message();
  write("worlds/text.world", "this is not XML\n");
  const Status t = load("worlds/text.world");
  ASSERT_FALSE(t.ok());
  EXPECT_TRUE(Contains(t.message(), "text.world")) << t.message();
}

TEST_F(WorldFallbackTest, SchemaErrorsNameTheLine) {
  write(
      "worlds/schema.world",
      "<?xml version=\"1.0\"?>\n<sdf version=\"1.7\">\n  <world name=\"w\">\n"
      "    <model name=\"a\">\n      <link name=\"l\"><visual name=\"v\"><geometry>"
      "<box><size>1 1</size></box></geometry></visual></link>\n    </model>\n  </world>\n</sdf>\n");
  const Status s = load("worlds/schema.world");
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(Contains(s.message(), "schema.world:5")) << s.message();
  EXPECT_TRUE(Contains(s.message(), "size")) << s.message();
}

TEST_F(WorldFallbackTest, UnresolvablePoseIsSkippedWithReason) {
  write("worlds/frames.world", R"(<?xml version="1.0"?>
<sdf version="1.7"><world name="frames">
  <model name="lost_visual"><link name="l"><visual name="v">
    <pose relative_to="nowhere">0 0 0 0 0 0</pose><geometry><box><size>1 1 1</size></box></geometry></visual></link></model>
</world></sdf>
)");
  const Status s = load("worlds/frames.world");
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(Contains(s.message(), "no model of world 'frames' could be loaded")) << s.message();
  EXPECT_TRUE(Contains(s.message(), "lost_visual/l/v: pose not resolved")) << s.message();
  EXPECT_TRUE(Contains(s.message(), "nowhere")) << s.message();
  EXPECT_TRUE(AnyLineHas(report_.skipped, {"lost_visual", "no loadable geometry"}));
}

TEST_F(WorldFallbackTest, MissingIncludeNamesTheInclude) {
  write("worlds/inc.world",
        "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\">\n  <world name=\"w\">\n"
        "    <include><uri>model://no_such_model</uri></include>\n  </world>\n</sdf>\n");
  // The include alone is skipped (world_faults_test.cpp); with nothing else the world fails.
  const Status s = load("worlds/inc.world");
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(Contains(s.message(), "inc.world:4")) << s.message();
  EXPECT_TRUE(Contains(s.message(), "include model://no_such_model")) << s.message();
  EXPECT_TRUE(Contains(s.message(), "has no models")) << s.message();
}

TEST_F(WorldFallbackTest, WorldWithoutModelsIsAnError) {
  write("worlds/empty.world",
        "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\">\n  <world name=\"bare\">\n  "
        "</world>\n</sdf>\n");
  const Status s = load("worlds/empty.world");
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(Contains(s.message(), "empty.world")) << s.message();
  EXPECT_TRUE(Contains(s.message(), "no models")) << s.message();
}

TEST_F(WorldFallbackTest, ErrorsLeaveTheSceneAlone) {
  scene_.name = "previous";
  ASSERT_FALSE(load("worlds/nope.world").ok());
  EXPECT_EQ(scene_.name, "previous");
}

}  // namespace
}  // namespace asu::sim
