// Wall helpers, windows and columns. Windows go only into outer walls (the layout is a rectangle
// cut into rooms, so an outer wall lies on the house's bounding rectangle) and never cross a
// room corner, so no interior wall ends at a window.
#include "house_openings.h"

#include <algorithm>
#include <cmath>

namespace asu::sim::house {

namespace {

constexpr int kMaxWindows = 6;
constexpr int kMaxColumns = 2;
constexpr double kWindowCornerM = 0.3;  // from a window to the wall face of the room's corner
constexpr double kColumnWallGapM = 1.0;

// Glass seen from inside by day: pale, little saturated, from grey-blue to near white.
Rgb GlassColour(Rng* rng) {
  const int v = UniformInt(rng, 150, 240);
  return {{static_cast<std::uint8_t>(v - UniformInt(rng, 0, 25)),
           static_cast<std::uint8_t>(v - UniformInt(rng, 0, 12)), static_cast<std::uint8_t>(v)}};
}

}  // namespace

Eigen::AlignedBox2d SpanRect(int axis, double along0, double along1, double across0,
                             double across1) {
  const Eigen::Vector2d a(std::min(along0, along1), std::min(across0, across1));
  const Eigen::Vector2d b(std::max(along0, along1), std::max(across0, across1));
  if (axis == 0) return Eigen::AlignedBox2d(a, b);
  return Eigen::AlignedBox2d(Eigen::Vector2d(a.y(), a.x()), Eigen::Vector2d(b.y(), b.x()));
}

Part SlabPart(const Eigen::AlignedBox2d& rect, double z0, double z1, const Rgb& rgb) {
  const Eigen::Vector2d c = rect.center(), s = rect.sizes();
  return BoxPart({c.x(), c.y(), 0.5 * (z0 + z1)}, {s.x(), s.y(), z1 - z0}, rgb);
}

Footprint RectFootprint(const Eigen::AlignedBox2d& rect) {
  Footprint f;
  f.centre_m = rect.center();
  f.half_m = 0.5 * rect.sizes();
  return f;
}

std::vector<Opening> PlanWindows(const HouseConfig& config, const HouseLayout& layout, Rng* rng) {
  std::vector<Opening> windows;
  if (layout.rooms.empty() || Chance(rng, 0.15)) return windows;  // some houses have none
  Eigen::AlignedBox2d house;
  for (const LayoutRoom& r : layout.rooms) house.extend(r.centreline_m);
  const double t = config.wall_thickness_m, h = config.wall_height_m;
  const double per_side = Uniform(rng, 0.35, 0.9);  // how generously this house is windowed
  for (const LayoutRoom& r : layout.rooms) {
    for (int axis = 0; axis < 2; ++axis) {
      const int across = 1 - axis;
      for (const double line : {r.centreline_m.min()[across], r.centreline_m.max()[across]}) {
        if (line != house.min()[across] && line != house.max()[across]) continue;
        const double lo = r.centreline_m.min()[axis] + 0.5 * t + kWindowCornerM;
        const double hi = r.centreline_m.max()[axis] - 0.5 * t - kWindowCornerM;
        if (hi - lo < 0.8 || !Chance(rng, per_side)) continue;
        const int count = hi - lo > 4.0 && Chance(rng, 0.5) ? 2 : 1;
        const double cell = (hi - lo) / count;
        const double sill = Uniform(rng, 0.3, 1.0);
        const double top = std::min(h - 0.15, sill + Uniform(rng, 0.9, 1.7));
        const double width = Uniform(rng, 0.6, std::min(1.8, cell - 0.2));
        for (int k = 0; k < count && static_cast<int>(windows.size()) < kMaxWindows; ++k) {
          const double mid = lo + (k + 0.5) * cell + Uniform(rng, -0.3, 0.3) * (cell - width);
          windows.push_back({mid - 0.5 * width, mid + 0.5 * width, sill, top, axis, line});
        }
      }
    }
  }
  return windows;
}

void AddWindowParts(int axis, double line_m, double thickness_m, double wall_height_m,
                    const Opening& w, const Rgb& wall_rgb, Rng* rng, std::vector<Part>* parts) {
  const double a0 = line_m - 0.5 * thickness_m, a1 = line_m + 0.5 * thickness_m;
  const double bar = Uniform(rng, 0.035, 0.08);
  const Rgb frame = Chance(rng, 0.5) ? Rgb{{235, 235, 232}} : WideColour(rng);
  const Eigen::AlignedBox2d full = SpanRect(axis, w.lo_m, w.hi_m, a0, a1);
  parts->push_back(SlabPart(full, 0.0, w.bottom_m, wall_rgb));
  if (w.top_m < wall_height_m) parts->push_back(SlabPart(full, w.top_m, wall_height_m, wall_rgb));
  // The frame fills the hole at a third of the wall's depth; the pane, smaller by the frame's
  // bars and a little thicker, shows through it on both sides.
  const double frame_half = std::max(0.02, thickness_m / 6.0);
  const double f0 = line_m - frame_half, f1 = line_m + frame_half;
  parts->push_back(SlabPart(SpanRect(axis, w.lo_m, w.hi_m, f0, f1), w.bottom_m, w.top_m, frame));
  parts->push_back(SlabPart(SpanRect(axis, w.lo_m + bar, w.hi_m - bar, f0 - 0.005, f1 + 0.005),
                            w.bottom_m + bar, w.top_m - bar, GlassColour(rng)));
}

Part RugPart(const Eigen::AlignedBox2d& interior_m, Rng* rng) {
  const Eigen::Vector2d room = interior_m.sizes();
  const Eigen::Vector2d size(Uniform(rng, 0.3, 0.7) * room.x(), Uniform(rng, 0.3, 0.7) * room.y());
  const Eigen::Vector2d free = room - size;
  const Eigen::Vector2d lo(interior_m.min().x() + Uniform(rng, 0.0, 1.0) * free.x(),
                           interior_m.min().y() + Uniform(rng, 0.0, 1.0) * free.y());
  Part rug = SlabPart(Eigen::AlignedBox2d(lo, lo + size), 0.0, 0.008, WideColour(rng));
  const int pattern = UniformInt(rng, 0, 3);  // none, stripes, checker, noise
  if (pattern > 0) {
    rug.texture.pattern = static_cast<TexturePattern>(pattern);
    rug.texture.scale_m = Uniform(rng, 0.03, 0.3);
    rug.texture.axis = UniformInt(rng, 0, 1);
    rug.texture.rgb2 = WideColour(rng);
  }
  return rug;
}

void AddColumns(const HouseConfig& config, const HouseLayout& layout, Rng* rng,
                std::vector<SceneObject>* objects, std::vector<std::vector<Footprint>>* keep_out) {
  int columns = 0;
  for (std::size_t r = 0; r < layout.rooms.size() && columns < kMaxColumns; ++r) {
    const Eigen::AlignedBox2d& in = layout.rooms[r].interior_m;
    if (in.sizes().minCoeff() < 3.6 || !Chance(rng, 0.3)) continue;
    const bool round = Chance(rng, 0.4);
    const double half = round ? Uniform(rng, 0.12, 0.22) : Uniform(rng, 0.12, 0.25);
    const double margin = kColumnWallGapM + half;
    for (int attempt = 0; attempt < 10; ++attempt) {
      const Eigen::Vector2d c(Uniform(rng, in.min().x() + margin, in.max().x() - margin),
                              Uniform(rng, in.min().y() + margin, in.max().y() - margin));
      Footprint f;
      f.centre_m = c;
      f.half_m = Eigen::Vector2d::Constant(half);
      bool clear = true;
      for (const Footprint& k : (*keep_out)[r]) clear = clear && !FootprintsOverlap(f, k, 0.3);
      if (!clear) continue;
      SceneObject column;
      column.class_id = ToId(SemanticClass::kWall);
      const Rgb rgb = WideColour(rng);
      const double h = config.wall_height_m;
      const Vector3d centre(c.x(), c.y(), 0.5 * h);
      column.parts.push_back(round ? CylinderPart(centre, half, h, rgb)
                                   : BoxPart(centre, {2 * half, 2 * half, h}, rgb));
      objects->push_back(column);
      (*keep_out)[r].push_back(f);
      ++columns;
      break;
    }
  }
}

}  // namespace asu::sim::house
