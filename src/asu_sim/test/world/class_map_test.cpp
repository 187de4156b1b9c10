#include "asu_sim/class_map.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>

namespace asu::sim {
namespace {

namespace fs = std::filesystem;

class ClassMapFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir() + "asu_class_map_XXXXXX";
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path) << text;
    return path;
  }

  std::string dir_;
};

ClassId Id(SemanticClass c) { return ToId(c); }

TEST(GlobMatchTest, StarsQuestionMarksAndCase) {
  EXPECT_TRUE(GlobMatch("*Chair*", "aws_robomaker_retail_ChairB_01"));
  EXPECT_TRUE(GlobMatch("*chair*", "CHAIR"));
  EXPECT_TRUE(GlobMatch("*", ""));
  EXPECT_TRUE(GlobMatch("a*b*c", "aXXbYYc"));
  EXPECT_TRUE(GlobMatch("a*b*c", "abbbc"));
  EXPECT_TRUE(GlobMatch("Book?_*", "BookE_01_001"));
  EXPECT_TRUE(GlobMatch("**x", "x"));
  EXPECT_FALSE(GlobMatch("Book?_*", "Bookshelf_01"));
  EXPECT_FALSE(GlobMatch("a*b*c", "aXXbYY"));
  EXPECT_FALSE(GlobMatch("chair", "chairs"));
  EXPECT_FALSE(GlobMatch("?", ""));
  EXPECT_FALSE(GlobMatch("", "a"));
  EXPECT_TRUE(GlobMatch("", ""));
}

TEST(ClassMapTest, FirstMatchingRuleWinsThenDefault) {
  ClassMap map;
  map.addRule("*Bookshelf*", Id(SemanticClass::kBookshelf));
  map.addRule("*Book*", Id(SemanticClass::kOtherFurniture));
  map.addRule("*shelf*", Id(SemanticClass::kCabinet));
  map.setDefault(false, Id(SemanticClass::kTable));
  ClassId id = 0;
  ASSERT_TRUE(map.classify("BookshelfB_01_003", &id));
  EXPECT_EQ(id, Id(SemanticClass::kBookshelf));
  ASSERT_TRUE(map.classify("BookE_01_001", &id));
  EXPECT_EQ(id, Id(SemanticClass::kOtherFurniture));
  ASSERT_TRUE(map.classify("wall_shelf", &id));
  EXPECT_EQ(id, Id(SemanticClass::kCabinet));
  ASSERT_TRUE(map.classify("mystery", &id));
  EXPECT_EQ(id, Id(SemanticClass::kTable));
  EXPECT_FALSE(map.matchRule("mystery", &id));

  map.setDefault(true, 0);
  EXPECT_FALSE(map.classify("mystery", &id));
  EXPECT_TRUE(map.classify("BookshelfA", &id));
}

TEST_F(ClassMapFileTest, LoadsRulesInFileOrder) {
  const std::string path = write("map.yaml",
                                 "version: 1\n"
                                 "default: skip\n"
                                 "rules:\n"
                                 "  - {pattern: \"*sofa*\", class: sofa}\n"
                                 "  - pattern: \"*a*\"\n"
                                 "    class: Night-Stand\n");
  ClassMap map;
  const Status s = ClassMap::Load(path, &map);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(map.rules().size(), 2u);
  EXPECT_EQ(map.rules()[0].pattern, "*sofa*");
  EXPECT_EQ(map.rules()[1].class_id, Id(SemanticClass::kNightStand));
  EXPECT_TRUE(map.defaultSkip());
  ClassId id = 0;
  ASSERT_TRUE(map.classify("big_sofa", &id));
  EXPECT_EQ(id, Id(SemanticClass::kSofa));
  EXPECT_FALSE(map.classify("xyz", &id));
}

// Each bad file must fail with the file name and the line of the offending entry.
TEST_F(ClassMapFileTest, ErrorsNameFileAndLine) {
  struct Case {
    std::string text;
    std::string line;   // ":N:" expected in the message
    std::string words;  // expected in the message
  };
  const std::vector<Case> cases = {
      {"version: 1\ndefault: chair\nrules:\n  - {pattern: a, class: chair}\n  - {pattern: b, "
       "class: "
       "spaceship}\n",
       ":5:", "unknown class 'spaceship'"},
      {"version: 1\ndefault: chair\nrules:\n  - {pattern: a, clas: chair}\n",
       ":4:", "unknown key 'clas'"},
      {"version: 1\ndefault: chair\nrules:\n  - {pattern: a}\n", ":4:", "missing 'class'"},
      {"version: 1\ndefault: unlabeled\nrules: []\n", ":2:", "not an object class"},
      {"version: 2\ndefault: chair\nrules: []\n", ":1:", "unsupported version"},
      {"version: 1\ndefault: chair\nrules: {a: b}\n", ":3:", "must be a list"},
      {"version: 1\ndefault: chair\nrules:\n  - {pattern: [a, b, class: chair}\n",
       ":4:", "YAML syntax"},
      {"version: 1\ndefault: chair\nextra: 3\nrules: []\n", ":3:", "unknown key 'extra'"},
      {"version: 1\nrules: []\n", ":1:", "missing 'default'"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string path = write("bad" + std::to_string(i) + ".yaml", cases[i].text);
    ClassMap map;
    map.addRule("keep", Id(SemanticClass::kChair));
    const Status s = ClassMap::Load(path, &map);
    ASSERT_FALSE(s.ok()) << "case " << i;
    EXPECT_NE(s.message().find(path + cases[i].line), std::string::npos) << s.message();
    EXPECT_NE(s.message().find(cases[i].words), std::string::npos) << s.message();
    ASSERT_EQ(map.rules().size(), 1u) << "a failed load must leave the map alone";
  }
}

TEST_F(ClassMapFileTest, MissingFileIsAnError) {
  ClassMap map;
  const Status s = ClassMap::Load(dir_ + "/absent.yaml", &map);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("absent.yaml"), std::string::npos);
}

// The shipped map classifies the bookstore's models and generic furniture names.
TEST(ShippedClassMapTest, ClassifiesBookstoreAndGenericNames) {
  ClassMap map;
  const Status s = ClassMap::Load(ASU_SIM_CONFIG_DIR "/class_map.yaml", &map);
  ASSERT_TRUE(s.ok()) << s.message();
  const std::vector<std::pair<std::string, SemanticClass>> expected = {
      {"ChairB_01_001", SemanticClass::kChair},
      {"DeskA_01_002", SemanticClass::kDesk},
      {"InfoDesk_01_001", SemanticClass::kDesk},
      {"BookshelfA_01_003", SemanticClass::kBookshelf},
      {"BookE_01_012", SemanticClass::kOtherFurniture},
      {"TabletB_01_004", SemanticClass::kOtherFurniture},  // not a table
      {"RetailShopWall_01_001", SemanticClass::kWall},
      {"RetailShopFloor_01_001", SemanticClass::kFloor},
      {"RetailShopCeiling_01_001", SemanticClass::kCeiling},
      {"DoorB_01_001", SemanticClass::kDoor},
      {"LightA_01_004", SemanticClass::kLamp},
      {"Computer_01_001", SemanticClass::kTelevision},
      {"aws_robomaker_retail_ChairB_01", SemanticClass::kChair},
      {"office_chair", SemanticClass::kChair},
      {"Couch_2", SemanticClass::kSofa},
      {"kitchen_table", SemanticClass::kTable},
      {"bed_double", SemanticClass::kBed},
      {"nightstand_left", SemanticClass::kNightStand},
      {"filing_cabinet", SemanticClass::kCabinet},
      {"potted_plant", SemanticClass::kPlant},
      {"floor_lamp", SemanticClass::kLamp},  // furniture words precede structure words
      {"wall_cabinet", SemanticClass::kCabinet},
      {"kitchen_wall", SemanticClass::kWall},
      {"floor_tiles", SemanticClass::kFloor},
      {"lcd_monitor", SemanticClass::kTelevision},
      {"front_door", SemanticClass::kDoor},
      {"mystery_object", SemanticClass::kOtherFurniture},
  };
  for (const auto& [name, cls] : expected) {
    ClassId id = 0;
    ASSERT_TRUE(map.classify(name, &id)) << name;
    EXPECT_STREQ(ClassName(id), ClassName(ToId(cls))) << name;
  }
}

// Common furniture names as Gazebo worlds spell them (snake_case, CamelCase, vendor prefixes),
// including the compounds whose order matters, and the 26 PAL model folders with the classes
// their SOURCE.md (../shared/models/pal_furniture) lists.
TEST(ShippedClassMapTest, ClassifiesCommonFurnitureNames) {
  ClassMap map;
  const Status s = ClassMap::Load(ASU_SIM_CONFIG_DIR "/class_map.yaml", &map);
  ASSERT_TRUE(s.ok()) << s.message();
  using C = SemanticClass;
  const std::vector<std::pair<std::string, SemanticClass>> expected = {
      // PAL furniture, all 26.
      {"arm_chair", C::kSofa}, {"goetz_sofa", C::kSofa}, {"sofa", C::kSofa},
      {"dining_chair", C::kChair}, {"kitchen_chair", C::kChair},
      {"ikea_ektorp_chair", C::kChair}, {"ikea_folke_chair", C::kChair},
      {"ikea_harry_chair", C::kChair}, {"ikea_stefan_chair", C::kChair},
      {"ikea_urban_chair", C::kChair}, {"bench", C::kChair},
      {"kitchen_table", C::kTable}, {"macrolink_small_table", C::kTable},
      {"macrolink_table", C::kTable}, {"reemc_table", C::kTable}, {"reviews_table", C::kTable},
      {"table_0m8", C::kTable}, {"table_1m", C::kTable},
      {"closet", C::kCabinet}, {"wardrobe", C::kCabinet}, {"sideboard", C::kCabinet},
      {"reemc_cabinet", C::kCabinet}, {"reemc_bookshelf", C::kBookshelf},
      {"floor_lamp", C::kLamp}, {"lamp", C::kLamp}, {"tv", C::kTelevision},
      // Seating: upholstered arm chairs are sofas, whatever the separator.
      {"Armchair_01", C::kSofa}, {"aws_robomaker_residential_Armchair_01", C::kSofa},
      {"arm-chair", C::kSofa}, {"arm chair", C::kSofa}, {"recliner", C::kSofa},
      {"SofaC_01", C::kSofa}, {"loveseat_2", C::kSofa}, {"sofa_bed", C::kSofa},
      {"bar_stool", C::kChair}, {"garden_bench", C::kChair}, {"office_chair", C::kChair},
      {"ChairA_01", C::kChair}, {"workbench", C::kTable},
      // Tables and desks.
      {"coffee_table", C::kTable}, {"CoffeeTable_01", C::kTable}, {"side_table", C::kTable},
      {"end_table", C::kTable}, {"dining_table_6", C::kTable}, {"desk_2", C::kDesk},
      {"computer_desk", C::kDesk}, {"bedside_table", C::kNightStand},
      {"NightStand_01", C::kNightStand}, {"nightstand", C::kNightStand},
      // Storage.
      {"refrigerator", C::kCabinet}, {"Refrigerator_01", C::kCabinet}, {"fridge", C::kCabinet},
      {"wardrobe_2", C::kCabinet}, {"Wardrobe_01", C::kCabinet}, {"closet_door", C::kCabinet},
      {"dresser", C::kOtherFurniture}, {"chest_of_drawers", C::kOtherFurniture},
      {"KitchenCabinet_01", C::kCabinet}, {"TVCabinet_01", C::kCabinet},
      {"tv_stand", C::kCabinet}, {"kitchen_counter", C::kCabinet},
      {"CookingBench_01", C::kCabinet},
      {"shelf", C::kBookshelf}, {"Shelf_01", C::kBookshelf}, {"wall_shelves", C::kBookshelf},
      {"shoe_rack", C::kBookshelf}, {"ShoeRack_01", C::kBookshelf}, {"bookcase", C::kBookshelf},
      {"coat_rack", C::kOtherFurniture}, {"wall_rack", C::kOtherFurniture},
      // Lamps: the lamp wins over the furniture it stands on.
      {"desk_lamp", C::kLamp}, {"DeskLamp_01", C::kLamp}, {"table_lamp", C::kLamp},
      {"ceiling_light", C::kLamp}, {"LightB_01", C::kLamp}, {"chandelier", C::kLamp},
      // Plants, screens.
      {"potted_plant", C::kPlant}, {"flower_pot", C::kPlant}, {"ficus_tree", C::kPlant},
      {"flowerbed", C::kPlant}, {"TV_01", C::kTelevision}, {"computer_monitor", C::kTelevision},
      {"flat_screen", C::kTelevision},
      // Floor coverings and window dressing.
      {"carpet", C::kFloor}, {"Carpet_01", C::kFloor}, {"living_room_rug", C::kFloor},
      {"doormat", C::kFloor}, {"curtain", C::kWall}, {"Curtain_01", C::kWall},
      {"window_blinds", C::kWall}, {"window", C::kWall},
      // Structure, and "bed" last so that bedroom structure stays structure.
      {"FoldingDoor_01", C::kDoor}, {"front_door", C::kDoor}, {"RoomWall_01", C::kWall},
      {"bedroom_wall", C::kWall}, {"bedroom_door", C::kDoor}, {"bedroom_floor", C::kFloor},
      {"bedroom_lamp", C::kLamp}, {"Bed_01", C::kBed}, {"double_bed", C::kBed},
      {"bunkbed", C::kBed}, {"ground_plane", C::kFloor},
      // Nothing matches: the default.
      {"trash_can", C::kOtherFurniture}, {"Dumbbell_01", C::kOtherFurniture},
  };
  for (const auto& [name, cls] : expected) {
    ClassId id = 0;
    ASSERT_TRUE(map.classify(name, &id)) << name;
    EXPECT_STREQ(ClassName(id), ClassName(ToId(cls))) << name;
  }
}

}  // namespace
}  // namespace asu::sim
