#include "asu_core/class_catalog.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace asu {

TEST(ClassCatalog, IdsAreContiguousAndNamesUnique) {
  std::set<std::string> names;
  for (int i = 0; i < kNumClasses; ++i) {
    EXPECT_EQ(ClassCatalog()[i].id, i);
    EXPECT_TRUE(names.insert(ClassCatalog()[i].name).second) << ClassCatalog()[i].name;
  }
  EXPECT_STREQ(ClassName(ToId(SemanticClass::kChair)), "chair");
  EXPECT_STREQ(ClassName(999), "invalid");
}

TEST(ClassCatalog, LooksUpNamesLeniently) {
  ClassId id = 0;
  ASSERT_TRUE(ClassIdFromName("Night-Stand", &id));
  EXPECT_EQ(id, ToId(SemanticClass::kNightStand));
  ASSERT_TRUE(ClassIdFromName("tv", &id));
  EXPECT_EQ(id, ToId(SemanticClass::kTelevision));
  EXPECT_FALSE(ClassIdFromName("spaceship", &id));
}

}  // namespace asu
