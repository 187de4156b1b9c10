// Collada meshes as Gazebo shows them: <unit meter> and node transforms applied, <up_axis>
// ignored (Gazebo takes the coordinates as z up whatever the header says; Assimp by default
// would turn a Z_UP file on its side), the material's diffuse colour kept.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>

#include "asu_sim/world_loader.h"

namespace asu::sim {
namespace {

namespace fs = std::filesystem;

// A 20 x 20 x 200 cm column standing on z = 0, moved 30 cm along x by its node matrix.
std::string ColumnDae(const std::string& up_axis) {
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit meter="0.01" name="centimeter"/><up_axis>)" +
         up_axis + R"(</up_axis></asset>
  <library_effects>
    <effect id="paint-fx"><profile_COMMON><technique sid="common"><phong>
      <diffuse><color>0.2 0.4 0.6 1</color></diffuse>
    </phong></technique></profile_COMMON></effect>
  </library_effects>
  <library_materials><material id="paint" name="paint"><instance_effect url="#paint-fx"/></material></library_materials>
  <library_geometries>
    <geometry id="col-mesh" name="col">
      <mesh>
        <source id="col-pos">
          <float_array id="col-pos-array" count="24">-10 -10 0 10 -10 0 10 10 0 -10 10 0 -10 -10 200 10 -10 200 10 10 200 -10 10 200</float_array>
          <technique_common><accessor source="#col-pos-array" count="8" stride="3">
            <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
          </accessor></technique_common>
        </source>
        <vertices id="col-vtx"><input semantic="POSITION" source="#col-pos"/></vertices>
        <triangles count="12" material="paint">
          <input semantic="VERTEX" source="#col-vtx" offset="0"/>
          <p>0 2 1 0 3 2 4 5 6 4 6 7 0 1 5 0 5 4 1 2 6 1 6 5 2 3 7 2 7 6 3 0 4 3 4 7</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="column" name="column">
        <matrix>1 0 0 30 0 1 0 0 0 0 1 0 0 0 0 1</matrix>
        <instance_geometry url="#col-mesh"><bind_material><technique_common>
          <instance_material symbol="paint" target="#paint"/>
        </technique_common></bind_material></instance_geometry>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
}

const char kWorld[] = R"(<?xml version="1.0"?>
<sdf version="1.7">
  <world name="columns">
    <model name="column_z_up">
      <pose>1 0 0 0 0 0</pose>
      <link name="l"><visual name="v"><geometry><mesh><uri>z_up.dae</uri></mesh></geometry></visual></link>
    </model>
    <model name="column_y_up">
      <pose>-1 0 0 0 0 0</pose>
      <link name="l"><visual name="v"><geometry><mesh><uri>y_up.dae</uri><scale>1 1 0.5</scale></mesh></geometry></visual></link>
    </model>
  </world>
</sdf>
)";

TEST(ColladaUnitsTest, UnitAndNodeTransformAppliedUpAxisIgnored) {
  std::string pattern = ::testing::TempDir() + "asu_world_dae_XXXXXX";
  ASSERT_NE(mkdtemp(pattern.data()), nullptr);
  const fs::path root = pattern;
  std::ofstream(root / "columns.world") << kWorld;
  std::ofstream(root / "z_up.dae") << ColumnDae("Z_UP");
  std::ofstream(root / "y_up.dae") << ColumnDae("Y_UP");

  ClassMap map;
  Scene scene;
  WorldLoadReport report;
  const Status s =
      LoadGazeboWorld((root / "columns.world").string(), map, WorldLoadOptions(), &scene, &report);
  fs::remove_all(root);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_TRUE(report.fallbacks.empty());

  // Model at x = 1: the column spans x 1 + [0.2, 0.4], y [-0.1, 0.1], z [0, 2] m.
  const Part& z_up = scene.objects[0].parts.at(0);
  ASSERT_EQ(z_up.shape, ShapeType::kMesh);
  const Eigen::AlignedBox3d a = PartBounds(z_up);
  EXPECT_LT((a.min() - Vector3d(1.2, -0.1, 0.0)).norm(), 1e-5) << a.min().transpose();
  EXPECT_LT((a.max() - Vector3d(1.4, 0.1, 2.0)).norm(), 1e-5) << a.max().transpose();
  EXPECT_EQ(z_up.rgb, (Rgb{{51, 102, 153}}));

  // The Y_UP file holds the same numbers and is shown the same way (<scale> halves z).
  const Eigen::AlignedBox3d b = PartBounds(scene.objects[1].parts.at(0));
  EXPECT_LT((b.min() - Vector3d(-0.8, -0.1, 0.0)).norm(), 1e-5) << b.min().transpose();
  EXPECT_LT((b.max() - Vector3d(-0.6, 0.1, 1.0)).norm(), 1e-5) << b.max().transpose();
  EXPECT_EQ(report.triangles, 24u);
}

}  // namespace
}  // namespace asu::sim
