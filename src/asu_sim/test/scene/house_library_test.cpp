// Library models in generated houses, with a small library built from boxes (the PAL models are
// tried in test/world/model_library_loader_test.cpp).
#include "../../src/scene/house_library.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <set>

#include "asu_sim/house_generator.h"
#include "asu_sim/navigability.h"

namespace asu::sim {
namespace {

Part Box(const Vector3d& centre, const Vector3d& size, const Rgb& rgb = {{1, 2, 3}}) {
  Part p;
  p.shape = ShapeType::kBox;
  p.T_map_part.translation() = centre;
  p.size_m = size;
  p.rgb = rgb;
  return p;
}

LibraryModel Make(const std::string& name, SemanticClass c, const std::vector<Part>& parts) {
  LibraryModel m;
  const Status s = MakeLibraryModel(name, ToId(c), parts, LibraryModelOptions(), &m);
  EXPECT_TRUE(s.ok()) << s.message();
  return m;
}

std::shared_ptr<const ModelLibrary> BoxLibrary() {
  auto lib = std::make_shared<ModelLibrary>();
  lib->models.push_back(Make("stool_chair", SemanticClass::kChair,
                             {Box({0, 0, 0.44}, {0.42, 0.42, 0.04}),
                              Box({0, -0.19, 0.7}, {0.42, 0.04, 0.5}),
                              Box({0, 0, 0.21}, {0.05, 0.05, 0.42})}));
  lib->models.push_back(Make("block_sofa", SemanticClass::kSofa,
                             {Box({0, 0.1, 0.2}, {1.8, 0.7, 0.4}),
                              Box({0, -0.35, 0.45}, {1.8, 0.2, 0.9})}));
  lib->models.push_back(Make("slab_table", SemanticClass::kTable,
                             {Box({0, 0, 0.72}, {1.2, 0.75, 0.04}),
                              Box({0, 0, 0.35}, {0.1, 0.1, 0.7})}));
  lib->models.push_back(Make("crate_cabinet", SemanticClass::kCabinet,
                             {Box({0, 0, 0.4}, {0.9, 0.45, 0.8})}));
  return lib;
}

void ExpectSameScene(const Scene& a, const Scene& b) {
  ASSERT_EQ(a.objects.size(), b.objects.size());
  EXPECT_EQ(a.start_pose.x_m, b.start_pose.x_m);
  EXPECT_EQ(a.start_pose.yaw_rad, b.start_pose.yaw_rad);
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const SceneObject &oa = a.objects[i], &ob = b.objects[i];
    ASSERT_EQ(oa.name, ob.name);
    ASSERT_EQ(oa.parts.size(), ob.parts.size()) << oa.name;
    for (std::size_t k = 0; k < oa.parts.size(); ++k) {
      EXPECT_EQ(oa.parts[k].shape, ob.parts[k].shape) << oa.name;
      EXPECT_EQ(oa.parts[k].T_map_part.matrix(), ob.parts[k].T_map_part.matrix()) << oa.name;
      EXPECT_EQ(oa.parts[k].size_m, ob.parts[k].size_m) << oa.name;
      EXPECT_EQ(oa.parts[k].rgb, ob.parts[k].rgb) << oa.name;
      ASSERT_EQ(oa.parts[k].mesh != nullptr, ob.parts[k].mesh != nullptr);
      if (oa.parts[k].mesh) {
        EXPECT_EQ(oa.parts[k].mesh->vertices, ob.parts[k].mesh->vertices) << oa.name;
      }
    }
  }
}

Scene Generate(const HouseConfig& config, std::uint32_t seed) {
  Scene s;
  const Status st = GenerateHouse(config, seed, &s);
  EXPECT_TRUE(st.ok()) << st.message();
  return s;
}

TEST(HouseLibrary, WithoutALibraryOrWithFractionZeroHousesAreUnchanged) {
  HouseConfig with_zero;
  with_zero.model_library = BoxLibrary();
  with_zero.library_fraction = 0.0;
  HouseConfig fraction_only;
  fraction_only.library_fraction = 1.0;  // no library: the fraction is not used
  for (std::uint32_t seed : {1u, 7u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene plain = Generate(HouseConfig(), seed);
    ExpectSameScene(plain, Generate(with_zero, seed));
    ExpectSameScene(plain, Generate(fraction_only, seed));
  }
}

TEST(HouseLibrary, LibraryPiecesReplaceTheirClassAndStayReachable) {
  HouseConfig config;
  config.model_library = BoxLibrary();
  config.library_fraction = 1.0;
  std::set<std::string> used;
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene s = Generate(config, seed);
    ExpectSameScene(s, Generate(config, seed));
    int pieces = 0;
    for (const SceneObject& o : s.objects) {
      const std::size_t slash = o.name.find('/');
      if (slash == std::string::npos) continue;
      ++pieces;
      used.insert(o.name.substr(slash + 1));
      EXPECT_EQ(o.name.substr(0, slash),
                std::string(ClassName(o.class_id)) + "_" + std::to_string(o.instance_id));
      Eigen::AlignedBox3d box;
      for (const Part& p : o.parts) {
        EXPECT_EQ(p.shape, ShapeType::kMesh);
        box.extend(PartBounds(p));
      }
      EXPECT_NEAR(box.min().z(), 0.0, 1e-5) << o.name;
    }
    EXPECT_GE(pieces, 4);
    const double nav = config.robot_radius_m + config.clearance_m;
    EXPECT_TRUE(UnreachableRooms(s, BuildFreeSpaceGrid(s, nav)).empty());
    EXPECT_LE(SceneTriangles(s).size(), 20000u);
  }
  EXPECT_EQ(used.size(), 4u);
}

TEST(HouseLibrary, ValidateRejectsAFractionOutsideZeroToOne) {
  HouseConfig config;
  config.library_fraction = 1.5;
  const Status s = config.validate();
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("library_fraction"), std::string::npos) << s.message();
}

TEST(HouseLibrary, LibraryFurnitureIsScaledWithinRangeAndColouredAtRandom) {
  const std::shared_ptr<const ModelLibrary> lib = BoxLibrary();
  const LibraryModel& table = lib->models[2];
  house::Rng rng(3);
  std::set<Rgb> colours;
  for (int i = 0; i < 20; ++i) {
    const house::FurnitureModel m = house::MakeLibraryFurniture(table, &rng);
    EXPECT_EQ(m.kind, "lib:slab_table");
    EXPECT_EQ(house::LibraryModelName(m), "slab_table");
    EXPECT_EQ(m.semantic_class, SemanticClass::kTable);
    ASSERT_EQ(m.parts.size(), table.parts.size());
    Eigen::AlignedBox3d box;
    for (const Part& p : m.parts) {
      box.extend(PartBounds(p));
      colours.insert(p.rgb);
    }
    const Eigen::Vector3d scale = box.sizes().cwiseQuotient(table.size_m);
    EXPECT_GE(scale.minCoeff(), table.min_scale - 1e-5);
    EXPECT_LE(scale.maxCoeff(), table.max_scale + 1e-5);
    EXPECT_NEAR(m.half_m.x(), 0.5 * box.sizes().x(), 1e-5);
    EXPECT_NEAR(m.half_m.y(), 0.5 * box.sizes().y(), 1e-5);
  }
  EXPECT_GE(colours.size(), 10u);
  EXPECT_EQ(colours.count(Rgb{{1, 2, 3}}), 0u);  // the source colour is not kept
  house::FurnitureModel own;
  own.kind = "dining_table";
  EXPECT_EQ(house::LibraryModelName(own), "");
}

TEST(HouseLibrary, SwapperKeepsPiecesItHasNoFittingModelFor) {
  const std::shared_ptr<const ModelLibrary> lib = BoxLibrary();
  house::Rng rng(1);
  house::LibrarySwapper swap(lib.get(), 1.0, &rng);
  house::FurnitureModel bed;
  bed.semantic_class = SemanticClass::kBed;
  bed.kind = "bed";
  bed.half_m = {0.8, 1.05};
  EXPECT_EQ(swap(bed).kind, "bed");  // no bed in the library
  house::FurnitureModel small_cabinet;
  small_cabinet.semantic_class = SemanticClass::kCabinet;
  small_cabinet.kind = "filing_cabinet";
  small_cabinet.half_m = {0.1, 0.1};  // the 0.9 m crate is too wide for it
  EXPECT_EQ(swap(small_cabinet).kind, "filing_cabinet");
  small_cabinet.half_m = {0.3, 0.3};
  EXPECT_EQ(swap(small_cabinet).kind, "lib:crate_cabinet");
  EXPECT_EQ(swap.swapped(), 1u);
  EXPECT_EQ(swap.triangles(), lib->models[3].triangles);
  // Tables match by height too: the 0.74 m slab is no stand-in for a 0.3 m low table.
  house::FurnitureModel low_table;
  low_table.semantic_class = SemanticClass::kTable;
  low_table.kind = "coffee_table";
  low_table.half_m = {0.6, 0.4};
  low_table.parts = {Box({0, 0, 0.15}, {1.2, 0.8, 0.3})};
  EXPECT_EQ(swap(low_table).kind, "coffee_table");
  low_table.parts = {Box({0, 0, 0.375}, {1.2, 0.8, 0.75})};
  EXPECT_EQ(swap(low_table).kind, "lib:slab_table");
}

}  // namespace
}  // namespace asu::sim
