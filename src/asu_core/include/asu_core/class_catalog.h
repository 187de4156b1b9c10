// The one class catalog shared by every ASU package: compact ids 0..kNumClasses-1 (what the
// network predicts and what label images carry), each named after an NYU40 category, with its
// NYU40 id and a display colour. Id 0 is "unlabeled" (void): nothing observed or no class.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace asu {

using ClassId = std::uint16_t;
using InstanceId = std::uint16_t;

enum class SemanticClass : ClassId {
  kUnlabeled = 0,
  kWall = 1,
  kFloor = 2,
  kCeiling = 3,
  kDoor = 4,
  kBed = 5,
  kChair = 6,
  kSofa = 7,
  kTable = 8,
  kDesk = 9,
  kCabinet = 10,
  kBookshelf = 11,
  kTelevision = 12,
  kLamp = 13,
  kPlant = 14,
  kNightStand = 15,
  kOtherFurniture = 16,
};

constexpr int kNumClasses = 17;

struct ClassInfo {
  ClassId id;
  const char* name;  // snake_case, unique; used in files and on the command line
  int nyu40_id;      // NYU40 category id (0 for unlabeled)
  std::array<std::uint8_t, 3> rgb;  // display colour
};

// All classes, indexed by id.
const std::array<ClassInfo, kNumClasses>& ClassCatalog();

inline ClassId ToId(SemanticClass c) { return static_cast<ClassId>(c); }
const ClassInfo& ClassInfoOf(ClassId id);  // id must be < kNumClasses
const char* ClassName(ClassId id);         // "invalid" for ids out of range
// Looks a class up by name (case-insensitive, '-' or ' ' accepted for '_'); false when unknown.
bool ClassIdFromName(const std::string& name, ClassId* id);

}  // namespace asu
