// The varied-style furniture models (internal to the generator): every model, over many draws,
// stands on the floor, stays inside its footprint (what placement relies on), stays below the
// lowest varied ceiling, keeps its class, and varies its part structure.
#include <gtest/gtest.h>

#include <functional>
#include <set>

#include "../../src/scene/furniture_varied.h"

namespace asu::sim::house {
namespace {

struct Builder {
  const char* name;
  SemanticClass expected;
  std::function<FurnitureModel(Rng*)> make;
};

std::vector<Builder> Builders() {
  return {
      {"dining_chair", SemanticClass::kChair, [](Rng* r) { return MakeDiningChair(r); }},
      {"office_chair", SemanticClass::kChair, [](Rng* r) { return MakeOfficeChair(r); }},
      {"armchair", SemanticClass::kChair, [](Rng* r) { return MakeArmchair(r); }},
      {"dining_table", SemanticClass::kTable, [](Rng* r) { return MakeDiningTable(r, 2.0); }},
      {"coffee_table", SemanticClass::kTable, [](Rng* r) { return MakeCoffeeTable(r); }},
      {"desk", SemanticClass::kDesk, [](Rng* r) { return MakeDesk(r); }},
      {"bed", SemanticClass::kBed, [](Rng* r) { return MakeBed(r, 1.8); }},
      {"sofa", SemanticClass::kSofa, [](Rng* r) { return MakeSofa(r, 2.4); }},
      {"kitchen_counter", SemanticClass::kCabinet,
       [](Rng* r) { return MakeKitchenCounter(r, 2.5); }},
      {"sideboard", SemanticClass::kCabinet, [](Rng* r) { return MakeSideboard(r); }},
      {"filing_cabinet", SemanticClass::kCabinet, [](Rng* r) { return MakeFilingCabinet(r); }},
      {"bookshelf", SemanticClass::kBookshelf, [](Rng* r) { return MakeBookshelf(r); }},
      {"television", SemanticClass::kTelevision, [](Rng* r) { return MakeTelevision(r); }},
      {"floor_lamp", SemanticClass::kLamp, [](Rng* r) { return MakeFloorLamp(r); }},
      {"plant", SemanticClass::kPlant, [](Rng* r) { return MakePlant(r); }},
      {"night_stand", SemanticClass::kNightStand, [](Rng* r) { return MakeNightStand(r); }},
      {"wardrobe", SemanticClass::kCabinet, [](Rng* r) { return MakeWardrobe(r); }},
      {"dresser", SemanticClass::kOtherFurniture, [](Rng* r) { return MakeDresser(r); }},
  };
}

TEST(FurnitureVaried, ModelsStandInsideTheirFootprintsAndVary) {
  for (const Builder& b : Builders()) {
    SCOPED_TRACE(b.name);
    std::set<std::size_t> part_counts;
    std::set<std::uint32_t> colours;
    Rng rng(7, HouseStyle::kVaried);
    for (int draw = 0; draw < 200; ++draw) {
      const FurnitureModel m = b.make(&rng);
      ASSERT_EQ(m.semantic_class, b.expected);
      ASSERT_GE(m.parts.size(), 2u);
      ASSERT_GT(m.half_m.minCoeff(), 0.0);
      part_counts.insert(m.parts.size());
      Eigen::AlignedBox3d all;
      for (const Part& p : m.parts) {
        const Eigen::AlignedBox3d box = PartBounds(p);
        all.extend(box);
        colours.insert(p.rgb[0] << 16 | p.rgb[1] << 8 | p.rgb[2]);
        ASSERT_TRUE((box.min().head<2>().array() >= -m.half_m.array() - 1e-9).all() &&
                    (box.max().head<2>().array() <= m.half_m.array() + 1e-9).all())
            << "a part leaves the footprint, draw " << draw;
        ASSERT_GE(box.min().z(), -1e-9) << "draw " << draw;
      }
      ASSERT_NEAR(all.min().z(), 0.0, 1e-9) << "does not stand on the floor, draw " << draw;
      ASSERT_LT(all.max().z(), 2.3) << "draw " << draw;
    }
    EXPECT_GE(part_counts.size(), 2u) << "one part structure only";
    // Televisions are mostly black, as they are in the world; the rest draw wide colours.
    EXPECT_GE(colours.size(), b.expected == SemanticClass::kTelevision ? 20u : 100u);
  }
}

TEST(FurnitureVaried, ClassicModelsAreUntouchedByTheVariedBuilders) {
  // The same seed in the classic style draws the classic model (no wide colours): the classic
  // dining chair's wood is one of six wood tones moved by at most 12 per channel.
  Rng rng(7);
  const FurnitureModel chair = MakeDiningChair(&rng);
  const Rgb leg = chair.parts[1].rgb;
  bool near_wood = false;
  for (const Rgb& w : WoodPalette()) {
    near_wood = near_wood || (std::abs(leg[0] - w[0]) <= 12 && std::abs(leg[1] - w[1]) <= 12 &&
                              std::abs(leg[2] - w[2]) <= 12);
  }
  EXPECT_TRUE(near_wood);
  EXPECT_EQ(chair.parts.size(), 6u);  // seat, four legs, back
}

TEST(FurnitureVaried, ClutterStaysOnItsSurface) {
  Rng rng(3, HouseStyle::kVaried);
  for (int draw = 0; draw < 300; ++draw) {
    std::vector<Part> items;
    AddClutter(0.2, -0.1, 0.75, 0.8, 0.4, 0.35, 3, &rng, &items);
    for (const Part& p : items) {
      const Eigen::AlignedBox3d box = PartBounds(p);
      ASSERT_GE(box.min().x(), 0.2 - 0.4 - 1e-9);
      ASSERT_LE(box.max().x(), 0.2 + 0.4 + 1e-9);
      ASSERT_GE(box.min().y(), -0.1 - 0.2 - 1e-9);
      ASSERT_LE(box.max().y(), -0.1 + 0.2 + 1e-9);
      ASSERT_GE(box.min().z(), 0.75 - 1e-9);
      ASSERT_LE(box.max().z(), 0.75 + 0.35 + 1e-9);
    }
  }
}

}  // namespace
}  // namespace asu::sim::house
