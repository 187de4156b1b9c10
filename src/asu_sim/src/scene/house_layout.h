// Internal to the house generator: the stages GenerateHouse runs in order (layout, structure,
// furniture) and the data they pass on.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "asu_core/status.h"
#include "asu_sim/house_generator.h"
#include "furniture.h"

namespace asu::sim::house {

// Rooms this small or large on average make the layout search give up, so the generator picks
// the number of rooms (and validate() the area bounds) to keep the average between them.
constexpr double kMinMeanRoomAreaM2 = 9.0;
constexpr double kMaxMeanRoomAreaM2 = 85.0;
constexpr double kMinRoomSideM = 2.5;       // interior, wall face to wall face
constexpr double kDoorCornerMarginM = 0.2;  // from a doorway to the end of its shared wall
constexpr double kRobotHeightM = 1.2;       // the height band kept free for the robot

enum class RoomType { kLivingRoom, kKitchen, kBedroom, kOffice };

struct LayoutRoom {
  Eigen::AlignedBox2d centreline_m;  // on the wall centrelines
  Eigen::AlignedBox2d interior_m;    // between the wall faces
  RoomType type = RoomType::kLivingRoom;
  std::string name;
};

// A doorway in the wall between two rooms. axis 0: that wall runs along x at y = line_m;
// axis 1: it runs along y at x = line_m. The opening spans [lo_m, hi_m] along the wall.
struct Doorway {
  int room_a = 0, room_b = 0;
  int axis = 0;
  double line_m = 0.0, lo_m = 0.0, hi_m = 0.0;
  // Varied style only (classic doorways keep these defaults): an opening without a door leaf,
  // and the top of the opening (< 0: the config's door height; >= the wall height: no lintel).
  bool has_leaf = true;
  double top_m = -1.0;

  Eigen::Vector2d centre() const;
  // +1 when the room lies on the side of larger coordinates across the wall, else -1.
  int sideOf(const LayoutRoom& room) const;
  // The point on the doorway's middle line depth_m from the wall centreline into the room.
  Eigen::Vector2d approach(const LayoutRoom& room, double depth_m) const;
};

struct HouseLayout {
  std::vector<LayoutRoom> rooms;  // by decreasing area: rooms[0] is the living room
  std::vector<Doorway> doorways;  // a spanning tree of the room graph, maybe one extra
};

Status MakeLayout(const HouseConfig& config, Rng* rng, HouseLayout* layout);

// Walls, floors, ceilings and doors (instance ids left 0), and per room the rectangles that
// furniture keeps out of: the door leaves and an approach zone on each side of every doorway.
struct Structure {
  std::vector<SceneObject> objects;
  std::vector<std::vector<Footprint>> keep_out;  // indexed by room
};
Structure BuildStructure(const HouseConfig& config, const HouseLayout& layout, Rng* rng);

// Furniture of every room in placement order, with the index of the room each piece stands in.
struct Furnishing {
  std::vector<SceneObject> objects;
  std::vector<int> room_of;
  // Per object, the index of the piece it stands on (clutter objects such as desk screens), or
  // -1 (may be shorter than objects: the rest are -1).
  std::vector<int> support_of;
};
Furnishing FurnishHouse(const HouseConfig& config, const HouseLayout& layout,
                        const Structure& structure, Rng* rng);

}  // namespace asu::sim::house
