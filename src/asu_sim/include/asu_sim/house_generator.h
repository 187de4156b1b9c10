// Procedural, seeded house generator: 3 to 6 axis-aligned rooms joined by doorways (>= 0.9 m),
// 60 to 250 m^2 of floor, walls 2.6 m high, a ceiling, and furniture of many classes built from
// several parts (so classes differ in shape), with randomised sizes, colours and placement, no
// overlaps, every room reachable by a robot of the configured radius.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "asu_core/status.h"
#include "asu_sim/model_library.h"
#include "asu_sim/scene.h"

namespace asu::sim {

// Which distributions a house is drawn from. kClassic: the houses of every seed exactly as they
// have always been (benchmarks, the demo and tests depend on them). kVaried: widened for training
// data that transfers to other people's worlds: colours from one wide distribution shared by all
// classes, procedural textures, ceiling height 2.3-3.2 m and wall thickness 0.08-0.25 m drawn per
// house (wall_height_m, wall_thickness_m and door_height_m are then ignored), doorways without
// doors, wide open-plan openings, windows, columns, furniture built from ranges of proportions and
// part structures, and small clutter on tables, desks and shelves.
enum class HouseStyle { kClassic, kVaried };
const char* HouseStyleName(HouseStyle style);  // "classic", "varied"
bool HouseStyleFromName(const std::string& name, HouseStyle* style);

struct HouseConfig {
  int min_rooms = 3;
  int max_rooms = 6;
  double min_floor_area_m2 = 60.0;
  double max_floor_area_m2 = 250.0;
  double target_floor_area_m2 = 0.0;  // > 0: aim for this area (within the bounds above)
  double wall_height_m = 2.6;
  double wall_thickness_m = 0.1;
  double door_width_m = 1.0;    // >= 0.9
  double door_height_m = 2.1;   // top of the opening; a lintel fills the wall above
  double robot_radius_m = 0.2;  // reachability is checked with this radius
  double clearance_m = 0.15;    // extra free margin kept around furniture on paths
  bool with_ceiling = true;
  HouseStyle style = HouseStyle::kClassic;
  // --- Furniture that other people made (issue #19; see asu_sim/model_library.h). With a
  // library, each piece of a class the library has is, with probability library_fraction, made
  // from a random library model of that class instead (random scale within the model's range,
  // random colours), placed by the same rules, and named "<class>_<id>/<model>" (e.g.
  // "chair_12/ikea_folke_chair"). nullptr (or library_fraction 0): houses exactly as without.
  std::shared_ptr<const ModelLibrary> model_library;
  double library_fraction = 0.5;  // in [0, 1]
  // --- end of the library block.
  // Besides ranges: the area bounds must fit min_rooms..max_rooms rooms of 9 to 85 m^2, the door
  // must fit a 2.5 m room and pass the robot with its clearance, and walls may be at most twice
  // the robot radius thick (the free-space grid joins rooms through a doorway by growing them).
  Status validate() const;
};

// Generates a house; the same seed and config give the identical scene (on one platform: the
// std:: distributions are implementation-defined). Objects come in this order, with instance ids
// 1..N and names "<class>_<id>": one wall object per straight run of wall (boxes around the
// doorways, a lintel above each), one floor and one ceiling box per room, one door (open leaf +
// handle) per doorway, then the furniture, no piece resting on another. scene->rooms holds the
// room interiors (wall face to wall face), rooms[0] being the living room, where start_pose is.
// The varied style adds wall objects for columns after the runs (windows are parts of their
// run), has no door object for a doorway without a leaf, and puts desk screens (class
// television) on desks; its clutter is made of parts of the piece it stands on.
// Fails (naming the field) on an invalid config, or when no layout satisfies it.
Status GenerateHouse(const HouseConfig& config, std::uint32_t seed, Scene* scene);

}  // namespace asu::sim
