// Room layout: a rectangular footprint cut recursively into rooms (every cut runs across the
// longer side of a piece and shares its rooms between the two halves), scaled so that the rooms'
// interior area is the wanted floor area, then joined by doorways along a random spanning tree of
// shared walls (in the varied style some wider, some without a leaf, some open-plan openings).
#include <algorithm>
#include <cmath>
#include <numeric>

#include "house_layout.h"

namespace asu::sim::house {

Eigen::Vector2d Doorway::centre() const {
  const double mid = 0.5 * (lo_m + hi_m);
  return axis == 0 ? Eigen::Vector2d(mid, line_m) : Eigen::Vector2d(line_m, mid);
}

int Doorway::sideOf(const LayoutRoom& room) const {
  const int across = axis == 0 ? 1 : 0;
  return room.centreline_m.center()[across] > line_m ? 1 : -1;
}

Eigen::Vector2d Doorway::approach(const LayoutRoom& room, double depth_m) const {
  Eigen::Vector2d p = centre();
  p[axis == 0 ? 1 : 0] += sideOf(room) * depth_m;
  return p;
}

namespace {

constexpr double kMaxRoomAspect = 3.0;
constexpr int kLayoutAttempts = 200;

struct Cell {
  double x0, y0, x1, y1;
  double area() const { return (x1 - x0) * (y1 - y0); }
};

// Cuts the cell into n rooms: across its longer side, into two parts that get k and n - k of
// the rooms, at the matching fraction of its length moved by up to +-jitter (so that rooms
// differ in size but none becomes a sliver).
void SplitCell(const Cell& c, int n, double jitter, Rng* rng, std::vector<Cell>* out) {
  if (n <= 1) {
    out->push_back(c);
    return;
  }
  const int k = n == 2 ? 1 : UniformInt(rng, n / 2 - (n >= 4 ? 1 : 0), (n + 1) / 2);
  const double f =
      std::clamp(static_cast<double>(k) / n + Uniform(rng, -jitter, jitter), 0.15, 0.85);
  Cell a = c, b = c;
  if (c.x1 - c.x0 >= c.y1 - c.y0) {
    a.x1 = b.x0 = c.x0 + f * (c.x1 - c.x0);
  } else {
    a.y1 = b.y0 = c.y0 + f * (c.y1 - c.y0);
  }
  SplitCell(a, k, jitter, rng, out);
  SplitCell(b, n - k, jitter, rng, out);
}

// The scale s at which the cells' interiors (each side shrunk by one wall thickness) sum to
// area_m2: sum (s w - t)(s h - t) = area is a quadratic in s.
double ScaleForArea(const std::vector<Cell>& cells, double wall_m, double area_m2) {
  double q = 0.0, p = 0.0;
  for (const Cell& c : cells) {
    q += c.area();
    p += (c.x1 - c.x0) + (c.y1 - c.y0);
  }
  const double n = static_cast<double>(cells.size());
  const double disc = wall_m * wall_m * p * p - 4.0 * q * (n * wall_m * wall_m - area_m2);
  return (wall_m * p + std::sqrt(std::max(0.0, disc))) / (2.0 * q);
}

struct SharedWall {
  int a, b, axis;
  double line_m, lo_m, hi_m;  // usable span for an opening
};

std::vector<SharedWall> SharedWalls(const std::vector<LayoutRoom>& rooms, double usable_inset_m) {
  std::vector<SharedWall> walls;
  for (int i = 0; i < static_cast<int>(rooms.size()); ++i) {
    for (int j = i + 1; j < static_cast<int>(rooms.size()); ++j) {
      const Eigen::AlignedBox2d& p = rooms[i].centreline_m;
      const Eigen::AlignedBox2d& q = rooms[j].centreline_m;
      for (int axis = 0; axis < 2; ++axis) {
        const int across = axis == 0 ? 1 : 0;
        // Neighbouring cells share the very same cut coordinate, so equality is exact.
        double line;
        if (p.max()[across] == q.min()[across]) {
          line = p.max()[across];
        } else if (p.min()[across] == q.max()[across]) {
          line = p.min()[across];
        } else {
          continue;
        }
        const double lo = std::max(p.min()[axis], q.min()[axis]) + usable_inset_m;
        const double hi = std::min(p.max()[axis], q.max()[axis]) - usable_inset_m;
        if (hi > lo) walls.push_back({i, j, axis, line, lo, hi});
      }
    }
  }
  return walls;
}

// Varied style: the opening in a shared wall with span_m of usable length is a doorway a little
// wider than the config's door, often without a leaf, or, where the wall is long enough, a wide
// open-plan opening (2 to 4 m) that may reach the ceiling. Returns the width.
double VariedOpening(const HouseConfig& config, double span_m, Rng* rng, Doorway* d) {
  if (span_m >= 2.2 && Chance(rng, 0.3)) {
    d->has_leaf = false;
    d->top_m = Chance(rng, 0.5) ? config.wall_height_m : config.door_height_m;
    return Uniform(rng, 2.0, std::min(4.0, span_m));
  }
  d->has_leaf = !Chance(rng, 0.3);
  return std::min(span_m, Uniform(rng, config.door_width_m, config.door_width_m + 0.25));
}

int FindRoot(std::vector<int>* parent, int i) {
  while ((*parent)[i] != i) i = (*parent)[i] = (*parent)[(*parent)[i]];
  return i;
}

void NameRooms(Rng* rng, std::vector<LayoutRoom>* rooms) {
  const RoomType sequence[] = {RoomType::kBedroom, RoomType::kKitchen, RoomType::kOffice};
  std::vector<RoomType> types;
  for (std::size_t i = 1; i < rooms->size(); ++i) {
    // After one room of each kind, alternate bedrooms and offices.
    types.push_back(i <= 3 ? sequence[i - 1]
                           : (i % 2 == 0 ? RoomType::kBedroom : RoomType::kOffice));
  }
  std::shuffle(types.begin(), types.end(), *rng);
  types.insert(types.begin(), RoomType::kLivingRoom);
  const char* names[] = {"living_room", "kitchen", "bedroom", "office"};
  int total[4] = {0, 0, 0, 0}, seen[4] = {0, 0, 0, 0};
  for (RoomType t : types) ++total[static_cast<int>(t)];
  for (std::size_t i = 0; i < rooms->size(); ++i) {
    const int k = static_cast<int>(types[i]);
    (*rooms)[i].type = types[i];
    (*rooms)[i].name = names[k];
    if (total[k] > 1) (*rooms)[i].name += "_" + std::to_string(++seen[k]);
  }
}

bool TryLayout(const HouseConfig& config, int n, double area_m2, double jitter, Rng* rng,
               HouseLayout* layout) {
  const double t = config.wall_thickness_m;
  const double aspect = Uniform(rng, 1.0, 1.6);
  std::vector<Cell> cells;
  SplitCell({0.0, 0.0, aspect, 1.0}, n, jitter, rng, &cells);
  const double s = ScaleForArea(cells, t, area_m2);
  const Eigen::Vector2d offset(-0.5 * aspect * s, -0.5 * s);  // centre the house on the origin
  std::vector<LayoutRoom> rooms;
  for (const Cell& c : cells) {
    LayoutRoom room;
    room.centreline_m = Eigen::AlignedBox2d(Eigen::Vector2d(c.x0 * s, c.y0 * s) + offset,
                                            Eigen::Vector2d(c.x1 * s, c.y1 * s) + offset);
    const Eigen::Vector2d half_wall = Eigen::Vector2d::Constant(0.5 * t);
    room.interior_m = Eigen::AlignedBox2d(room.centreline_m.min() + half_wall,
                                          room.centreline_m.max() - half_wall);
    const Eigen::Vector2d size = room.interior_m.sizes();
    if (size.minCoeff() < kMinRoomSideM || size.maxCoeff() > kMaxRoomAspect * size.minCoeff()) {
      return false;
    }
    rooms.push_back(room);
  }
  std::vector<int> order(rooms.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return rooms[a].interior_m.volume() > rooms[b].interior_m.volume();
  });
  layout->rooms.clear();
  for (int i : order) layout->rooms.push_back(rooms[i]);
  NameRooms(rng, &layout->rooms);

  std::vector<SharedWall> walls = SharedWalls(layout->rooms, 0.5 * t + kDoorCornerMarginM);
  walls.erase(
      std::remove_if(walls.begin(), walls.end(),
                     [&](const SharedWall& w) { return w.hi_m - w.lo_m < config.door_width_m; }),
      walls.end());
  std::shuffle(walls.begin(), walls.end(), *rng);
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<const SharedWall*> chosen, spare;
  for (const SharedWall& w : walls) {
    const int ra = FindRoot(&parent, w.a), rb = FindRoot(&parent, w.b);
    if (ra == rb) {
      spare.push_back(&w);
      continue;
    }
    parent[ra] = rb;
    chosen.push_back(&w);
  }
  if (static_cast<int>(chosen.size()) != n - 1) return false;  // the room graph is not connected
  if (!spare.empty() && Chance(rng, 0.5)) chosen.push_back(spare.front());  // one loop
  layout->doorways.clear();
  for (const SharedWall* w : chosen) {
    Doorway d;
    d.room_a = w->a;
    d.room_b = w->b;
    d.axis = w->axis;
    d.line_m = w->line_m;
    const double width =
        rng->varied() ? VariedOpening(config, w->hi_m - w->lo_m, rng, &d) : config.door_width_m;
    const double half = 0.5 * width;
    const double mid = Uniform(rng, w->lo_m + half, w->hi_m - half);
    d.lo_m = mid - half;
    d.hi_m = mid + half;
    layout->doorways.push_back(d);
  }
  return true;
}

}  // namespace

Status MakeLayout(const HouseConfig& config, Rng* rng, HouseLayout* layout) {
  double area = config.target_floor_area_m2 > 0.0
                    ? config.target_floor_area_m2
                    : Uniform(rng, config.min_floor_area_m2, config.max_floor_area_m2);
  // Keep the mean room area feasible for the allowed number of rooms (validate() guarantees
  // that the adjusted area stays within the configured bounds).
  area = std::clamp(area, config.min_rooms * kMinMeanRoomAreaM2,
                    config.max_rooms * kMaxMeanRoomAreaM2);
  const int lo = std::max(config.min_rooms, static_cast<int>(std::ceil(area / kMaxMeanRoomAreaM2)));
  const int hi =
      std::min(config.max_rooms, static_cast<int>(std::floor(area / kMinMeanRoomAreaM2)));
  // Typical rooms measure 15 to 40 m^2: larger houses get more rooms rather than halls.
  const int n = std::clamp(static_cast<int>(std::lround(area / Uniform(rng, 15.0, 40.0))), lo,
                           std::max(lo, hi));
  // Fewer rooms are easier to fit; fall back towards the minimum before giving up.
  for (int rooms = n; rooms >= lo; --rooms) {
    for (int attempt = 0; attempt < kLayoutAttempts; ++attempt) {
      // Unequal rooms first; ever more regular cuts while the search fails.
      const double jitter = 0.03 + 0.15 * (1.0 - static_cast<double>(attempt) / kLayoutAttempts);
      if (TryLayout(config, rooms, area, jitter, rng, layout)) return Status::Ok();
    }
  }
  return Status::Error("house generator: no layout of " + std::to_string(n) + " rooms with " +
                       std::to_string(area) + " m^2 and rooms >= " + std::to_string(kMinRoomSideM) +
                       " m wide was found");
}

}  // namespace asu::sim::house
