// The model library loader on the PAL furniture models (../shared/models/pal_furniture, skipped
// with a message when absent) and on small model folders written by the tests.
#include "asu_sim/model_library_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>

#include "asu_core/timing.h"
#include "asu_sim/house_generator.h"
#include "asu_sim/navigability.h"
#include "asu_sim/scene_io.h"

namespace asu::sim {
namespace {

namespace fs = std::filesystem;

const char kPalDir[] = ASU_SHARED_DIR "/models/pal_furniture";

// The table of ../shared/models/pal_furniture/SOURCE.md (bench as a chair).
const std::map<std::string, SemanticClass>& PalClasses() {
  static const std::map<std::string, SemanticClass> m = {
      {"arm_chair", SemanticClass::kSofa},           {"goetz_sofa", SemanticClass::kSofa},
      {"sofa", SemanticClass::kSofa},                {"dining_chair", SemanticClass::kChair},
      {"kitchen_chair", SemanticClass::kChair},      {"ikea_ektorp_chair", SemanticClass::kChair},
      {"ikea_folke_chair", SemanticClass::kChair},   {"ikea_harry_chair", SemanticClass::kChair},
      {"ikea_stefan_chair", SemanticClass::kChair},  {"ikea_urban_chair", SemanticClass::kChair},
      {"bench", SemanticClass::kChair},              {"kitchen_table", SemanticClass::kTable},
      {"macrolink_small_table", SemanticClass::kTable}, {"macrolink_table", SemanticClass::kTable},
      {"reemc_table", SemanticClass::kTable},        {"reviews_table", SemanticClass::kTable},
      {"table_0m8", SemanticClass::kTable},          {"table_1m", SemanticClass::kTable},
      {"closet", SemanticClass::kCabinet},           {"wardrobe", SemanticClass::kCabinet},
      {"sideboard", SemanticClass::kCabinet},        {"reemc_cabinet", SemanticClass::kCabinet},
      {"reemc_bookshelf", SemanticClass::kBookshelf}, {"floor_lamp", SemanticClass::kLamp},
      {"lamp", SemanticClass::kLamp},                {"tv", SemanticClass::kTelevision},
  };
  return m;
}

struct Loaded {
  Status status = Status::Ok();
  ModelLibrary library;
  std::vector<std::string> warnings;
};

class PalLibraryTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!fs::exists(kPalDir)) return;
    loaded_ = std::make_unique<Loaded>();
    const Stopwatch watch;
    loaded_->status =
        LoadModelLibrary(kPalDir, ModelLibraryOptions(), &loaded_->library, &loaded_->warnings);
    std::cout << "pal_furniture: " << loaded_->library.models.size() << " models in "
              << watch.elapsedMs() << " ms\n";
    for (const LibraryModel& m : loaded_->library.models) {
      std::cout << "  " << m.name << " -> " << ClassName(m.class_id) << ": " << m.parts.size()
                << " parts, " << m.source_triangles << " -> " << m.triangles
                << " triangles, size " << m.size_m.transpose() << " m, scale [" << m.min_scale
                << ", " << m.max_scale << "], turned " << m.heading_rad << " rad\n";
    }
    for (const std::string& w : loaded_->warnings) std::cout << "  warning: " << w << "\n";
  }
  static void TearDownTestSuite() { loaded_.reset(); }

  void SetUp() override {
    if (!loaded_) GTEST_SKIP() << "PAL furniture models not found at " << kPalDir;
    ASSERT_TRUE(loaded_->status.ok()) << loaded_->status.message();
  }

  static std::unique_ptr<Loaded> loaded_;
};

std::unique_ptr<Loaded> PalLibraryTest::loaded_;

TEST_F(PalLibraryTest, LoadsAll26ModelsWithTheirClasses) {
  const ModelLibrary& lib = loaded_->library;
  ASSERT_EQ(lib.models.size(), 26u);
  for (const LibraryModel& m : lib.models) {
    SCOPED_TRACE(m.name);
    ASSERT_EQ(PalClasses().count(m.name), 1u);
    EXPECT_EQ(m.class_id, ToId(PalClasses().at(m.name)));
  }
}

TEST_F(PalLibraryTest, ModelsAreInTheFurnitureFrameAndWithinTheirCaps) {
  const LibraryModelOptions caps;
  for (const LibraryModel& m : loaded_->library.models) {
    SCOPED_TRACE(m.name);
    EXPECT_LE(m.triangles, caps.max_triangles);
    EXPECT_GT(m.triangles, 0u);
    EXPECT_LE(m.triangles, m.source_triangles);
    Eigen::AlignedBox3d box;
    std::size_t triangles = 0;
    for (const Part& p : m.parts) {
      ASSERT_EQ(p.shape, ShapeType::kMesh);
      ASSERT_TRUE(p.mesh);
      EXPECT_TRUE(p.T_map_part.matrix().isIdentity());
      triangles += p.mesh->triangles.size();
      box.extend(PartBounds(p));
    }
    EXPECT_EQ(triangles, m.triangles);
    EXPECT_NEAR(box.min().z(), 0.0, 1e-5);
    EXPECT_NEAR(box.center().x(), 0.0, 1e-5);
    EXPECT_NEAR(box.center().y(), 0.0, 1e-5);
    EXPECT_TRUE(box.sizes().isApprox(m.size_m, 1e-5));
    double lo, hi;
    LibraryHeightRangeM(m.class_id, &lo, &hi);
    EXPECT_LE(m.min_scale, m.max_scale);
    EXPECT_GE(m.size_m.z() * m.min_scale, lo - 1e-9);
    EXPECT_LE(m.size_m.z() * m.max_scale, hi + 1e-9);
  }
}

TEST_F(PalLibraryTest, TheShippedClassFileAgreesWithTheBuiltInMap) {
  ModelLibraryOptions options;
  options.class_map_path = ASU_SIM_CONFIG_DIR "/pal_furniture_classes.yaml";
  options.include = {"arm_chair", "bench", "tv", "sideboard", "ikea_folke_chair"};
  ModelLibrary lib;
  const Status s = LoadModelLibrary(kPalDir, options, &lib, nullptr);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(lib.models.size(), 5u);
  for (const LibraryModel& m : lib.models) {
    EXPECT_EQ(m.class_id, ToId(PalClasses().at(m.name))) << m.name;
  }
}

TEST_F(PalLibraryTest, IncludeAndExcludeFilterFolders) {
  ModelLibraryOptions options;
  options.include = {"ikea_*"};
  options.exclude = {"*urban*"};
  ModelLibrary lib;
  ASSERT_TRUE(LoadModelLibrary(kPalDir, options, &lib, nullptr).ok());
  std::vector<std::string> names;
  for (const LibraryModel& m : lib.models) names.push_back(m.name);
  EXPECT_EQ(names, (std::vector<std::string>{"ikea_ektorp_chair", "ikea_folke_chair",
                                             "ikea_harry_chair", "ikea_stefan_chair"}));
  options.include = {"no_such_model"};
  options.exclude.clear();
  EXPECT_FALSE(LoadModelLibrary(kPalDir, options, &lib, nullptr).ok());
  EXPECT_EQ(lib.models.size(), 4u);  // unchanged on error
}

// A generated house with the PAL library: library pieces in it, on the floor and under the
// ceiling, every room reachable with the robot's radius and its clearance, the same for a seed.
TEST_F(PalLibraryTest, GeneratedHousesHoldLibraryPiecesAndStayReachable) {
  HouseConfig config;
  config.model_library = std::make_shared<ModelLibrary>(loaded_->library);
  std::map<std::string, int> used;
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Scene s, again;
    ASSERT_TRUE(GenerateHouse(config, seed, &s).ok());
    ASSERT_TRUE(GenerateHouse(config, seed, &again).ok());
    ASSERT_EQ(s.objects.size(), again.objects.size());
    int library_pieces = 0;
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
      const SceneObject& o = s.objects[i];
      EXPECT_EQ(o.name, again.objects[i].name);
      ASSERT_EQ(o.parts.size(), again.objects[i].parts.size());
      for (std::size_t k = 0; k < o.parts.size(); ++k) {
        EXPECT_EQ(o.parts[k].T_map_part.matrix(), again.objects[i].parts[k].T_map_part.matrix());
        EXPECT_EQ(o.parts[k].rgb, again.objects[i].parts[k].rgb);
      }
      const std::size_t slash = o.name.find('/');
      if (slash == std::string::npos) continue;
      ++library_pieces;
      const std::string model = o.name.substr(slash + 1);
      ++used[model];
      ASSERT_EQ(PalClasses().count(model), 1u) << o.name;
      EXPECT_EQ(o.class_id, ToId(PalClasses().at(model))) << o.name;
      EXPECT_EQ(o.name.substr(0, slash),
                std::string(ClassName(o.class_id)) + "_" + std::to_string(o.instance_id));
      Eigen::AlignedBox3d box;
      for (const Part& p : o.parts) box.extend(PartBounds(p));
      EXPECT_NEAR(box.min().z(), 0.0, 1e-4) << o.name;
      EXPECT_LT(box.max().z(), s.wall_height_m) << o.name;
    }
    EXPECT_GE(library_pieces, 3);
    EXPECT_LE(SceneTriangles(s, 16).size(), 12000u);  // the default houses' budget
    EXPECT_TRUE(UnreachableRooms(s, BuildFreeSpaceGrid(s, config.robot_radius_m)).empty());
    EXPECT_TRUE(UnreachableRooms(s, BuildFreeSpaceGrid(s, config.robot_radius_m +
                                                              config.clearance_m))
                    .empty());
    EXPECT_TRUE(BuildFreeSpaceGrid(s, config.robot_radius_m)
                    .isFree({s.start_pose.x_m, s.start_pose.y_m}));
    std::cout << "house " << seed << " with PAL: " << library_pieces << " library pieces, "
              << SceneTriangles(s).size() << " triangles\n";
  }
  EXPECT_GE(used.size(), 8u) << "few distinct library models in 6 houses";
}

// Scene files hold the library meshes inline: a saved house loads back with every triangle.
TEST_F(PalLibraryTest, HousesWithLibraryMeshesSurviveASceneFile) {
  HouseConfig config;
  config.model_library = std::make_shared<ModelLibrary>(loaded_->library);
  config.library_fraction = 1.0;
  Scene s, back;
  ASSERT_TRUE(GenerateHouse(config, 11, &s).ok());
  const std::string path =
      (fs::temp_directory_path() / "asu_model_library_house_11.yaml").string();
  ASSERT_TRUE(SaveScene(s, path).ok());
  const Status loaded = LoadScene(path, &back);
  fs::remove(path);
  ASSERT_TRUE(loaded.ok()) << loaded.message();
  ASSERT_EQ(back.objects.size(), s.objects.size());
  int meshes = 0;
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    EXPECT_EQ(back.objects[i].name, s.objects[i].name);
    for (const Part& p : s.objects[i].parts) meshes += p.shape == ShapeType::kMesh;
  }
  EXPECT_GT(meshes, 0);
  EXPECT_EQ(SceneTriangles(back).size(), SceneTriangles(s).size());
}

// Small model folders written by the test.
class ModelFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("asu_model_library_test_" + std::to_string(::testing::UnitTest::GetInstance()
                                                           ->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void Write(const std::string& rel, const std::string& text) {
    fs::create_directories((dir_ / rel).parent_path());
    std::ofstream(dir_ / rel) << text;
  }
  // A model.config naming file, and that SDF file with one box visual.
  void WriteBoxModel(const std::string& name, const std::string& sdf_file, double h) {
    Write(name + "/model.config", "<?xml version=\"1.0\"?><model><name>" + name +
                                      "</name><version>1.0</version><sdf version=\"1.6\">" +
                                      sdf_file + "</sdf></model>");
    Write(name + "/" + sdf_file,
          "<?xml version=\"1.0\"?><sdf version=\"1.6\"><model name=\"" + name +
              "\"><static>true</static><link name=\"link\"><visual name=\"v\"><pose>1 2 " +
              std::to_string(0.5 * h) + " 0 0 0</pose><geometry><box><size>0.6 0.5 " +
              std::to_string(h) + "</size></box></geometry></visual></link></model></sdf>");
  }

  fs::path dir_;
};

TEST_F(ModelFolderTest, BrokenModelsAreSkippedWithAWarningNamingTheFolder) {
  WriteBoxModel("good_chair", "chair.sdf", 0.9);
  Write("broken_table/model.sdf", "<?xml version=\"1.0\"?><sdf version=\"1.6\"><model name=");
  Write("meshless_cabinet/model.sdf",
        "<?xml version=\"1.0\"?><sdf version=\"1.6\"><model name=\"meshless_cabinet\"><link "
        "name=\"l\"><visual name=\"v\"><geometry><mesh><uri>model://meshless_cabinet/meshes/"
        "missing.dae</uri></mesh></geometry></visual></link></model></sdf>");
  WriteBoxModel("mystery_object", "model.sdf", 0.5);  // no class rule matches
  Write("notes/readme.txt", "not a model");
  ModelLibrary lib;
  std::vector<std::string> warnings;
  const Status s = LoadModelLibrary(dir_.string(), ModelLibraryOptions(), &lib, &warnings);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(lib.models.size(), 1u);
  const LibraryModel& chair = lib.models[0];
  EXPECT_EQ(chair.name, "good_chair");
  EXPECT_EQ(chair.class_id, ToId(SemanticClass::kChair));
  EXPECT_TRUE(chair.size_m.isApprox(Eigen::Vector3d(0.6, 0.5, 0.9), 1e-5))
      << chair.size_m.transpose();
  EXPECT_EQ(chair.triangles, 12u);
  for (const char* folder : {"broken_table", "meshless_cabinet", "mystery_object", "notes"}) {
    bool named = false;
    for (const std::string& w : warnings) {
      named = named || (w.find(folder) != std::string::npos &&
                        w.find("skipped") != std::string::npos);
    }
    EXPECT_TRUE(named) << folder << " not named in a skip warning";
  }
}

TEST_F(ModelFolderTest, EmptyOrMissingFoldersAndBadOptionsAreErrors) {
  ModelLibrary lib;
  Status s = LoadModelLibrary(dir_.string(), ModelLibraryOptions(), &lib, nullptr);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find(dir_.string()), std::string::npos) << s.message();
  s = LoadModelLibrary((dir_ / "nope").string(), ModelLibraryOptions(), &lib, nullptr);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("not found"), std::string::npos) << s.message();
  WriteBoxModel("good_chair", "chair.sdf", 0.9);
  ModelLibraryOptions options;
  options.class_map_path = (dir_ / "missing.yaml").string();
  s = LoadModelLibrary(dir_.string(), options, &lib, nullptr);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("missing.yaml"), std::string::npos) << s.message();
  options = ModelLibraryOptions();
  options.model.max_triangles = 0;
  s = LoadModelLibrary(dir_.string(), options, &lib, nullptr);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("max_triangles"), std::string::npos) << s.message();
  EXPECT_TRUE(lib.models.empty());
  EXPECT_TRUE(LoadModelLibrary(dir_.string(), ModelLibraryOptions(), &lib, nullptr).ok());
  EXPECT_EQ(lib.models.size(), 1u);
}

}  // namespace
}  // namespace asu::sim
