// GenerateHouse: layout -> structure -> furniture -> reachability repair -> start pose, all
// drawn from one std::mt19937 seeded with the house seed, in a fixed order. The varied style
// draws the house's dimensions first, adds screens to desks after the furniture and textures at
// the end; the classic style draws exactly what it always drew.
#include "asu_sim/house_generator.h"

#include <cmath>
#include <sstream>

#include "asu_sim/navigability.h"
#include "house_layout.h"
#include "house_varied.h"

namespace asu::sim {

namespace {

constexpr int kMaxRooms = 12;

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

Status Bad(const std::string& field, const std::string& why, double value) {
  return Status::Error("HouseConfig." + field + " " + why + " (got " + Num(value) + ")");
}

// The free cells of room `room` that lie in the component of its first doorway's approach
// (the largest component in the room when it has no doorway), in row-major order.
std::vector<Eigen::Vector2d> StartCandidates(const house::HouseLayout& layout,
                                             double wall_thickness_m, const FreeSpaceGrid& grid,
                                             int room) {
  const FreeComponents comp = LabelFreeComponents(grid);
  const house::LayoutRoom& r = layout.rooms[room];
  int label = -1;
  for (const house::Doorway& d : layout.doorways) {
    if (d.room_a != room && d.room_b != room) continue;
    int ix, iy;
    if (grid.cellOf(d.approach(r, 0.5 * wall_thickness_m + 0.1), &ix, &iy)) {
      label = comp.label[static_cast<std::size_t>(iy) * grid.width + ix];
    }
    break;
  }
  std::vector<std::vector<Eigen::Vector2d>> by_label(comp.size.size());
  for (int iy = 0; iy < grid.height; ++iy) {
    for (int ix = 0; ix < grid.width; ++ix) {
      const int l = comp.label[static_cast<std::size_t>(iy) * grid.width + ix];
      const Eigen::Vector2d c = grid.cellCentre(ix, iy);
      if (l >= 0 && (c.array() > r.interior_m.min().array()).all() &&
          (c.array() < r.interior_m.max().array()).all()) {
        by_label[l].push_back(c);
      }
    }
  }
  if (label < 0) {
    for (std::size_t l = 0; l < by_label.size(); ++l) {
      if (label < 0 || by_label[l].size() > by_label[label].size()) label = static_cast<int>(l);
    }
  }
  return label < 0 ? std::vector<Eigen::Vector2d>() : by_label[label];
}

}  // namespace

const char* HouseStyleName(HouseStyle style) {
  return style == HouseStyle::kVaried ? "varied" : "classic";
}

bool HouseStyleFromName(const std::string& name, HouseStyle* style) {
  for (HouseStyle s : {HouseStyle::kClassic, HouseStyle::kVaried}) {
    if (name == HouseStyleName(s)) {
      *style = s;
      return true;
    }
  }
  return false;
}

Status HouseConfig::validate() const {
  if (min_rooms < 1 || min_rooms > kMaxRooms) {
    return Bad("min_rooms", "must be in [1, 12]", min_rooms);
  }
  if (max_rooms < min_rooms || max_rooms > kMaxRooms) {
    return Bad("max_rooms", "must be in [min_rooms, 12]", max_rooms);
  }
  if (!(min_floor_area_m2 > 0.0) || !std::isfinite(min_floor_area_m2)) {
    return Bad("min_floor_area_m2", "must be positive", min_floor_area_m2);
  }
  if (!(max_floor_area_m2 >= min_floor_area_m2) || !std::isfinite(max_floor_area_m2)) {
    return Bad("max_floor_area_m2", "must be >= min_floor_area_m2", max_floor_area_m2);
  }
  if (max_floor_area_m2 < min_rooms * house::kMinMeanRoomAreaM2) {
    return Bad("max_floor_area_m2",
               "is too small for min_rooms rooms of " + Num(house::kMinMeanRoomAreaM2) + " m^2",
               max_floor_area_m2);
  }
  if (min_floor_area_m2 > max_rooms * house::kMaxMeanRoomAreaM2) {
    return Bad("min_floor_area_m2",
               "is too large for max_rooms rooms of " + Num(house::kMaxMeanRoomAreaM2) + " m^2",
               min_floor_area_m2);
  }
  if (!(target_floor_area_m2 == 0.0 ||
        (target_floor_area_m2 >= min_floor_area_m2 && target_floor_area_m2 <= max_floor_area_m2))) {
    return Bad("target_floor_area_m2", "must be 0 or within [min_floor_area_m2, max_floor_area_m2]",
               target_floor_area_m2);
  }
  if (!(robot_radius_m > 0.0 && robot_radius_m <= 1.0)) {
    return Bad("robot_radius_m", "must be in (0, 1]", robot_radius_m);
  }
  if (!(clearance_m >= 0.0 && clearance_m <= 1.0)) {
    return Bad("clearance_m", "must be in [0, 1]", clearance_m);
  }
  if (!(wall_thickness_m > 0.0 && wall_thickness_m <= 0.5)) {
    return Bad("wall_thickness_m", "must be in (0, 0.5]", wall_thickness_m);
  }
  // The free-space grid joins two rooms through a doorway only when the rooms, grown by the
  // robot radius, meet inside the wall.
  if (wall_thickness_m > 2.0 * robot_radius_m) {
    return Bad("wall_thickness_m", "must be <= 2 * robot_radius_m", wall_thickness_m);
  }
  if (!(door_width_m >= 0.9)) return Bad("door_width_m", "must be >= 0.9", door_width_m);
  if (door_width_m + 2.0 * house::kDoorCornerMarginM + wall_thickness_m > house::kMinRoomSideM) {
    return Bad("door_width_m",
               "must leave " + Num(house::kDoorCornerMarginM) + " m of wall on each side in a " +
                   Num(house::kMinRoomSideM) + " m room",
               door_width_m);
  }
  if (door_width_m < 2.0 * (robot_radius_m + clearance_m) + 0.1) {
    return Bad("door_width_m", "must exceed 2 * (robot_radius_m + clearance_m) + 0.1",
               door_width_m);
  }
  if (!(door_height_m >= 1.8)) return Bad("door_height_m", "must be >= 1.8", door_height_m);
  if (!(wall_height_m > door_height_m + 0.05 && wall_height_m <= 5.0)) {
    return Bad("wall_height_m", "must exceed door_height_m + 0.05 and be <= 5", wall_height_m);
  }
  if (!(library_fraction >= 0.0 && library_fraction <= 1.0)) {
    return Bad("library_fraction", "must be in [0, 1]", library_fraction);
  }
  return Status::Ok();
}

Status GenerateHouse(const HouseConfig& config, std::uint32_t seed, Scene* scene) {
  if (scene == nullptr) return Status::Error("GenerateHouse: no output scene");
  const Status valid = config.validate();
  if (!valid) return valid;
  house::Rng rng(seed, config.style);
  const HouseConfig house_config =
      rng.varied() ? house::VariedDimensions(config, &rng) : config;
  house::HouseLayout layout;
  const Status laid = house::MakeLayout(house_config, &rng, &layout);
  if (!laid) return laid;
  const house::Structure structure = house::BuildStructure(house_config, layout, &rng);
  house::Furnishing furnishing = house::FurnishHouse(house_config, layout, structure, &rng);
  if (rng.varied()) {
    house::TrimToBudget(structure.objects, &furnishing);
    house::AddDeskScreens(structure.objects, &furnishing, &rng);
    house::AddSurfaceClutter(structure.objects, &furnishing, &rng);
  }
  furnishing.support_of.resize(furnishing.objects.size(), -1);

  Scene out;
  out.name = "house_" + std::to_string(seed);
  out.source = "generated";
  out.seed = seed;
  out.wall_height_m = house_config.wall_height_m;
  for (const house::LayoutRoom& r : layout.rooms) {
    Room room;
    room.name = r.name;
    room.min_m = r.interior_m.min();
    room.max_m = r.interior_m.max();
    out.floor_area_m2 += room.areaM2();
    out.rooms.push_back(room);
  }

  // Rooms the local checks kept open should all be reachable; if one is not, drop the most
  // recently placed piece in it or next to it and check again.
  const double nav_radius = house_config.robot_radius_m + house_config.clearance_m;
  std::vector<bool> keep(furnishing.objects.size(), true);
  bool start_chosen = false;
  for (;;) {
    out.objects = structure.objects;
    for (std::size_t i = 0; i < keep.size(); ++i) {
      if (keep[i]) out.objects.push_back(furnishing.objects[i]);
    }
    const FreeSpaceGrid grid = BuildFreeSpaceGrid(out, nav_radius, house::kRobotHeightM);
    std::vector<int> blocked;
    if (!start_chosen) {
      const std::vector<Eigen::Vector2d> cells =
          StartCandidates(layout, house_config.wall_thickness_m, grid, 0);
      if (!cells.empty()) {
        const Eigen::Vector2d p =
            cells[house::UniformInt(&rng, 0, static_cast<int>(cells.size()) - 1)];
        out.start_pose = {p.x(), p.y(), house::Uniform(&rng, -M_PI, M_PI)};
        start_chosen = true;
      } else {
        blocked.push_back(0);
      }
    }
    if (start_chosen) blocked = UnreachableRooms(out, grid);
    if (blocked.empty()) break;
    std::vector<bool> is_blocked(layout.rooms.size(), false);
    for (int r : blocked) is_blocked[r] = true;
    std::vector<bool> suspect = is_blocked;
    for (const house::Doorway& d : layout.doorways) {
      if (is_blocked[d.room_a] || is_blocked[d.room_b]) {
        suspect[d.room_a] = suspect[d.room_b] = true;
      }
    }
    // Pieces standing on others (screens on desks) never block; they go with their support.
    int victim = -1;
    for (int i = static_cast<int>(keep.size()) - 1; i >= 0 && victim < 0; --i) {
      if (keep[i] && furnishing.support_of[i] < 0 && suspect[furnishing.room_of[i]]) victim = i;
    }
    if (victim < 0) {
      return Status::Error("house generator: room " + out.rooms[blocked.front()].name +
                           " of house_" + std::to_string(seed) +
                           " is unreachable even without furniture");
    }
    keep[victim] = false;
    for (std::size_t i = 0; i < keep.size(); ++i) {
      if (furnishing.support_of[i] == victim) keep[i] = false;
    }
  }
  if (rng.varied()) {
    house::AddTextures(&out.objects, &rng);
    house::AddWallPictures(out.rooms, out.wall_height_m, &out.objects, &rng);
  }

  for (std::size_t i = 0; i < out.objects.size(); ++i) {
    SceneObject& o = out.objects[i];
    o.instance_id = static_cast<InstanceId>(i + 1);
    // Library pieces come as "lib:<model>" and are named "chair_12/ikea_folke_chair".
    const std::string model = o.name.rfind("lib:", 0) == 0 ? "/" + o.name.substr(4) : "";
    o.name = std::string(ClassName(o.class_id)) + "_" + std::to_string(o.instance_id) + model;
  }
  *scene = std::move(out);
  return Status::Ok();
}

}  // namespace asu::sim
