// Faults that Gazebo loads past, and so must the loader (issue #19): a link with an invalid
// inertia (a zero moment, a missing izz), an <include> whose model is not on the machine, a
// missing mesh or texture file. Each becomes a warning or a skipped entry naming file:line and
// the element, and the rest of the world loads. Only a file that cannot be parsed, or a world
// with nothing loadable, fails. Every world is written by the test; the PAL furniture (when
// ../shared has it) is the real case: five of its 26 models have invalid inertia.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "asu_sim/world_loader.h"

namespace asu::sim {
namespace {

namespace fs = std::filesystem;

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// How many lines mention all the given words.
int LinesWith(const std::vector<std::string>& lines, const std::vector<std::string>& words) {
  int n = 0;
  for (const std::string& line : lines) {
    bool all = true;
    for (const std::string& w : words) all = all && Contains(line, w);
    n += all;
  }
  return n;
}

std::string Join(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += "\n  " + l;
  return out;
}

// A world file: the header takes lines 1-3, so body line i (0-based) is file line i + 4.
std::string World(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<sdf version=\"1.7\">\n  <world name=\"faults\">\n" + body +
         "  </world>\n</sdf>\n";
}

// One static model with one link holding the given extra elements and a box visual.
std::string BoxModel(const std::string& name, const std::string& link_extra = "",
                     const std::string& pose = "0 0 0 0 0 0") {
  return "    <model name=\"" + name + "\"><static>true</static><pose>" + pose +
         "</pose>\n"
         "      <link name=\"link\">\n" +
         link_extra +
         "        <visual name=\"v\"><geometry><box><size>0.5 0.5 1</size></box></geometry>"
         "</visual>\n"
         "      </link>\n"
         "    </model>\n";
}

std::string Inertial(const std::string& mass, const std::string& moments) {
  return "        <inertial><mass>" + mass + "</mass>\n          <inertia>" + moments +
         "</inertia>\n        </inertial>\n";
}

std::string ModelConfig(const std::string& name) {
  return "<?xml version=\"1.0\"?>\n<model><name>" + name +
         "</name><sdf version=\"1.6\">model.sdf</sdf></model>\n";
}

const char kTetraObj[] =
    "mtllib tetra.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nusemtl wood\n"
    "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

class WorldFaultsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir() + "asu_world_faults_XXXXXX";
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    root_ = pattern;
    fs::create_directories(root_ + "/models");
    map_.addRule("*chair*", ToId(SemanticClass::kChair));
    map_.addRule("*table*", ToId(SemanticClass::kTable));
    map_.setDefault(false, ToId(SemanticClass::kOtherFurniture));
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string write(const std::string& rel, const std::string& text) {
    const fs::path path = fs::path(root_) / rel;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path.string();
  }

  Status load(const std::string& rel) {
    scene_ = Scene();
    report_ = WorldLoadReport();
    return LoadGazeboWorld(root_ + "/" + rel, map_, WorldLoadOptions(), &scene_, &report_);
  }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const SceneObject& o : scene_.objects) out.push_back(o.name);
    return out;
  }

  std::string root_;
  ClassMap map_;
  Scene scene_;
  WorldLoadReport report_;
};

// PAL's IKEA chairs: mass 10, ixx = iyy = 0, izz = 0.1 (the triangle inequality fails).
TEST_F(WorldFaultsTest, ZeroInertiaMomentIsAWarning) {
  const std::string path = write(
      "worlds/zero.world",
      World(BoxModel("ikea_chair",
                    Inertial("10", "<ixx>0</ixx><iyy>0</iyy><izz>0.1</izz>"
                                   "<ixy>0</ixy><ixz>0</ixz><iyz>0</iyz>")) +
            BoxModel("side_table", "", "2 0 0 0 0 0")));
  const Status s = load("worlds/zero.world");
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(names(), (std::vector<std::string>{"ikea_chair", "side_table"}));
  EXPECT_EQ(scene_.objects[0].class_id, ToId(SemanticClass::kChair));
  EXPECT_EQ(scene_.objects[0].parts.size(), 1u);
  // The <inertial> is on line 6; one warning, nothing skipped.
  EXPECT_EQ(LinesWith(report_.warnings, {path + ":6: ikea_chair/link: invalid inertia",
                                         "mass 10", "moments 0 0 0.1", "ignored"}),
            1)
      << Join(report_.warnings);
  EXPECT_EQ(LinesWith(report_.warnings, {"inertia"}), 1) << Join(report_.warnings);
  EXPECT_TRUE(report_.skipped.empty()) << Join(report_.skipped);
}

// sdformat fills the missing izz with its default 1, which small ixx and iyy cannot balance.
TEST_F(WorldFaultsTest, MissingIzzIsAWarningThatNamesIt) {
  const std::string path =
      write("worlds/noizz.world",
            World(BoxModel("crate", "", "-2 0 0 0 0 0") +
                  BoxModel("stool", Inertial("1", "<ixx>0.01</ixx><iyy>0.01</iyy>"
                                                  "<ixy>0</ixy><ixz>0</ixz><iyz>0</iyz>"))));
  const Status s = load("worlds/noizz.world");
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(names(), (std::vector<std::string>{"crate", "stool"}));
  EXPECT_EQ(LinesWith(report_.warnings, {path + ":11: stool/link: invalid inertia",
                                         "moments 0.01 0.01 1", "not given: izz"}),
            1)
      << Join(report_.warnings);
  EXPECT_TRUE(report_.skipped.empty()) << Join(report_.skipped);
}

// An included model's fault is named in the model's own file.
TEST_F(WorldFaultsTest, InertiaFaultOfAnIncludedModelNamesItsFile) {
  const std::string sdf = write(
      "models/heavy_table/model.sdf",
      "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\">\n"
      "  <model name=\"heavy_table\"><static>true</static>\n      <link name=\"top\">\n" +
          Inertial("-5", "<ixx>1</ixx><iyy>1</iyy><izz>1</izz>") +
          "        <visual name=\"v\"><geometry><box><size>1 1 0.1</size></box></geometry>"
          "</visual>\n      </link>\n  </model>\n</sdf>\n");
  write("models/heavy_table/model.config", ModelConfig("heavy_table"));
  write("worlds/inc.world",
        World("    <include><uri>model://heavy_table</uri><name>t1</name></include>\n"
              "    <include><uri>model://heavy_table</uri><name>t2</name>"
              "<pose>3 0 0 0 0 0</pose></include>\n"));
  const Status s = load("worlds/inc.world");
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(names(), (std::vector<std::string>{"t1", "t2"}));
  EXPECT_EQ(scene_.objects[1].class_id, ToId(SemanticClass::kTable));  // by its URI name
  EXPECT_EQ(LinesWith(report_.warnings, {sdf + ":5: t1/top: invalid inertia", "mass -5"}), 1)
      << Join(report_.warnings);
  EXPECT_EQ(LinesWith(report_.warnings, {sdf + ":5: t2/top: invalid inertia"}), 1);
}

// Gazebo loads the rest of a world whose include names a model it cannot find; the skipped
// entry names the include's line and the folders searched. A nested include works the same.
TEST_F(WorldFaultsTest, IncludeOfAModelNotOnTheMachineIsSkipped) {
  const std::string path = write(
      "worlds/absent.world",
      World("    <include><uri>model://fancy_armchair</uri><name>guest_chair</name></include>\n" +
            BoxModel("table_1") +
            "    <model name=\"shelf_unit\"><pose>3 0 0 0 0 0</pose>\n"
            "      <include><uri>model://shelf_books</uri></include>\n"
            "      <link name=\"frame\"><visual name=\"v\"><geometry><box><size>1 0.3 2</size>"
            "</box></geometry></visual></link>\n"
            "    </model>\n"));
  const Status s = load("worlds/absent.world");
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(names(), (std::vector<std::string>{"table_1", "shelf_unit"}));
  EXPECT_EQ(scene_.objects[1].parts.size(), 1u);
  const std::string models = fs::path(root_ + "/models").lexically_normal().string();
  EXPECT_EQ(LinesWith(report_.skipped, {"include model://fancy_armchair (" + path + ":4)",
                                        "not found in " + models}),
            1)
      << Join(report_.skipped);
  EXPECT_EQ(LinesWith(report_.skipped, {"include model://shelf_books (" + path + ":11)"}), 1)
      << Join(report_.skipped);
  EXPECT_EQ(report_.skipped.size(), 2u) << Join(report_.skipped);
  EXPECT_EQ(scene_.skipped, report_.skipped);
}

// A model folder without model.config is "not on the machine" as well.
TEST_F(WorldFaultsTest, IncludeOfAFolderWithoutModelConfigIsSkipped) {
  write("models/half_copied/model.sdf", "<sdf version=\"1.6\"></sdf>\n");
  write("worlds/half.world",
        World("    <include><uri>model://half_copied</uri></include>\n" + BoxModel("box")));
  const Status s = load("worlds/half.world");
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(names(), (std::vector<std::string>{"box"}));
  EXPECT_EQ(LinesWith(report_.skipped,
                      {"include model://half_copied (", "half.world:4)", "model.config"}),
            1)
      << Join(report_.skipped);
}

// A missing visual mesh: the collision geometry stands in; with no collision either, the part is
// skipped and the model keeps its other visuals.
TEST_F(WorldFaultsTest, MissingMeshFileFallsBackOrSkipsThePart) {
  write("worlds/mesh.world",
        World("    <model name=\"wardrobe\"><static>true</static><link name=\"l\">\n"
              "      <visual name=\"body\"><geometry><mesh><uri>model://wardrobe/meshes/w.dae"
              "</uri></mesh></geometry></visual>\n"
              "      <collision name=\"c\"><geometry><box><size>1 0.6 2</size></box></geometry>"
              "</collision>\n"
              "    </link></model>\n"
              "    <model name=\"lamp\"><static>true</static><pose>2 0 0 0 0 0</pose>"
              "<link name=\"l\">\n"
              "      <visual name=\"shade\"><geometry><mesh><uri>meshes/shade.stl</uri></mesh>"
              "</geometry></visual>\n"
              "      <visual name=\"pole\"><geometry><cylinder><radius>0.02</radius>"
              "<length>1.5</length></cylinder></geometry></visual>\n"
              "    </link></model>\n"));
  const Status s = load("worlds/mesh.world");
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(names(), (std::vector<std::string>{"wardrobe", "lamp"}));
  EXPECT_EQ(scene_.objects[0].parts.size(), 1u);
  EXPECT_EQ(scene_.objects[0].parts[0].shape, ShapeType::kBox);
  EXPECT_EQ(scene_.objects[1].parts.size(), 1u);
  EXPECT_EQ(scene_.objects[1].parts[0].shape, ShapeType::kCylinder);
  EXPECT_EQ(LinesWith(report_.fallbacks,
                      {"wardrobe/l/body", "model://wardrobe/meshes/w.dae missing", "(box)"}),
            1)
      << Join(report_.fallbacks);
  EXPECT_EQ(LinesWith(report_.skipped,
                      {"lamp/l/shade", "meshes/shade.stl missing", "no usable collision"}),
            1)
      << Join(report_.skipped);
}

// Textures are never read, so a missing one is only a warning: one line per mesh file (however
// many instances use it) naming the texture, and one per visual for an SDF <pbr> map.
TEST_F(WorldFaultsTest, MissingTexturesAreWarnings) {
  write("models/tetra/model.config", ModelConfig("tetra"));
  write("models/tetra/model.sdf",
        "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\"><model name=\"tetra\"><static>true</static>"
        "<link name=\"l\"><visual name=\"v\"><geometry><mesh><uri>model://tetra/meshes/tetra.obj"
        "</uri></mesh></geometry></visual></link></model></sdf>\n");
  const std::string mesh = write("models/tetra/meshes/tetra.obj", kTetraObj);
  write("models/tetra/meshes/tetra.mtl",
        "newmtl wood\nKd 0.6 0.4 0.2\nmap_Kd ../materials/textures/wood.png\n"
        "map_Bump ../materials/textures/here.png\n");
  write("models/tetra/materials/textures/here.png", "not really a png");
  write("worlds/tex.world",
        World("    <include><uri>model://tetra</uri><name>a</name></include>\n"
              "    <include><uri>model://tetra</uri><name>b</name><pose>2 0 0 0 0 0</pose>"
              "</include>\n"
              "    <model name=\"poster\"><static>true</static><pose>0 3 1 0 0 0</pose>"
              "<link name=\"l\">\n"
              "      <visual name=\"v\"><geometry><box><size>0.6 0.01 0.8</size></box></geometry>\n"
              "        <material><diffuse>0.9 0.9 0.9 1</diffuse><pbr><metal>"
              "<albedo_map>materials/textures/poster.png</albedo_map></metal></pbr></material>\n"
              "      </visual>\n"
              "    </link></model>\n"));
  const Status s = load("worlds/tex.world");
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(names(), (std::vector<std::string>{"a", "b", "poster"}));
  EXPECT_EQ(scene_.objects[0].parts.size(), 1u);
  EXPECT_EQ(scene_.objects[0].parts[0].mesh->triangles.size(), 4u);
  EXPECT_EQ(scene_.objects[2].parts[0].rgb, (Rgb{{230, 230, 230}}));
  EXPECT_EQ(LinesWith(report_.warnings, {"mesh " + fs::path(mesh).lexically_normal().string(),
                                         "texture file missing: ../materials/textures/wood.png"}),
            1)
      << Join(report_.warnings);
  EXPECT_EQ(LinesWith(report_.warnings, {"here.png"}), 0) << Join(report_.warnings);
  EXPECT_EQ(LinesWith(report_.warnings,
                      {"poster/l/v: texture materials/textures/poster.png missing"}),
            1)
      << Join(report_.warnings);
  EXPECT_TRUE(report_.skipped.empty()) << Join(report_.skipped);
}

// A duplicate model name: sdformat keeps the first; the report says why the second is gone.
TEST_F(WorldFaultsTest, DuplicateModelNameIsAWarning) {
  write("worlds/dup.world", World(BoxModel("crate") + BoxModel("crate", "", "2 0 0 0 0 0")));
  const Status s = load("worlds/dup.world");
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(names(), (std::vector<std::string>{"crate"}));
  EXPECT_EQ(LinesWith(report_.warnings, {"model with name[crate] already exists"}), 1)
      << Join(report_.warnings);
}

// Still fatal: a file that is not XML, whether the world or an included model's file.
TEST_F(WorldFaultsTest, UnparsableFilesStillFailNamingFileAndLine) {
  write("worlds/broken.world", World(BoxModel("a") + "    <model name=\"b\"><link name=\"l\">\n"));
  Status s = load("worlds/broken.world");
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(Contains(s.message(), "broken.world:")) << s.message();
  EXPECT_TRUE(Contains(s.message(), "XML_ERROR")) << s.message();

  write("models/cracked/model.config", ModelConfig("cracked"));
  write("models/cracked/model.sdf",
        "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\">\n<model name=\"c\">\n<link name=\"l\">\n"
        "</model>\n</sdf>\n");
  write("worlds/cracked.world",
        World(BoxModel("a") + "    <include><uri>model://cracked</uri></include>\n"));
  s = load("worlds/cracked.world");
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(Contains(s.message(), "cracked.world:9")) << s.message();
  EXPECT_TRUE(Contains(s.message(), "cracked/model.sdf")) << s.message();
  EXPECT_TRUE(Contains(s.message(), "Line number=4")) << s.message();
}

// Nothing loadable: the only model is an include that is not on the machine, or the only model
// has nothing but a missing mesh.
TEST_F(WorldFaultsTest, WorldWithNothingLoadableFails) {
  write("worlds/only_absent.world",
        World("    <include><uri>model://not_here</uri></include>\n"));
  Status s = load("worlds/only_absent.world");
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(Contains(s.message(), "has no models")) << s.message();
  EXPECT_TRUE(Contains(s.message(), "include model://not_here")) << s.message();
  EXPECT_TRUE(Contains(s.message(), "only_absent.world:4")) << s.message();
  EXPECT_EQ(LinesWith(report_.skipped, {"include model://not_here"}), 1);

  write("worlds/only_ghost.world",
        World("    <model name=\"ghost\"><link name=\"l\"><visual name=\"v\"><geometry><mesh>"
              "<uri>meshes/none.dae</uri></mesh></geometry></visual></link></model>\n"));
  s = load("worlds/only_ghost.world");
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(Contains(s.message(), "no model of world 'faults' could be loaded")) << s.message();
  EXPECT_TRUE(Contains(s.message(), "none.dae missing")) << s.message();
}

// The real case: the 26 PAL furniture models, each included once. Five (the IKEA chairs) have
// ixx = iyy = 0; sdformat rejected the whole world for them. Every model loads, and the shipped
// class map gives each the class its SOURCE.md lists.
TEST(PalFurnitureWorldTest, LoadsAllModelsWithTheirClasses) {
  const std::string pal = ASU_SHARED_DIR "/models/pal_furniture";
  if (!fs::exists(pal + "/SOURCE.md")) GTEST_SKIP() << "no PAL furniture at " << pal;
  const std::map<std::string, SemanticClass> expected = {
      {"arm_chair", SemanticClass::kSofa},
      {"goetz_sofa", SemanticClass::kSofa},
      {"sofa", SemanticClass::kSofa},
      {"dining_chair", SemanticClass::kChair},
      {"kitchen_chair", SemanticClass::kChair},
      {"ikea_ektorp_chair", SemanticClass::kChair},
      {"ikea_folke_chair", SemanticClass::kChair},
      {"ikea_harry_chair", SemanticClass::kChair},
      {"ikea_stefan_chair", SemanticClass::kChair},
      {"ikea_urban_chair", SemanticClass::kChair},
      {"bench", SemanticClass::kChair},
      {"kitchen_table", SemanticClass::kTable},
      {"macrolink_small_table", SemanticClass::kTable},
      {"macrolink_table", SemanticClass::kTable},
      {"reemc_table", SemanticClass::kTable},
      {"reviews_table", SemanticClass::kTable},
      {"table_0m8", SemanticClass::kTable},
      {"table_1m", SemanticClass::kTable},
      {"closet", SemanticClass::kCabinet},
      {"wardrobe", SemanticClass::kCabinet},
      {"sideboard", SemanticClass::kCabinet},
      {"reemc_cabinet", SemanticClass::kCabinet},
      {"reemc_bookshelf", SemanticClass::kBookshelf},
      {"floor_lamp", SemanticClass::kLamp},
      {"lamp", SemanticClass::kLamp},
      {"tv", SemanticClass::kTelevision},
  };
  std::string pattern = ::testing::TempDir() + "asu_pal_XXXXXX";
  ASSERT_NE(mkdtemp(pattern.data()), nullptr);
  const std::string world = pattern + "/pal.world";
  {
    std::ofstream out(world);
    out << "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\">\n<world name=\"pal\">\n";
    int i = 0;
    for (const auto& [name, cls] : expected) {
      // Instance names that say nothing, so the class comes from the model:// URI name.
      out << "<include><uri>model://" << name << "</uri><name>item_" << i << "</name><pose>"
          << 3 * (i % 6) << " " << 3 * (i / 6) << " 0 0 0 0</pose></include>\n";
      ++i;
    }
    out << "</world>\n</sdf>\n";
  }
  ClassMap map;
  ASSERT_TRUE(ClassMap::Load(ASU_SIM_CONFIG_DIR "/class_map.yaml", &map).ok());
  WorldLoadOptions options;
  options.model_paths = {pal};
  Scene scene;
  WorldLoadReport report;
  const Status s = LoadGazeboWorld(world, map, options, &scene, &report);
  fs::remove_all(pattern);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(scene.objects.size(), expected.size()) << Join(report.skipped);
  EXPECT_TRUE(report.skipped.empty()) << Join(report.skipped);
  int i = 0;
  for (const auto& [name, cls] : expected) {
    EXPECT_EQ(scene.objects[i].name, "item_" + std::to_string(i));
    EXPECT_STREQ(ClassName(scene.objects[i].class_id), ClassName(ToId(cls))) << name;
    EXPECT_FALSE(scene.objects[i].parts.empty()) << name;
    ++i;
  }
  EXPECT_EQ(LinesWith(report.warnings, {"invalid inertia", "moments 0 0 0.1"}), 5)
      << Join(report.warnings);
  for (const char* chair : {"ektorp", "folke", "harry", "stefan", "urban"}) {
    EXPECT_EQ(LinesWith(report.warnings, {"ikea_" + std::string(chair) + "_chair/model.sdf:5: ",
                                          "/link: invalid inertia"}),
              1)
        << chair << Join(report.warnings);
  }
}

}  // namespace
}  // namespace asu::sim
