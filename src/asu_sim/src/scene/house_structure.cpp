// Walls, floors, ceilings and doors. Room edges that share a line are merged into one wall
// object per continuous run; each run is cut into boxes around its doorways with a lintel above
// each opening. Box ends are trimmed or extended by half a wall thickness so that walls meet
// without overlapping: a run stops at the face of a wall it butts against, and at an L corner the
// wall running along x covers the corner square. The varied style also cuts windows into the
// outer runs, adds columns, leaves some doorways without a leaf, and lets the lintel of a wide
// opening go (house_openings.cpp).
#include <algorithm>
#include <cmath>
#include <map>

#include "house_layout.h"
#include "house_openings.h"

namespace asu::sim::house {

namespace {

constexpr double kEps = 1e-9;
constexpr double kFloorThicknessM = 0.05;
constexpr double kLeafThicknessM = 0.04;
constexpr double kHandleDepthM = 0.05;
constexpr double kLeafGapM = 0.01;       // between an open leaf and the wall behind it
constexpr double kApproachDepthM = 0.9;  // the free zone in front of a doorway
constexpr double kApproachSideM = 0.1;   // and beyond its jambs

using Interval = std::pair<double, double>;
using LineMap = std::map<std::pair<int, double>, std::vector<Interval>>;

LineMap MergedWallLines(const HouseLayout& layout) {
  LineMap lines;
  for (const LayoutRoom& r : layout.rooms) {
    const Eigen::Vector2d lo = r.centreline_m.min(), hi = r.centreline_m.max();
    lines[{0, lo.y()}].push_back({lo.x(), hi.x()});
    lines[{0, hi.y()}].push_back({lo.x(), hi.x()});
    lines[{1, lo.x()}].push_back({lo.y(), hi.y()});
    lines[{1, hi.x()}].push_back({lo.y(), hi.y()});
  }
  for (auto& [key, intervals] : lines) {
    std::sort(intervals.begin(), intervals.end());
    std::vector<Interval> merged;
    for (const Interval& iv : intervals) {
      if (!merged.empty() && iv.first <= merged.back().second + kEps) {
        merged.back().second = std::max(merged.back().second, iv.second);
      } else {
        merged.push_back(iv);
      }
    }
    intervals = merged;
  }
  return lines;
}

// Whether a wall on the perpendicular line at `along` passes through `across` (not ending there).
bool PassesThrough(const LineMap& lines, int axis, double along, double across) {
  auto it = lines.find({1 - axis, along});
  if (it == lines.end()) return false;
  for (const Interval& iv : it->second) {
    if (iv.first < across - 1e-6 && iv.second > across + 1e-6) return true;
  }
  return false;
}

void AddWalls(const HouseConfig& config, const HouseLayout& layout,
              const std::vector<Opening>& windows, Rng* rng, std::vector<SceneObject>* objects) {
  const double t = config.wall_thickness_m, h = config.wall_height_m;
  const std::vector<Rgb> paints = {{{235, 232, 225}},
                                   {{225, 220, 205}},
                                   {{210, 220, 225}},
                                   {{230, 225, 235}},
                                   {{242, 242, 240}}};
  const LineMap lines = MergedWallLines(layout);
  for (const auto& [key, intervals] : lines) {
    const auto [axis, line] = key;
    for (const Interval& iv : intervals) {
      double ends[2] = {iv.first, iv.second};
      for (int e = 0; e < 2; ++e) {
        const double dir = e == 0 ? -1.0 : 1.0;
        const bool butts = PassesThrough(lines, axis, ends[e], line);
        ends[e] += dir * ((butts || axis == 1) ? -0.5 * t : 0.5 * t);
      }
      std::vector<Opening> openings;
      for (const Doorway& d : layout.doorways) {
        if (d.axis == axis && d.line_m == line && d.lo_m > iv.first && d.hi_m < iv.second) {
          openings.push_back(
              {d.lo_m, d.hi_m, 0.0, d.top_m < 0.0 ? config.door_height_m : d.top_m, axis, line});
        }
      }
      for (const Opening& w : windows) {
        if (w.axis == axis && w.line_m == line && w.lo_m > iv.first && w.hi_m < iv.second) {
          openings.push_back(w);
        }
      }
      std::sort(openings.begin(), openings.end(),
                [](const Opening& a, const Opening& b) { return a.lo_m < b.lo_m; });
      SceneObject wall;
      wall.class_id = ToId(SemanticClass::kWall);
      const Rgb rgb = PickColour(rng, paints, 6);
      double cursor = ends[0];
      for (const Opening& d : openings) {
        if (d.lo_m > cursor + kEps) {
          wall.parts.push_back(SlabPart(
              SpanRect(axis, cursor, d.lo_m, line - 0.5 * t, line + 0.5 * t), 0.0, h, rgb));
        }
        const Eigen::AlignedBox2d gap =
            SpanRect(axis, d.lo_m, d.hi_m, line - 0.5 * t, line + 0.5 * t);
        if (d.bottom_m > 0.0) {
          AddWindowParts(axis, line, t, h, d, rgb, rng, &wall.parts);
        } else if (d.top_m < h - kEps) {
          wall.parts.push_back(SlabPart(gap, d.top_m, h, rgb));  // the lintel
        }
        cursor = d.hi_m;
      }
      if (ends[1] > cursor + kEps) {
        wall.parts.push_back(
            SlabPart(SpanRect(axis, cursor, ends[1], line - 0.5 * t, line + 0.5 * t), 0.0, h, rgb));
      }
      objects->push_back(wall);
    }
  }
}

// The door leaf of one doorway, open and standing flat against the wall beside the opening in
// one of the two rooms, or, where no wall beside the opening is long enough, open at a right
// angle into the room. Adds the leaf to its room's keep-out list.
void AddDoor(const HouseConfig& config, const HouseLayout& layout, const Doorway& d, Rng* rng,
             std::vector<SceneObject>* objects, std::vector<std::vector<Footprint>>* keep_out) {
  const double t = config.wall_thickness_m;
  const double w = rng->varied() ? d.hi_m - d.lo_m : config.door_width_m;
  struct Option {
    int room;
    Eigen::AlignedBox2d leaf, handle;
  };
  std::vector<Option> flat;
  Option fallback;
  for (int room : {d.room_a, d.room_b}) {
    const LayoutRoom& r = layout.rooms[room];
    const int n = d.sideOf(r);
    const double face = d.line_m + n * 0.5 * t;
    const double leaf0 = face + n * kLeafGapM, leaf1 = leaf0 + n * kLeafThicknessM;
    const double room_lo = r.interior_m.min()[d.axis] + 0.05,
                 room_hi = r.interior_m.max()[d.axis] - 0.05;
    for (int hinge = 0; hinge < 2; ++hinge) {
      const double a0 = hinge == 0 ? d.lo_m - w : d.hi_m, a1 = a0 + w;
      if (a0 < room_lo || a1 > room_hi) continue;
      const Footprint leaf_area =
          RectFootprint(SpanRect(d.axis, a0, a1, face, leaf1 + n * kHandleDepthM));
      bool clear = true;
      for (const Doorway& other : layout.doorways) {
        if (&other == &d || other.axis != d.axis || other.line_m != d.line_m) continue;
        const Footprint zone = RectFootprint(SpanRect(d.axis, other.lo_m - 0.15, other.hi_m + 0.15,
                                                      face, face + n * kApproachDepthM));
        clear = clear && !FootprintsOverlap(leaf_area, zone, 0.0);
      }
      for (const Footprint& f : (*keep_out)[room]) {
        clear = clear && !FootprintsOverlap(leaf_area, f, 0.05);
      }
      if (!clear) continue;
      const double free_end = hinge == 0 ? a0 : a1, inward = hinge == 0 ? 1.0 : -1.0;
      flat.push_back({room, SpanRect(d.axis, a0, a1, leaf0, leaf1),
                      SpanRect(d.axis, free_end + inward * 0.06, free_end + inward * 0.18, leaf1,
                               leaf1 + n * kHandleDepthM)});
    }
    if (room == d.room_a) {
      const double along1 = d.lo_m - 0.005, along0 = along1 - kLeafThicknessM;
      fallback = {room, SpanRect(d.axis, along0, along1, face + n * 0.005, face + n * w),
                  SpanRect(d.axis, along0 - kHandleDepthM, along0, face + n * (w - 0.18),
                           face + n * (w - 0.06))};
    }
  }
  const Option choice =
      flat.empty() ? fallback : flat[UniformInt(rng, 0, static_cast<int>(flat.size()) - 1)];
  const Rgb leaf_rgb =
      Chance(rng, 0.5) ? PickColour(rng, WoodPalette()) : PickColour(rng, PaintPalette(), 6);
  SceneObject door;
  door.class_id = ToId(SemanticClass::kDoor);
  door.parts.push_back(SlabPart(choice.leaf, 0.01, config.door_height_m - 0.01, leaf_rgb));
  door.parts.push_back(SlabPart(choice.handle, 0.985, 1.015, PickColour(rng, MetalPalette(), 5)));
  objects->push_back(door);
  Eigen::AlignedBox2d area = choice.leaf;
  area.extend(choice.handle);
  (*keep_out)[choice.room].push_back(RectFootprint(area));
}

}  // namespace

Structure BuildStructure(const HouseConfig& config, const HouseLayout& layout, Rng* rng) {
  Structure s;
  s.keep_out.resize(layout.rooms.size());
  const std::vector<Opening> windows =
      rng->varied() ? PlanWindows(config, layout, rng) : std::vector<Opening>();
  AddWalls(config, layout, windows, rng, &s.objects);
  if (rng->varied()) AddColumns(config, layout, rng, &s.objects, &s.keep_out);
  const std::vector<Rgb> tiles = {{{200, 200, 195}}, {{180, 175, 170}}, {{225, 225, 220}}};
  for (const LayoutRoom& r : layout.rooms) {
    // Floors and ceilings span to the wall centrelines so that doorways have floor too.
    SceneObject floor;
    floor.class_id = ToId(SemanticClass::kFloor);
    const Rgb floor_rgb = r.type == RoomType::kKitchen ? PickColour(rng, tiles, 6)
                                                       : PickColour(rng, WoodPalette(), 8);
    floor.parts.push_back(SlabPart(r.centreline_m, -kFloorThicknessM, 0.0, floor_rgb));
    if (rng->varied() && Chance(rng, 0.35)) floor.parts.push_back(RugPart(r.interior_m, rng));
    s.objects.push_back(floor);
  }
  if (config.with_ceiling) {
    for (const LayoutRoom& r : layout.rooms) {
      SceneObject ceiling;
      ceiling.class_id = ToId(SemanticClass::kCeiling);
      const Rgb ceiling_rgb = rng->varied() ? WideColour(rng) : Rgb{{245, 245, 242}};
      ceiling.parts.push_back(SlabPart(r.centreline_m, config.wall_height_m,
                                       config.wall_height_m + kFloorThicknessM, ceiling_rgb));
      s.objects.push_back(ceiling);
    }
  }
  // Approach zones first, so that no leaf is put in front of another doorway.
  for (const Doorway& d : layout.doorways) {
    for (int room : {d.room_a, d.room_b}) {
      const int n = d.sideOf(layout.rooms[room]);
      const double face = d.line_m + n * 0.5 * config.wall_thickness_m;
      s.keep_out[room].push_back(
          RectFootprint(SpanRect(d.axis, d.lo_m - kApproachSideM, d.hi_m + kApproachSideM, face,
                                 face + n * kApproachDepthM)));
    }
  }
  std::vector<std::vector<Footprint>> leaves(layout.rooms.size());
  for (const Doorway& d : layout.doorways) {
    if (d.has_leaf) AddDoor(config, layout, d, rng, &s.objects, &leaves);
  }
  for (std::size_t r = 0; r < leaves.size(); ++r) {
    s.keep_out[r].insert(s.keep_out[r].end(), leaves[r].begin(), leaves[r].end());
  }
  return s;
}

}  // namespace asu::sim::house
