// The house style switch: classic houses are exactly what they always were (a fingerprint per
// seed), varied houses are deterministic, meet the structural promises (ceiling heights, wall
// thickness, windows, columns, open doorways, reachability, budget) and do not give a class away
// by its colour.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <set>

#include "asu_sim/house_generator.h"
#include "asu_sim/navigability.h"
#include "asu_sim/scene_io.h"

namespace asu::sim {
namespace {

constexpr int kVariedSeeds = 20;

HouseConfig Varied() {
  HouseConfig c;
  c.style = HouseStyle::kVaried;
  return c;
}

Scene Generate(std::uint32_t seed, const HouseConfig& config) {
  Scene s;
  const Status st = GenerateHouse(config, seed, &s);
  EXPECT_TRUE(st.ok()) << "seed " << seed << ": " << st.message();
  return s;
}

// FNV-1a over everything a house is made of.
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
  void num(double v) { bytes(&v, sizeof v); }
};

std::uint64_t Fingerprint(const Scene& s) {
  Fnv f;
  f.num(s.floor_area_m2);
  f.num(s.wall_height_m);
  f.num(s.start_pose.x_m);
  f.num(s.start_pose.y_m);
  f.num(s.start_pose.yaw_rad);
  for (const SceneObject& o : s.objects) {
    f.num(o.class_id);
    f.bytes(o.name.data(), o.name.size());
    for (const Part& p : o.parts) {
      f.num(static_cast<int>(p.shape));
      for (int k = 0; k < 16; ++k) f.num(p.T_map_part.matrix().data()[k]);
      for (int k = 0; k < 3; ++k) f.num(p.size_m[k]);
      f.bytes(p.rgb.data(), 3);
      f.num(static_cast<int>(p.texture.pattern));
      f.num(p.texture.scale_m);
      f.num(p.texture.axis);
      f.bytes(p.texture.rgb2.data(), 3);
    }
  }
  return f.h;
}

bool IsStructure(ClassId c) {
  return c == ToId(SemanticClass::kWall) || c == ToId(SemanticClass::kFloor) ||
         c == ToId(SemanticClass::kCeiling) || c == ToId(SemanticClass::kDoor);
}

TEST(HouseStyle, NamesRoundTripAndUnknownNamesFail) {
  for (HouseStyle s : {HouseStyle::kClassic, HouseStyle::kVaried}) {
    HouseStyle back = s == HouseStyle::kClassic ? HouseStyle::kVaried : HouseStyle::kClassic;
    EXPECT_TRUE(HouseStyleFromName(HouseStyleName(s), &back));
    EXPECT_EQ(back, s);
  }
  EXPECT_STREQ(HouseStyleName(HouseStyle::kClassic), "classic");
  EXPECT_STREQ(HouseStyleName(HouseStyle::kVaried), "varied");
  HouseStyle s = HouseStyle::kVaried;
  EXPECT_FALSE(HouseStyleFromName("Varied", &s));
  EXPECT_FALSE(HouseStyleFromName("", &s));
  EXPECT_EQ(s, HouseStyle::kVaried);  // untouched on failure
  EXPECT_EQ(HouseConfig().style, HouseStyle::kClassic);
}

// The fingerprints of the classic houses before the style switch existed (checked then against
// scene files written by the previous generator, byte for byte): benchmarks and tests rely on them.
// Since wardrobes are labelled cabinet (as the class map and the PAL models name them), seeds 1,
// 42 and 99, which have one, print other values (before: 3708960262095919492,
// 6426293429635331461, 14149842856754014265); their geometry and colours are unchanged.
TEST(HouseStyle, ClassicHousesAreUnchanged) {
  const std::map<std::uint32_t, std::uint64_t> expected = {{1, 5340914691628169637ull},
                                                           {2, 13608531201090131217ull},
                                                           {42, 14353290570386774655ull},
                                                           {99, 14565023514877848010ull}};
  for (const auto& [seed, fingerprint] : expected) {
    const Scene s = Generate(seed, HouseConfig());
    EXPECT_EQ(Fingerprint(s), fingerprint) << "seed " << seed;
    for (const SceneObject& o : s.objects) {
      for (const Part& p : o.parts) ASSERT_EQ(p.texture.pattern, TexturePattern::kNone);
    }
  }
}

TEST(HouseStyle, VariedIsDeterministicAndDiffersFromClassic) {
  for (std::uint32_t seed : {3u, 17u}) {
    const Scene a = Generate(seed, Varied()), b = Generate(seed, Varied());
    EXPECT_EQ(Fingerprint(a), Fingerprint(b)) << "seed " << seed;
    EXPECT_NE(Fingerprint(a), Fingerprint(Generate(seed, HouseConfig()))) << "seed " << seed;
  }
  EXPECT_NE(Fingerprint(Generate(3, Varied())), Fingerprint(Generate(4, Varied())));
}

TEST(HouseStyle, VariedScenesRoundTripThroughSceneFiles) {
  const Scene s = Generate(5, Varied());
  const std::string path = ::testing::TempDir() + "/varied_house_5.yaml";
  ASSERT_TRUE(SaveScene(s, path).ok());
  Scene back;
  ASSERT_TRUE(LoadScene(path, &back).ok());
  ASSERT_EQ(back.objects.size(), s.objects.size());
  int textured = 0;
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    ASSERT_EQ(back.objects[i].parts.size(), s.objects[i].parts.size());
    for (std::size_t k = 0; k < s.objects[i].parts.size(); ++k) {
      const Texture &a = s.objects[i].parts[k].texture, &b = back.objects[i].parts[k].texture;
      EXPECT_EQ(a.pattern, b.pattern);
      EXPECT_DOUBLE_EQ(a.scale_m, b.scale_m);
      EXPECT_EQ(a.axis, b.axis);
      EXPECT_EQ(a.rgb2, b.rgb2);
      textured += a.pattern != TexturePattern::kNone;
    }
  }
  EXPECT_GT(textured, 10);
  std::remove(path.c_str());
}

// What the varied houses are promised to hold, per house and over 20 houses.
TEST(HouseStyle, VariedHousesMeetTheirSpecification) {
  const HouseConfig config = Varied();
  std::set<long> heights_cm;
  int windows = 0, pictures = 0, columns = 0, doors = 0, openings = 0, wide_openings = 0, screens = 0;
  int textured = 0;
  std::set<ClassId> seen;
  for (int seed = 1; seed <= kVariedSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene s = Generate(seed, config);
    const double h = s.wall_height_m;
    EXPECT_GE(h, 2.3);
    EXPECT_LE(h, 3.2);
    heights_cm.insert(std::lround(100 * h));
    EXPECT_LE(s.numParts(), 400u);
    EXPECT_LE(SceneTriangles(s, 16).size(), 12000u);
    std::map<std::pair<int, long>, std::vector<Eigen::AlignedBox3d>> lines;
    double thickness = -1.0;
    for (const SceneObject& o : s.objects) {
      seen.insert(o.class_id);
      Eigen::AlignedBox3d box;
      for (const Part& p : o.parts) {
        box.extend(PartBounds(p));
        textured += p.texture.pattern != TexturePattern::kNone;
      }
      doors += o.class_id == ToId(SemanticClass::kDoor);
      if (o.class_id == ToId(SemanticClass::kTelevision) && box.min().z() > 0.5) ++screens;
      if (o.class_id == ToId(SemanticClass::kCeiling)) EXPECT_NEAR(box.min().z(), h, 1e-9);
      if (!IsStructure(o.class_id)) {
        EXPECT_LT(box.max().z(), h) << o.name;
        if (box.min().z() > 0.3) {
          EXPECT_EQ(o.class_id, ToId(SemanticClass::kTelevision)) << o.name << " floats";
        } else {
          EXPECT_NEAR(box.min().z(), 0.0, 1e-9) << o.name;
        }
      }
      if (o.class_id != ToId(SemanticClass::kWall)) continue;
      EXPECT_NEAR(box.max().z(), h, 1e-9) << o.name;
      if (o.parts.size() == 1) {  // a free-standing column, inside a room
        const Eigen::Vector2d c = box.center().head<2>();
        for (const Room& r : s.rooms) {
          columns += (c.array() > r.min_m.array() + 0.9).all() &&
                     (c.array() < r.max_m.array() - 0.9).all();
        }
        continue;
      }
      std::set<long> centrelines;  // of the run's ground-standing boxes, across the run
      for (const Part& p : o.parts) {
        const Eigen::AlignedBox3d b = PartBounds(p);
        const int axis = b.sizes().y() < b.sizes().x() ? 0 : 1;
        if (b.min().z() < 0.1) centrelines.insert(std::lround(b.center()[1 - axis] * 1e6));
      }
      for (const Part& p : o.parts) {
        const Eigen::AlignedBox3d b = PartBounds(p);
        const Vector3d size = b.sizes();
        if (b.min().z() > 0.2 && b.max().z() < h - 1e-6) {
          const int axis = size.y() < size.x() ? 0 : 1;
          // Window frames and panes sit on the wall's centreline (two parts per window);
          // pictures hang on a face, above the robot.
          if (centrelines.count(std::lround(b.center()[1 - axis] * 1e6))) {
            ++windows;
          } else {
            ++pictures;
            EXPECT_GE(b.min().z(), 1.25 - 1e-9) << o.name;
          }
          continue;
        }
        if (b.min().z() > 0.1) continue;  // a lintel or the wall above a window
        const int axis = size.y() < size.x() ? 0 : 1;
        if (thickness < 0.0) thickness = size[1 - axis];
        EXPECT_NEAR(size[1 - axis], thickness, 1e-9) << o.name;
        lines[{axis, std::lround(b.center()[1 - axis] * 1e6)}].push_back(b);
      }
    }
    EXPECT_GE(thickness, 0.08);
    EXPECT_LE(thickness, 0.25);
    int house_openings = 0;
    for (auto& [key, boxes] : lines) {
      const int axis = key.first;
      std::sort(boxes.begin(), boxes.end(),
                [&](const auto& a, const auto& b) { return a.min()[axis] < b.min()[axis]; });
      for (std::size_t i = 1; i < boxes.size(); ++i) {
        const double gap = boxes[i].min()[axis] - boxes[i - 1].max()[axis];
        EXPECT_GE(gap, -1e-9) << "wall boxes overlap";
        if (gap < 0.5) continue;  // a window's lower wall, or a T junction
        EXPECT_GE(gap, 0.9);
        ++house_openings;
        wide_openings += gap >= 2.0 - 1e-9;
      }
    }
    EXPECT_GE(house_openings, static_cast<int>(s.rooms.size()) - 1);
    openings += house_openings;

    const FreeSpaceGrid grid =
        BuildFreeSpaceGrid(s, config.robot_radius_m + config.clearance_m);
    EXPECT_TRUE(grid.isFree({s.start_pose.x_m, s.start_pose.y_m}));
    EXPECT_TRUE(UnreachableRooms(s, grid).empty());
  }
  std::printf("%d varied houses: %d window parts, %d picture parts, %d columns, %d doors for %d "
              "openings (%d of 2 m or more), %d desk screens, %d textured parts\n",
              kVariedSeeds, windows, pictures, columns, doors, openings, wide_openings, screens,
              textured);
  EXPECT_GE(heights_cm.size(), 15u);  // spread over the range, not a few values
  EXPECT_GT(windows, 2 * kVariedSeeds);
  EXPECT_GT(pictures, kVariedSeeds);
  EXPECT_GE(columns, 3);
  EXPECT_LT(doors, openings - 5);  // doorways without doors, and open-plan openings
  EXPECT_GE(wide_openings, 3);
  EXPECT_GE(screens, 3);
  EXPECT_GT(textured, 20 * kVariedSeeds);
  for (int c = 1; c < kNumClasses; ++c) {
    EXPECT_TRUE(seen.count(c)) << "no " << ClassName(c) << " in the varied houses";
  }
}

// How much better than always guessing the commonest class a part's class is told by its colour
// alone: the majority class of its colour bin (8 x 8 x 8 bins) in houses 1-10, scored on 11-20.
double ColourInformation(const HouseConfig& config) {
  auto bin_of = [](const Rgb& c) { return (c[0] / 32) * 64 + (c[1] / 32) * 8 + c[2] / 32; };
  std::map<int, std::map<ClassId, int>> bins;
  std::map<ClassId, int> classes;
  for (int seed = 1; seed <= 10; ++seed) {
    for (const SceneObject& o : Generate(seed, config).objects) {
      for (const Part& p : o.parts) {
        ++bins[bin_of(p.rgb)][o.class_id];
        ++classes[o.class_id];
      }
    }
  }
  auto majority = [](const std::map<ClassId, int>& counts) {
    ClassId best = 0;
    int most = -1;
    for (const auto& [c, n] : counts) {
      if (n > most) most = n, best = c;
    }
    return best;
  };
  const ClassId commonest = majority(classes);
  int right = 0, right_commonest = 0, total = 0;
  for (int seed = 11; seed <= 20; ++seed) {
    for (const SceneObject& o : Generate(seed, config).objects) {
      for (const Part& p : o.parts) {
        const auto it = bins.find(bin_of(p.rgb));
        right += (it == bins.end() ? commonest : majority(it->second)) == o.class_id;
        right_commonest += commonest == o.class_id;
        ++total;
      }
    }
  }
  return static_cast<double>(right - right_commonest) / total;
}

TEST(HouseStyle, VariedColoursSayLittleAboutTheClass) {
  const double classic = ColourInformation(HouseConfig());
  const double varied = ColourInformation(Varied());
  std::printf("colour-bin accuracy over the commonest class: classic %.3f, varied %.3f\n", classic,
              varied);
  EXPECT_LT(varied, 0.5 * classic);
  EXPECT_LT(varied, 0.05);
}

}  // namespace
}  // namespace asu::sim
