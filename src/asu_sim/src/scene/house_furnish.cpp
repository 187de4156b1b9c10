// Furniture programs per room type, and FurnishHouse, which runs them room by room and then
// spends what is left of the part budget on extras. Every piece passes through the library
// swapper (house_library.h) on its way to a placement strategy, so a library model takes the
// piece's place in its group (a sofa's table, a table's chairs) and is placed by the same rules.
#include <algorithm>
#include <cmath>
#include <optional>

#include "house_furnisher.h"
#include "house_library.h"

namespace asu::sim::house {

namespace {

// Extras stop when the house (structure included) reaches this many parts or triangles (at 16
// segments per round part): the renderer's budget is a few thousand triangles.
constexpr std::size_t kPartBudget = 360;
constexpr std::size_t kTriangleBudget = 7000;

struct RenderCost {
  std::size_t parts = 0, triangles = 0;

  void add(const SceneObject& o) {
    std::vector<WorldTriangle> scratch;
    for (const Part& p : o.parts) AppendWorldTriangles(p, o.class_id, 0, 16, &scratch);
    parts += o.parts.size();
    triangles += scratch.size();
  }
  bool withinBudget() const { return parts < kPartBudget && triangles < kTriangleBudget; }
};

constexpr int kGroupAttempts = 5;

void PlaceDeskWithChair(RoomFurnisher* f, Rng* rng, LibrarySwapper* lib) {
  const FurnitureModel desk = (*lib)(MakeDesk(rng));
  const FurnitureModel chair = (*lib)(MakeOfficeChair(rng));
  for (int attempt = 0; attempt < kGroupAttempts; ++attempt) {
    const RoomFurnisher::Checkpoint before = f->save();
    const auto pose = f->onAnyWall(desk);
    if (!pose) return;
    // The chair stands in front of the desk, facing it; a desk alone only as the last resort.
    if (f->facing(chair, *pose, desk.half_m, {0.0, 1.0}, Uniform(rng, -0.15, 0.15), 0.06, 0.35) ||
        attempt + 1 == kGroupAttempts) {
      return;
    }
    f->restore(before);
  }
}

void PlacePlant(RoomFurnisher* f, Rng* rng, LibrarySwapper* lib) {
  const FurnitureModel plant = (*lib)(MakePlant(rng));
  if (Chance(rng, 0.5) && f->onAnyWall(plant)) return;
  f->anywhere(plant, true);
}

void PlaceArmchair(RoomFurnisher* f, Rng* rng, LibrarySwapper* lib) {
  f->anywhere((*lib)(MakeArmchair(rng)), true);
}

// One extra piece of a kind that suits the room; plants are rarer, being the costliest to draw.
void PlaceExtra(RoomFurnisher* f, const LayoutRoom& room, Rng* rng, LibrarySwapper* lib) {
  const int pick = UniformInt(rng, 0, 5);
  if (pick == 0) {
    PlacePlant(f, rng, lib);
    return;
  }
  const bool first = pick <= 2, second = pick == 3;
  switch (room.type) {
    case RoomType::kLivingRoom:
      if (first) {
        PlaceArmchair(f, rng, lib);
      } else {
        f->onAnyWall(second ? (*lib)(MakeBookshelf(rng)) : (*lib)(MakeFloorLamp(rng)));
      }
      break;
    case RoomType::kKitchen:
      f->onAnyWall(first ? (*lib)(MakeSideboard(rng))
                         : (second ? (*lib)(MakeKitchenCounter(rng, 1.2))
                                   : (*lib)(MakeDresser(rng))));
      break;
    case RoomType::kBedroom:
      if (first) {
        PlaceArmchair(f, rng, lib);
      } else {
        f->onAnyWall(second ? (*lib)(MakeDresser(rng)) : (*lib)(MakeFloorLamp(rng)));
      }
      break;
    case RoomType::kOffice:
      f->onAnyWall(first ? (*lib)(MakeBookshelf(rng))
                         : (second ? (*lib)(MakeFilingCabinet(rng))
                                   : (*lib)(MakeFloorLamp(rng))));
      break;
  }
}

// Extra pieces for large rooms, so that clutter grows with the floor area, while the house
// stays within what the renderer is budgeted for.
void PlaceExtras(RoomFurnisher* f, const LayoutRoom& room, RenderCost* cost, Rng* rng,
                 LibrarySwapper* lib) {
  const int extras = std::max(0, static_cast<int>((room.interior_m.volume() - 15.0) / 12.0));
  for (int i = 0; i < extras && cost->withinBudget(); ++i) {
    const std::size_t before = f->objects().size();
    PlaceExtra(f, room, rng, lib);
    for (std::size_t k = before; k < f->objects().size(); ++k) cost->add(f->objects()[k]);
  }
}

void FurnishLivingRoom(RoomFurnisher* f, Rng* rng, LibrarySwapper* lib) {
  const FurnitureModel sofa = (*lib)(MakeSofa(rng, f->longestWallM() - 1.2));
  const FurnitureModel table = (*lib)(MakeCoffeeTable(rng));
  std::optional<Pose2d> sofa_pose, table_pose;
  for (int attempt = 0; attempt < kGroupAttempts; ++attempt) {
    const RoomFurnisher::Checkpoint before = f->save();
    sofa_pose = f->onAnyWall(sofa);
    if (!sofa_pose) break;
    table_pose =
        f->facing(table, *sofa_pose, sofa.half_m, {0.0, 1.0}, 0.0, Uniform(rng, 0.35, 0.5), 0.0);
    if (table_pose || attempt + 1 == kGroupAttempts) break;
    f->restore(before);
  }
  const FurnitureModel tv = (*lib)(MakeTelevision(rng));
  if (sofa_pose) {
    // The television faces the sofa from the opposite wall, else from a side wall, never beside it.
    const int side = RoomFurnisher::sideOf(*sofa_pose);
    const int opposite = (side + 2) % 4;
    bool placed =
        f->onWall(tv, opposite, opposite % 2 == 0 ? sofa_pose->x_m : sofa_pose->y_m).has_value();
    for (int i = 0; i < 12 && !placed; ++i) {
      placed =
          f->onWall(tv, i < 4 ? opposite : (side + 1 + 2 * (i % 2)) % 4, std::nullopt).has_value();
    }
    const FurnitureModel lamp = (*lib)(MakeFloorLamp(rng));
    const double s = Chance(rng, 0.5) ? 1.0 : -1.0;
    f->beside(lamp, *sofa_pose,
              {s * (sofa.half_m.x() + 0.06 + lamp.half_m.x()), -sofa.half_m.y() + lamp.half_m.y()},
              0.0);
    const int armchairs = UniformInt(rng, 0, 2);
    for (int i = 0; i < armchairs; ++i) {
      const FurnitureModel chair = (*lib)(MakeArmchair(rng));
      const double side_sign = i == 0 ? s : -s;
      if (table_pose &&
          f->facing(chair, *table_pose, table.half_m, {side_sign, 0.0}, 0.0, 0.45, 0.4))
        continue;
      f->anywhere(chair, true);
    }
  } else {
    f->onAnyWall(tv);
  }
  if (Chance(rng, 0.7)) f->onAnyWall((*lib)(MakeBookshelf(rng)));
  if (Chance(rng, 0.5)) f->onAnyWall((*lib)(MakeSideboard(rng)));
  const int plants = UniformInt(rng, 1, 2);
  for (int i = 0; i < plants; ++i) PlacePlant(f, rng, lib);
}

void FurnishBedroom(RoomFurnisher* f, Rng* rng, LibrarySwapper* lib) {
  const FurnitureModel bed = (*lib)(MakeBed(rng, f->shortestWallM() - 1.3));
  if (const auto bed_pose = f->onAnyWall(bed)) {
    std::optional<Pose2d> stand_pose;
    const FurnitureModel stand = (*lib)(MakeNightStand(rng));
    for (double s : {-1.0, 1.0}) {
      if (!Chance(rng, 0.85)) continue;
      const Eigen::Vector2d offset(s * (bed.half_m.x() + 0.06 + stand.half_m.x()),
                                   -bed.half_m.y() + stand.half_m.y());
      if (auto p = f->beside(stand, *bed_pose, offset, 0.0)) stand_pose = p;
    }
    if (stand_pose && Chance(rng, 0.5)) {
      const FurnitureModel lamp = (*lib)(MakeFloorLamp(rng));
      const double s = Chance(rng, 0.5) ? 1.0 : -1.0;
      f->beside(
          lamp, *stand_pose,
          {s * (stand.half_m.x() + 0.06 + lamp.half_m.x()), -stand.half_m.y() + lamp.half_m.y()},
          0.0);
    }
  }
  if (Chance(rng, 0.85)) f->onAnyWall((*lib)(MakeWardrobe(rng)));
  if (Chance(rng, 0.5)) f->onAnyWall((*lib)(MakeDresser(rng)));
  if (Chance(rng, 0.3)) PlaceDeskWithChair(f, rng, lib);
  if (Chance(rng, 0.3)) PlaceArmchair(f, rng, lib);
  if (Chance(rng, 0.5)) PlacePlant(f, rng, lib);
}

// A dining table and its chairs, on both long sides and maybe at the ends; one chair model for
// the whole set. Accepted once at least two chairs stand at it.
void PlaceDiningSet(RoomFurnisher* f, Rng* rng, LibrarySwapper* lib) {
  const FurnitureModel table = (*lib)(MakeDiningTable(rng, f->shortestWallM() - 1.8));
  const FurnitureModel chair = (*lib)(MakeDiningChair(rng));
  const int per_side = table.half_m.x() >= 0.8 ? 2 : 1;
  const bool ends[2] = {Chance(rng, 0.5), Chance(rng, 0.5)};
  for (int attempt = 0; attempt < kGroupAttempts; ++attempt) {
    const RoomFurnisher::Checkpoint before = f->save();
    const auto pose = f->anywhere(table, false);
    if (!pose) return;
    int chairs = 0;
    for (int k = 0; k < 2; ++k) {
      const double s = k == 0 ? -1.0 : 1.0;
      for (int i = 0; i < per_side; ++i) {
        const double shift = -table.half_m.x() + (i + 0.5) * 2.0 * table.half_m.x() / per_side;
        // facing() shifts along (-dir.y, dir.x): on the -y side that is -x, so mirror the shift.
        chairs +=
            f->facing(chair, *pose, table.half_m, {0.0, s}, -s * shift, 0.08, 0.15).has_value();
      }
      if (ends[k]) {
        chairs += f->facing(chair, *pose, table.half_m, {s, 0.0}, 0.0, 0.08, 0.15).has_value();
      }
    }
    if (chairs >= 2 || attempt + 1 == kGroupAttempts) return;
    f->restore(before);
  }
}

void FurnishKitchen(RoomFurnisher* f, Rng* rng, LibrarySwapper* lib) {
  f->onAnyWall((*lib)(MakeKitchenCounter(rng, f->longestWallM() - 0.6)));
  if (Chance(rng, 0.5)) f->onAnyWall((*lib)(MakeKitchenCounter(rng, 0.5 * f->longestWallM())));
  PlaceDiningSet(f, rng, lib);
  if (Chance(rng, 0.4)) f->onAnyWall((*lib)(MakeSideboard(rng)));
  if (Chance(rng, 0.35)) {
    f->onAnyWall(Chance(rng, 0.5) ? (*lib)(MakeWardrobe(rng)) : (*lib)(MakeDresser(rng)));
  }
  if (Chance(rng, 0.6)) PlacePlant(f, rng, lib);
}

void FurnishOffice(RoomFurnisher* f, Rng* rng, LibrarySwapper* lib) {
  PlaceDeskWithChair(f, rng, lib);
  if (Chance(rng, 0.2)) PlaceDeskWithChair(f, rng, lib);
  const int shelves = UniformInt(rng, 1, 2);
  for (int i = 0; i < shelves; ++i) f->onAnyWall((*lib)(MakeBookshelf(rng)));
  if (Chance(rng, 0.7)) f->onAnyWall((*lib)(MakeFilingCabinet(rng)));
  if (Chance(rng, 0.6)) f->onAnyWall((*lib)(MakeFloorLamp(rng)));
  if (Chance(rng, 0.3)) PlaceArmchair(f, rng, lib);
  if (Chance(rng, 0.3)) f->onAnyWall((*lib)(MakeSideboard(rng)));
  if (Chance(rng, 0.6)) PlacePlant(f, rng, lib);
}

}  // namespace

Furnishing FurnishHouse(const HouseConfig& config, const HouseLayout& layout,
                        const Structure& structure, Rng* rng) {
  const double nav_radius = config.robot_radius_m + config.clearance_m;
  std::vector<RoomFurnisher> rooms;
  rooms.reserve(layout.rooms.size());
  for (int r = 0; r < static_cast<int>(layout.rooms.size()); ++r) {
    const LayoutRoom& room = layout.rooms[r];
    Room grid_room;
    grid_room.min_m = room.interior_m.min();
    grid_room.max_m = room.interior_m.max();
    const Eigen::AlignedBox2d bounds(room.interior_m.min() - Eigen::Vector2d::Constant(0.6),
                                     room.interior_m.max() + Eigen::Vector2d::Constant(0.6));
    FreeSpaceGrid grid = MakeRoomFreeSpaceGrid({grid_room}, bounds, nav_radius);
    for (const SceneObject& o : structure.objects) {
      if (!BlocksRobot(o.class_id)) continue;
      for (const Part& p : o.parts) {
        const Eigen::AlignedBox3d b = PartBounds(p);
        const Eigen::AlignedBox2d b2(b.min().head<2>(), b.max().head<2>());
        if (b2.intersects(bounds)) MarkPartOccupied(p, nav_radius, kRobotHeightM, &grid);
      }
    }
    std::vector<Eigen::Vector2d> anchors;
    for (const Doorway& d : layout.doorways) {
      if (d.room_a == r || d.room_b == r) {
        anchors.push_back(d.approach(room, 0.5 * config.wall_thickness_m + 0.1));
      }
    }
    rooms.emplace_back(room, structure.keep_out[r], anchors, std::move(grid), nav_radius, rng);
  }
  // Every room gets its main furniture before any room gets extras, so that the budget never
  // starves a room of its bed or table.
  RenderCost cost;
  for (const SceneObject& o : structure.objects) cost.add(o);
  // Library pieces are counted in the cost like any other once placed (their meshes included).
  LibrarySwapper swapper(config.model_library.get(), config.library_fraction, rng);
  LibrarySwapper* lib = &swapper;
  for (std::size_t r = 0; r < rooms.size(); ++r) {
    switch (layout.rooms[r].type) {
      case RoomType::kLivingRoom:
        FurnishLivingRoom(&rooms[r], rng, lib);
        break;
      case RoomType::kKitchen:
        FurnishKitchen(&rooms[r], rng, lib);
        break;
      case RoomType::kBedroom:
        FurnishBedroom(&rooms[r], rng, lib);
        break;
      case RoomType::kOffice:
        FurnishOffice(&rooms[r], rng, lib);
        break;
    }
    for (const SceneObject& o : rooms[r].objects()) cost.add(o);
  }
  for (std::size_t r = 0; r < rooms.size(); ++r) {
    PlaceExtras(&rooms[r], layout.rooms[r], &cost, rng, lib);
  }
  Furnishing out;
  for (std::size_t r = 0; r < rooms.size(); ++r) {
    for (SceneObject& o : rooms[r].objects()) {
      out.objects.push_back(std::move(o));
      out.room_of.push_back(static_cast<int>(r));
    }
  }
  return out;
}

}  // namespace asu::sim::house
