// A small world written by the test: an inline model with primitives at composed, rotated
// poses (one visual placed relative_to a model frame), an included model:// model with an OBJ
// mesh and its .mtl colour, the same model nested inside an outer <model>, a model classified by
// its URI name, a wall, a floor and a crate. Expected numbers are worked out by hand below.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "asu_sim/world_loader.h"

namespace asu::sim {
namespace {

namespace fs = std::filesystem;

const char kClassMap[] = R"(version: 1
default: other_furniture
rules:
  - {pattern: "*table*", class: table}
  - {pattern: "*chair*", class: chair}
  - {pattern: "*sofa*", class: sofa}
  - {pattern: "*wall*", class: wall}
  - {pattern: "*floor*", class: floor}
  - {pattern: "plant_*", class: plant}
)";

// Model pose: (1, 2, 0), yaw 90 deg. Link at (0.5, 0, 0.25) in the model. Expected world poses:
//   link      (1, 2.5, 0.25)
//   top  box  at (0, 0, 0.5) in the link -> (1, 2.5, 0.75); its 1.0 m side runs along world y
//   leg  cyl  at (0.2, 0, 0), roll 90 deg -> (1, 2.7, 0.25); axis z -> -y (roll) -> +x (yaw)
//   knob sph  relative_to model frame "marker" at (0, 0, 1) in the model -> (1, 2, 1)
const char kWorld[] = R"(<?xml version="1.0"?>
<sdf version="1.7">
  <world name="test_world">
    <model name="SideTable_1">
      <static>true</static>
      <pose>1 2 0 0 0 1.5707963267948966</pose>
      <frame name="marker"><pose>0 0 1 0 0 0</pose></frame>
      <link name="base">
        <pose>0.5 0 0.25 0 0 0</pose>
        <visual name="top">
          <pose>0 0 0.5 0 0 0</pose>
          <geometry><box><size>1.0 0.4 0.1</size></box></geometry>
          <material><diffuse>1 0 0 1</diffuse></material>
        </visual>
        <visual name="leg">
          <pose>0.2 0 0 1.5707963267948966 0 0</pose>
          <geometry><cylinder><radius>0.05</radius><length>0.5</length></cylinder></geometry>
        </visual>
        <visual name="knob">
          <pose relative_to="marker">0 0 0 0 0 0</pose>
          <geometry><sphere><radius>0.1</radius></sphere></geometry>
          <material><ambient>0 0 1 1</ambient></material>
        </visual>
      </link>
    </model>
    <include>
      <uri>model://wedge</uri>
      <name>MeshChair_7</name>
      <pose>-2 0 0 0 0 3.141592653589793</pose>
    </include>
    <model name="Sofa_3">
      <include><uri>model://wedge</uri></include>
      <pose>0 -3 0 0 0 0</pose>
    </model>
    <include>
      <uri>model://plant_pot</uri>
      <name>thing_9</name>
      <pose>3 -3 0 0 0 0</pose>
    </include>
    <model name="north_wall">
      <static>true</static>
      <link name="l"><visual name="v"><pose>0 3.9 1.25 0 0 0</pose>
        <geometry><box><size>10 0.2 2.5</size></box></geometry></visual></link>
    </model>
    <model name="floor_slab">
      <static>true</static>
      <link name="l"><visual name="v"><pose>0 0 -0.05 0 0 0</pose>
        <geometry><box><size>10 8 0.1</size></box></geometry></visual></link>
    </model>
    <model name="crate">
      <static>true</static>
      <link name="l"><visual name="v"><pose>0 0 0.5 0 0 0</pose>
        <geometry><box><size>1 1 1</size></box></geometry></visual></link>
    </model>
  </world>
</sdf>
)";

// Link 0.1 m up; the mesh's <scale> doubles x. The OBJ is the unit right tetrahedron.
const char kWedgeSdf[] = R"(<?xml version="1.0"?>
<sdf version="1.6">
  <model name="wedge">
    <static>true</static>
    <link name="link">
      <pose>0 0 0.1 0 0 0</pose>
      <visual name="visual">
        <geometry><mesh><uri>model://wedge/meshes/wedge.obj</uri><scale>2 1 1</scale></mesh></geometry>
      </visual>
    </link>
  </model>
</sdf>
)";

const char kWedgeObj[] =
    "mtllib wedge.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nusemtl green\n"
    "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
const char kWedgeMtl[] = "newmtl green\nKd 0 1 0\n";

const char kPlantSdf[] = R"(<?xml version="1.0"?>
<sdf version="1.6">
  <model name="pot">
    <link name="link"><visual name="visual"><pose>0 0 0.2 0 0 0</pose>
      <geometry><cylinder><radius>0.15</radius><length>0.4</length></cylinder></geometry>
    </visual></link>
  </model>
</sdf>
)";

std::string ModelConfig(const std::string& name) {
  return "<?xml version=\"1.0\"?>\n<model><name>" + name +
         "</name><version>1.0</version><sdf version=\"1.6\">model.sdf</sdf></model>\n";
}

class WorldLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir() + "asu_world_XXXXXX";
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    root_ = pattern;
    write("worlds/test.world", kWorld);
    write("models/wedge/model.config", ModelConfig("wedge"));
    write("models/wedge/model.sdf", kWedgeSdf);
    write("models/wedge/meshes/wedge.obj", kWedgeObj);
    write("models/wedge/meshes/wedge.mtl", kWedgeMtl);
    write("models/plant_pot/model.config", ModelConfig("plant_pot"));
    write("models/plant_pot/model.sdf", kPlantSdf);
    write("class_map.yaml", kClassMap);
    const Status s = ClassMap::Load(root_ + "/class_map.yaml", &map_);
    ASSERT_TRUE(s.ok()) << s.message();
  }
  void TearDown() override { fs::remove_all(root_); }

  void write(const std::string& rel, const std::string& text) {
    const fs::path path = fs::path(root_) / rel;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
  }

  const SceneObject* object(const Scene& scene, const std::string& name) {
    for (const SceneObject& o : scene.objects) {
      if (o.name == name) return &o;
    }
    ADD_FAILURE() << "no object " << name;
    return nullptr;
  }

  std::string root_;
  ClassMap map_;
};

void ExpectNear(const Vector3d& actual, const Vector3d& expected, double tol = 1e-6) {
  EXPECT_LT((actual - expected).norm(), tol)
      << "actual " << actual.transpose() << " expected " << expected.transpose();
}

// Map-frame vertices of a mesh part.
std::vector<Vector3d> WorldVertices(const Part& part) {
  std::vector<Vector3d> out;
  for (const Eigen::Vector3f& v : part.mesh->vertices)
    out.push_back(part.T_map_part * v.cast<double>());
  return out;
}

void ExpectHasVertex(const std::vector<Vector3d>& vertices, const Vector3d& p) {
  double best = 1e9;
  for (const Vector3d& v : vertices) best = std::min(best, (v - p).norm());
  EXPECT_LT(best, 1e-5) << "no vertex at " << p.transpose();
}

TEST_F(WorldLoaderTest, LoadsPosesSizesColoursAndClasses) {
  Scene scene;
  WorldLoadReport report;
  const std::string path = root_ + "/worlds/test.world";
  const Status s = LoadGazeboWorld(path, map_, WorldLoadOptions(), &scene, &report);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(scene.name, "test_world");
  EXPECT_EQ(scene.source, path);
  EXPECT_TRUE(scene.rooms.empty());
  EXPECT_EQ(report.models_loaded, 7);
  EXPECT_EQ(report.parts_loaded, 9);
  EXPECT_EQ(report.triangles, 8u);  // two tetrahedra
  EXPECT_TRUE(report.skipped.empty());
  EXPECT_TRUE(report.fallbacks.empty());

  // Instance ids 1..N in file order, names kept.
  const std::vector<std::string> names = {"SideTable_1", "MeshChair_7", "Sofa_3", "thing_9",
                                          "north_wall",  "floor_slab",  "crate"};
  ASSERT_EQ(scene.objects.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(scene.objects[i].name, names[i]);
    EXPECT_EQ(scene.objects[i].instance_id, i + 1);
  }

  const SceneObject* table = object(scene, "SideTable_1");
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(table->class_id, ToId(SemanticClass::kTable));
  ASSERT_EQ(table->parts.size(), 3u);
  const Part& top = table->parts[0];
  EXPECT_EQ(top.shape, ShapeType::kBox);
  ExpectNear(top.size_m, Vector3d(1.0, 0.4, 0.1));
  ExpectNear(top.T_map_part.translation(), Vector3d(1.0, 2.5, 0.75));
  const Eigen::AlignedBox3d top_box = PartBounds(top);
  ExpectNear(top_box.min(), Vector3d(0.8, 2.0, 0.7));
  ExpectNear(top_box.max(), Vector3d(1.2, 3.0, 0.8));
  EXPECT_EQ(top.rgb, (Rgb{{255, 0, 0}}));

  const Part& leg = table->parts[1];
  EXPECT_EQ(leg.shape, ShapeType::kCylinder);
  ExpectNear(leg.size_m, Vector3d(0.05, 0.05, 0.5));
  ExpectNear(leg.T_map_part.translation(), Vector3d(1.0, 2.7, 0.25));
  ExpectNear(leg.T_map_part.linear() * Vector3d::UnitZ(), Vector3d::UnitX());
  EXPECT_EQ(leg.rgb, (Rgb{{128, 128, 128}}));

  const Part& knob = table->parts[2];
  EXPECT_EQ(knob.shape, ShapeType::kSphere);
  ExpectNear(knob.size_m, Vector3d::Constant(0.1));
  ExpectNear(knob.T_map_part.translation(), Vector3d(1.0, 2.0, 1.0));
  EXPECT_EQ(knob.rgb, (Rgb{{0, 0, 255}}));

  // Include pose (-2, 0, 0) yaw 180 deg, link 0.1 up, x scaled by 2: the tetrahedron's corners
  // (0,0,0), (2,0,0), (0,1,0), (0,0,1) land at (-2,0,0.1), (-4,0,0.1), (-2,-1,0.1), (-2,0,1.1).
  const SceneObject* chair = object(scene, "MeshChair_7");
  ASSERT_NE(chair, nullptr);
  EXPECT_EQ(chair->class_id, ToId(SemanticClass::kChair));
  ASSERT_EQ(chair->parts.size(), 1u);
  EXPECT_EQ(chair->parts[0].shape, ShapeType::kMesh);
  EXPECT_EQ(chair->parts[0].rgb, (Rgb{{0, 255, 0}}));  // the .mtl colour
  const std::vector<Vector3d> chair_vertices = WorldVertices(chair->parts[0]);
  EXPECT_EQ(chair_vertices.size(), 4u);
  for (const Vector3d& p :
       {Vector3d(-2, 0, 0.1), Vector3d(-4, 0, 0.1), Vector3d(-2, -1, 0.1), Vector3d(-2, 0, 1.1)}) {
    ExpectHasVertex(chair_vertices, p);
  }

  // Nested in "Sofa_3" at (0, -3, 0): classified by the outer name, identity rotation.
  const SceneObject* sofa = object(scene, "Sofa_3");
  ASSERT_NE(sofa, nullptr);
  EXPECT_EQ(sofa->class_id, ToId(SemanticClass::kSofa));
  const std::vector<Vector3d> sofa_vertices = WorldVertices(sofa->parts.at(0));
  for (const Vector3d& p :
       {Vector3d(0, -3, 0.1), Vector3d(2, -3, 0.1), Vector3d(0, -2, 0.1), Vector3d(0, -3, 1.1)}) {
    ExpectHasVertex(sofa_vertices, p);
  }
  // Both instances share one mesh read once.
  EXPECT_EQ(sofa->parts[0].mesh, chair->parts[0].mesh);

  // "thing_9" matches no rule; its URI model name "plant_pot" does.
  const SceneObject* plant = object(scene, "thing_9");
  ASSERT_NE(plant, nullptr);
  EXPECT_EQ(plant->class_id, ToId(SemanticClass::kPlant));
  ExpectNear(plant->parts.at(0).T_map_part.translation(), Vector3d(3, -3, 0.2));

  EXPECT_EQ(object(scene, "crate")->class_id, ToId(SemanticClass::kOtherFurniture));
  EXPECT_EQ(object(scene, "floor_slab")->class_id, ToId(SemanticClass::kFloor));
  EXPECT_NEAR(scene.wall_height_m, 2.5, 1e-9);
  // The floor slab's 10 m x 8 m top, on a 0.1 m grid aligned with its edges.
  EXPECT_NEAR(scene.floor_area_m2, 80.0, 0.5);
  EXPECT_EQ(scene.skipped, report.skipped);
}

// The start pose is on the floor, clear of the crate at the centre by the robot radius, and
// the nearest such spot to the centre (the crate's half width + radius, within a cell or two).
TEST_F(WorldLoaderTest, StartPoseIsFreeAndNearTheCentre) {
  Scene scene;
  WorldLoadReport report;
  WorldLoadOptions options;
  options.robot_radius_m = 0.3;
  ASSERT_TRUE(LoadGazeboWorld(root_ + "/worlds/test.world", map_, options, &scene, &report).ok());
  ASSERT_TRUE(report.start_pose_free);
  const Eigen::Vector2d p(scene.start_pose.x_m, scene.start_pose.y_m);
  const double outside_crate_m = std::max(std::abs(p.x()), std::abs(p.y())) - 0.5;
  EXPECT_GE(outside_crate_m, 0.3);
  EXPECT_LE(outside_crate_m, 0.3 + 0.25);
  EXPECT_LT(p.norm(), 1.2);
  // Every object's footprint below the robot height keeps clear of the robot's disc.
  for (const SceneObject& o : scene.objects) {
    if (o.class_id == ToId(SemanticClass::kFloor)) continue;
    for (const Part& part : o.parts) {
      const Eigen::AlignedBox3d box = PartBounds(part);
      if (box.min().z() > options.robot_height_m) continue;
      const Eigen::Vector2d lo = box.min().head<2>(), hi = box.max().head<2>();
      const Eigen::Vector2d nearest = p.cwiseMax(lo).cwiseMin(hi);
      EXPECT_GE((p - nearest).norm(), 0.3 - 1e-9) << o.name;
    }
  }
  EXPECT_GT(report.free_floor_area_m2, 60.0);
  EXPECT_LT(report.free_floor_area_m2, 80.0);
}

TEST_F(WorldLoaderTest, ModelPathsOptionOverridesTheDefault) {
  fs::rename(root_ + "/models", root_ + "/elsewhere");
  Scene scene;
  WorldLoadReport report;
  Status s =
      LoadGazeboWorld(root_ + "/worlds/test.world", map_, WorldLoadOptions(), &scene, &report);
  // Without its models the world still loads what it defines inline; every include is skipped,
  // and Sofa_3, which held only an include, has nothing left.
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(report.models_loaded, 4);
  ASSERT_EQ(report.skipped.size(), 4u);
  EXPECT_NE(report.skipped[0].find("include model://wedge (" + root_ + "/worlds/test.world:"),
            std::string::npos)
      << report.skipped[0];
  EXPECT_NE(report.skipped[0].find("not found"), std::string::npos) << report.skipped[0];
  EXPECT_NE(report.skipped[2].find("include model://plant_pot"), std::string::npos);
  EXPECT_EQ(report.skipped[3], "Sofa_3: no loadable geometry");
  bool linkless = false;
  for (const std::string& w : report.warnings) {
    linkless = linkless || w.find("Sofa_3: a model without links") != std::string::npos;
  }
  EXPECT_TRUE(linkless);
  WorldLoadOptions options;
  options.model_paths = {root_ + "/elsewhere"};
  s = LoadGazeboWorld(root_ + "/worlds/test.world", map_, options, &scene, &report);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(report.models_loaded, 7);
}

TEST(WorldLoadOptionsTest, ValidateNamesTheBadField) {
  WorldLoadOptions options;
  EXPECT_TRUE(options.validate().ok());
  options.robot_radius_m = -1.0;
  EXPECT_NE(options.validate().message().find("robot_radius_m"), std::string::npos);
  options = WorldLoadOptions();
  options.layout_cell_m = 0.0;
  EXPECT_NE(options.validate().message().find("layout_cell_m"), std::string::npos);
  options = WorldLoadOptions();
  options.max_coordinate_m = std::nan("");
  EXPECT_NE(options.validate().message().find("max_coordinate_m"), std::string::npos);
}

}  // namespace
}  // namespace asu::sim
