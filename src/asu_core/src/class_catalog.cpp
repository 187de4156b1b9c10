#include "asu_core/class_catalog.h"

#include <cctype>

namespace asu {

const std::array<ClassInfo, kNumClasses>& ClassCatalog() {
  // NYU40 ids: wall 1, floor 2, cabinet 3, bed 4, chair 5, sofa 6, table 7, door 8, bookshelf 10,
  // desk 14, ceiling 22, television 25, night stand 32, lamp 35, otherfurniture 39, otherprop 40.
  static const std::array<ClassInfo, kNumClasses> kCatalog = {{
      {0, "unlabeled", 0, {0, 0, 0}},
      {1, "wall", 1, {174, 199, 232}},
      {2, "floor", 2, {152, 223, 138}},
      {3, "ceiling", 22, {200, 200, 200}},
      {4, "door", 8, {214, 39, 40}},
      {5, "bed", 4, {255, 187, 120}},
      {6, "chair", 5, {188, 189, 34}},
      {7, "sofa", 6, {140, 86, 75}},
      {8, "table", 7, {255, 152, 150}},
      {9, "desk", 14, {247, 182, 210}},
      {10, "cabinet", 3, {31, 119, 180}},
      {11, "bookshelf", 10, {148, 103, 189}},
      {12, "television", 25, {23, 190, 207}},
      {13, "lamp", 35, {219, 219, 141}},
      {14, "plant", 40, {44, 160, 44}},
      {15, "night_stand", 32, {112, 128, 144}},
      {16, "other_furniture", 39, {82, 84, 163}},
  }};
  return kCatalog;
}

const ClassInfo& ClassInfoOf(ClassId id) { return ClassCatalog().at(id); }

const char* ClassName(ClassId id) {
  return id < kNumClasses ? ClassCatalog()[id].name : "invalid";
}

bool ClassIdFromName(const std::string& name, ClassId* id) {
  std::string key;
  for (char c : name) {
    key += (c == '-' || c == ' ') ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  if (key == "tv") key = "television";
  if (key == "nightstand") key = "night_stand";
  for (const ClassInfo& info : ClassCatalog()) {
    if (key == info.name) {
      *id = info.id;
      return true;
    }
  }
  return false;
}

}  // namespace asu
