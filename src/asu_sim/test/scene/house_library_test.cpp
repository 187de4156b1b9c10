// Library models in generated houses, with a small library built from boxes (the PAL models are
// tried in test/world/model_library_loader_test.cpp).
#include "../../src/scene/house_library.h"

#include <gtest/gtest.h>

#include <algorithm>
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

// The convex hull, seen from above, of every triangle corner of the object.
std::vector<Eigen::Vector2d> Hull(const SceneObject& o) {
  std::vector<WorldTriangle> tris;
  for (const Part& p : o.parts) AppendWorldTriangles(p, o.class_id, 0, 16, &tris);
  std::vector<Eigen::Vector2d> pts;
  for (const WorldTriangle& t : tris) {
    for (const Eigen::Vector3f& v : t.v) pts.push_back(v.head<2>().cast<double>());
  }
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = hull.size();
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector2d& p = pass == 0 ? pts[i] : pts[pts.size() - 1 - i];
      while (hull.size() >= start + 2 && cross(hull[hull.size() - 2], hull.back(), p) <= 0) {
        hull.pop_back();
      }
      hull.push_back(p);
    }
    hull.pop_back();
  }
  return hull;
}

// The largest gap between two convex polygons along the edge normals of either (< 0: overlap).
double Separation(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double best = -1e9;
  for (const auto* poly : {&a, &b}) {
    for (std::size_t i = 0; i < poly->size(); ++i) {
      const Eigen::Vector2d e = (*poly)[(i + 1) % poly->size()] - (*poly)[i];
      const Eigen::Vector2d n = Eigen::Vector2d(e.y(), -e.x()).normalized();
      double amin = 1e9, amax = -1e9, bmin = 1e9, bmax = -1e9;
      for (const Eigen::Vector2d& p : a) {
        amin = std::min(amin, n.dot(p));
        amax = std::max(amax, n.dot(p));
      }
      for (const Eigen::Vector2d& p : b) {
        bmin = std::min(bmin, n.dot(p));
        bmax = std::max(bmax, n.dot(p));
      }
      best = std::max(best, std::max(bmin - amax, amin - bmax));
    }
  }
  return best;
}

TEST(HouseLibrary, LibraryPiecesNeitherOverlapNorLeaveTheirRoom) {
  HouseConfig config;
  config.model_library = BoxLibrary();
  config.library_fraction = 1.0;
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene s = Generate(config, seed);
    std::vector<const SceneObject*> pieces;
    std::vector<std::vector<Eigen::Vector2d>> hulls;
    for (const SceneObject& o : s.objects) {
      if (o.class_id <= ToId(SemanticClass::kCeiling)) continue;  // walls, floors, ceilings
      pieces.push_back(&o);
      hulls.push_back(Hull(o));
    }
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      if (pieces[i]->name.find('/') == std::string::npos) continue;
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      for (const Eigen::Vector2d& p : hulls[i]) mean += p / hulls[i].size();
      int inside = 0;
      for (const Room& r : s.rooms) {
        if ((mean.array() < r.min_m.array()).any() || (mean.array() > r.max_m.array()).any()) {
          continue;
        }
        ++inside;
        for (const Eigen::Vector2d& p : hulls[i]) {
          EXPECT_TRUE((p.array() >= r.min_m.array() - 1e-6).all() &&
                      (p.array() <= r.max_m.array() + 1e-6).all())
              << pieces[i]->name << " leaves " << r.name;
        }
      }
      EXPECT_EQ(inside, 1) << pieces[i]->name;
      for (std::size_t j = 0; j < pieces.size(); ++j) {
        if (j == i) continue;
        EXPECT_GT(Separation(hulls[i], hulls[j]), 1e-6)
            << pieces[i]->name << " overlaps " << pieces[j]->name;
      }
    }
  }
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
