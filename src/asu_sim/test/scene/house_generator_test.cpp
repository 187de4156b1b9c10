#include "asu_sim/house_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "asu_sim/navigability.h"

namespace asu::sim {
namespace {

constexpr int kSeeds = 10;

Scene Generate(std::uint32_t seed, const HouseConfig& config = HouseConfig()) {
  Scene s;
  const Status st = GenerateHouse(config, seed, &s);
  EXPECT_TRUE(st.ok()) << "seed " << seed << ": " << st.message();
  return s;
}

bool IsStructure(ClassId c) {
  return c == ToId(SemanticClass::kWall) || c == ToId(SemanticClass::kFloor) ||
         c == ToId(SemanticClass::kCeiling) || c == ToId(SemanticClass::kDoor);
}

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// The object's footprint: the convex hull of its parts' corners (a cylinder or sphere counted as
// its bounding box in the part frame) seen from above.
std::vector<Eigen::Vector2d> Footprint(const SceneObject& o) {
  std::vector<Eigen::Vector2d> pts;
  for (const Part& p : o.parts) {
    const Vector3d h = p.shape == ShapeType::kBox ? Vector3d(0.5 * p.size_m)
                                                  : Vector3d(p.size_m.x(), p.size_m.x(), 0.0);
    for (int i = 0; i < 4; ++i) {
      pts.push_back(
          (p.T_map_part * Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), 0.0))
              .head<2>());
    }
  }
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Eigen::Vector2d> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = hull.size();
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector2d& p = pass == 0 ? pts[i] : pts[pts.size() - 1 - i];
      while (hull.size() >= start + 2 &&
             Cross(hull.back() - hull[hull.size() - 2], p - hull[hull.size() - 2]) <= 0) {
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

TEST(HouseGenerator, SameSeedGivesIdenticalScene) {
  const Scene a = Generate(42), b = Generate(42);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.floor_area_m2, b.floor_area_m2);
  EXPECT_EQ(a.start_pose.x_m, b.start_pose.x_m);
  EXPECT_EQ(a.start_pose.y_m, b.start_pose.y_m);
  EXPECT_EQ(a.start_pose.yaw_rad, b.start_pose.yaw_rad);
  ASSERT_EQ(a.rooms.size(), b.rooms.size());
  for (std::size_t i = 0; i < a.rooms.size(); ++i) {
    EXPECT_EQ(a.rooms[i].name, b.rooms[i].name);
    EXPECT_EQ(a.rooms[i].min_m, b.rooms[i].min_m);
    EXPECT_EQ(a.rooms[i].max_m, b.rooms[i].max_m);
  }
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const SceneObject &oa = a.objects[i], &ob = b.objects[i];
    EXPECT_EQ(oa.instance_id, ob.instance_id);
    EXPECT_EQ(oa.class_id, ob.class_id);
    EXPECT_EQ(oa.name, ob.name);
    ASSERT_EQ(oa.parts.size(), ob.parts.size());
    for (std::size_t k = 0; k < oa.parts.size(); ++k) {
      EXPECT_EQ(oa.parts[k].shape, ob.parts[k].shape);
      EXPECT_EQ(oa.parts[k].T_map_part.matrix(), ob.parts[k].T_map_part.matrix()) << oa.name;
      EXPECT_EQ(oa.parts[k].size_m, ob.parts[k].size_m) << oa.name;
      EXPECT_EQ(oa.parts[k].rgb, ob.parts[k].rgb) << oa.name;
    }
  }
}

TEST(HouseGenerator, DifferentSeedsDiffer) {
  std::set<double> areas;
  std::set<std::size_t> part_counts;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Scene s = Generate(seed);
    areas.insert(s.floor_area_m2);
    part_counts.insert(s.numParts());
  }
  EXPECT_EQ(areas.size(), static_cast<std::size_t>(kSeeds));
  EXPECT_GE(part_counts.size(), 5u);
}

TEST(HouseGenerator, HousesMeetTheSpecification) {
  std::set<ClassId> seen;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene s = Generate(seed);
    EXPECT_EQ(s.name, "house_" + std::to_string(seed));
    EXPECT_EQ(s.source, "generated");
    EXPECT_EQ(s.seed, static_cast<std::uint32_t>(seed));
    EXPECT_GE(s.rooms.size(), 3u);
    EXPECT_LE(s.rooms.size(), 6u);
    EXPECT_GE(s.floor_area_m2, 60.0 - 1e-6);
    EXPECT_LE(s.floor_area_m2, 250.0 + 1e-6);
    double area = 0.0;
    for (const Room& r : s.rooms) {
      area += r.areaM2();
      EXPECT_GE((r.max_m - r.min_m).minCoeff(), 2.5) << r.name;
    }
    EXPECT_NEAR(area, s.floor_area_m2, 1e-9);
    EXPECT_DOUBLE_EQ(s.wall_height_m, 2.6);

    std::set<InstanceId> ids;
    double wall_top = 0.0;
    int doors = 0;
    for (const SceneObject& o : s.objects) {
      seen.insert(o.class_id);
      EXPECT_TRUE(ids.insert(o.instance_id).second) << o.name;
      EXPECT_GE(o.instance_id, 1);
      EXPECT_LE(o.instance_id, s.objects.size());
      EXPECT_EQ(o.name, std::string(ClassName(o.class_id)) + "_" + std::to_string(o.instance_id));
      ASSERT_FALSE(o.parts.empty()) << o.name;
      if (!IsStructure(o.class_id)) {
        EXPECT_GE(o.parts.size(), 2u) << o.name;
      }
      if (o.class_id == ToId(SemanticClass::kDoor)) ++doors;
      Eigen::AlignedBox3d box;
      for (const Part& p : o.parts) box.extend(PartBounds(p));
      if (o.class_id == ToId(SemanticClass::kWall)) {
        wall_top = std::max(wall_top, box.max().z());
        EXPECT_NEAR(box.max().z(), 2.6, 1e-9) << o.name;
        EXPECT_NEAR(box.min().z(), 0.0, 1e-9) << o.name;
      }
      if (!IsStructure(o.class_id)) {  // furniture stands on the floor
        EXPECT_NEAR(box.min().z(), 0.0, 1e-9) << o.name;
        EXPECT_LT(box.max().z(), 2.6) << o.name;
      }
    }
    EXPECT_NEAR(wall_top, 2.6, 1e-9);
    EXPECT_GE(doors, static_cast<int>(s.rooms.size()) - 1);
    // Budget for the renderer: a few thousand triangles, a few hundred parts.
    EXPECT_LE(s.numParts(), 400u);
    EXPECT_LE(SceneTriangles(s, 16).size(), 12000u);
  }
  for (int c = 1; c < kNumClasses; ++c)
    EXPECT_TRUE(seen.count(c)) << "no " << ClassName(c) << " in 10 houses";
}

// Ground-standing wall boxes on one line, sorted along it: every gap between neighbours is a
// doorway (with a lintel above it) or a room beyond a T junction, and none is narrower than a door.
TEST(HouseGenerator, DoorwaysAreAtLeastTheDoorWidth) {
  const HouseConfig config;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene s = Generate(seed);
    std::map<std::pair<int, long>, std::vector<Eigen::AlignedBox3d>> lines;
    std::vector<Eigen::AlignedBox3d> lintels;
    for (const SceneObject& o : s.objects) {
      if (o.class_id != ToId(SemanticClass::kWall)) continue;
      for (const Part& p : o.parts) {
        const Eigen::AlignedBox3d b = PartBounds(p);
        const Vector3d size = b.sizes();
        if (b.min().z() > 0.1) {
          EXPECT_NEAR(b.min().z(), config.door_height_m, 1e-9);
          lintels.push_back(b);
          continue;
        }
        const int axis = size.y() < size.x() ? 0 : 1;  // thin across, long along
        EXPECT_NEAR(size[1 - axis], config.wall_thickness_m, 1e-9);
        lines[{axis, std::lround(b.center()[1 - axis] * 1e6)}].push_back(b);
      }
    }
    int doorways = 0;
    for (auto& [key, boxes] : lines) {
      const int axis = key.first;
      std::sort(boxes.begin(), boxes.end(),
                [&](const auto& a, const auto& b) { return a.min()[axis] < b.min()[axis]; });
      for (std::size_t i = 1; i < boxes.size(); ++i) {
        const double gap = boxes[i].min()[axis] - boxes[i - 1].max()[axis];
        EXPECT_GE(gap, -1e-9) << "wall boxes overlap";
        if (gap < 1e-9) continue;
        EXPECT_GE(gap, 0.9);
        for (const Eigen::AlignedBox3d& l : lintels) {
          if (std::abs(l.min()[axis] - boxes[i - 1].max()[axis]) < 1e-9 &&
              std::abs(l.max()[axis] - boxes[i].min()[axis]) < 1e-9) {
            ++doorways;
            EXPECT_NEAR(gap, config.door_width_m, 1e-9);
          }
        }
      }
    }
    EXPECT_GE(doorways, static_cast<int>(s.rooms.size()) - 1);
    EXPECT_EQ(doorways, static_cast<int>(lintels.size()));
  }
}

TEST(HouseGenerator, FurnitureDoesNotOverlapAndStaysInItsRoom) {
  for (int seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene s = Generate(seed);
    std::vector<const SceneObject*> pieces;
    std::vector<std::vector<Eigen::Vector2d>> prints;
    for (const SceneObject& o : s.objects) {
      if (IsStructure(o.class_id) && o.class_id != ToId(SemanticClass::kDoor)) continue;
      pieces.push_back(&o);
      prints.push_back(Footprint(o));
    }
    ASSERT_GE(pieces.size(), 15u);
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      for (const Eigen::Vector2d& p : prints[i]) mean += p / prints[i].size();
      int inside = 0;
      for (const Room& r : s.rooms) {
        if ((mean.array() < r.min_m.array()).any() || (mean.array() > r.max_m.array()).any())
          continue;
        ++inside;
        for (const Eigen::Vector2d& p : prints[i]) {
          EXPECT_TRUE((p.array() >= r.min_m.array() - 1e-9).all() &&
                      (p.array() <= r.max_m.array() + 1e-9).all())
              << pieces[i]->name << " leaves " << r.name;
        }
      }
      EXPECT_EQ(inside, 1) << pieces[i]->name;
      for (std::size_t j = i + 1; j < pieces.size(); ++j) {
        EXPECT_GT(Separation(prints[i], prints[j]), 1e-6)
            << pieces[i]->name << " overlaps " << pieces[j]->name;
      }
    }
  }
}

TEST(HouseGenerator, EveryRoomIsReachableFromTheStartPose) {
  for (int seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene s = Generate(seed);
    const FreeSpaceGrid grid = BuildFreeSpaceGrid(s, 0.2);
    EXPECT_TRUE(grid.isFree({s.start_pose.x_m, s.start_pose.y_m}));
    const Room& first = s.rooms.front();
    EXPECT_GT(s.start_pose.x_m, first.min_m.x());
    EXPECT_LT(s.start_pose.x_m, first.max_m.x());
    EXPECT_GT(s.start_pose.y_m, first.min_m.y());
    EXPECT_LT(s.start_pose.y_m, first.max_m.y());
    EXPECT_TRUE(UnreachableRooms(s, grid).empty());
    // The generator keeps the clearance too: the rooms are reachable with radius + clearance.
    const HouseConfig config;
    EXPECT_TRUE(
        UnreachableRooms(s, BuildFreeSpaceGrid(s, config.robot_radius_m + config.clearance_m))
            .empty());
  }
}

TEST(HouseGenerator, TargetAreaIsRespected) {
  HouseConfig config;
  config.target_floor_area_m2 = 150.0;
  for (int seed = 1; seed <= 5; ++seed) {
    const Scene s = Generate(seed, config);
    EXPECT_NEAR(s.floor_area_m2, 150.0, 0.15 * 150.0) << "seed " << seed;
  }
}

TEST(HouseGenerator, HonoursRoomCountAndCeilingOptions) {
  HouseConfig config;
  config.min_rooms = config.max_rooms = 4;
  config.with_ceiling = false;
  config.target_floor_area_m2 = 80.0;
  const Scene s = Generate(3, config);
  EXPECT_EQ(s.rooms.size(), 4u);
  EXPECT_NEAR(s.floor_area_m2, 80.0, 12.0);
  for (const SceneObject& o : s.objects)
    EXPECT_NE(o.class_id, ToId(SemanticClass::kCeiling)) << o.name;
}

TEST(HouseGenerator, ValidateNamesTheBadField) {
  EXPECT_TRUE(HouseConfig().validate().ok());
  struct Case {
    const char* field;
    void (*mutate)(HouseConfig*);
  };
  const Case cases[] = {
      {"min_rooms", [](HouseConfig* c) { c->min_rooms = 0; }},
      {"max_rooms", [](HouseConfig* c) { c->max_rooms = 2; }},
      {"max_rooms", [](HouseConfig* c) { c->max_rooms = 13; }},
      {"min_floor_area_m2", [](HouseConfig* c) { c->min_floor_area_m2 = -1.0; }},
      {"max_floor_area_m2", [](HouseConfig* c) { c->max_floor_area_m2 = 50.0; }},
      {"max_floor_area_m2",
       [](HouseConfig* c) { c->min_floor_area_m2 = 10.0, c->max_floor_area_m2 = 20.0; }},
      {"target_floor_area_m2", [](HouseConfig* c) { c->target_floor_area_m2 = 400.0; }},
      {"target_floor_area_m2", [](HouseConfig* c) { c->target_floor_area_m2 = std::nan(""); }},
      {"door_width_m", [](HouseConfig* c) { c->door_width_m = 0.8; }},
      {"door_width_m", [](HouseConfig* c) { c->door_width_m = 2.5; }},
      {"door_width_m", [](HouseConfig* c) { c->clearance_m = 0.3; }},
      {"wall_height_m", [](HouseConfig* c) { c->wall_height_m = 2.1; }},
      {"door_height_m", [](HouseConfig* c) { c->door_height_m = 1.0; }},
      {"wall_thickness_m", [](HouseConfig* c) { c->wall_thickness_m = 0.0; }},
      {"robot_radius_m", [](HouseConfig* c) { c->robot_radius_m = 0.0; }},
      {"clearance_m", [](HouseConfig* c) { c->clearance_m = -0.1; }},
  };
  for (const Case& c : cases) {
    HouseConfig config;
    c.mutate(&config);
    const Status st = config.validate();
    EXPECT_FALSE(st.ok()) << c.field;
    EXPECT_NE(st.message().find(c.field), std::string::npos) << st.message();
    Scene s;
    EXPECT_FALSE(GenerateHouse(config, 1, &s).ok()) << c.field;
  }
}

}  // namespace
}  // namespace asu::sim
