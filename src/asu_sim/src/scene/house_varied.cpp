// The varied style's whole-house steps. Screens are clutter with a class of their own; all other
// clutter (books, boxes, vases, small plants on tables, desks, shelves and cabinets) is built into
// the furniture models as parts of the piece it stands on, so it takes that piece's class: our
// catalog has no class for small objects (NYU40's "books" and "otherprop"), and a voxel of a book
// on a shelf is best called part of the shelf.
#include "house_varied.h"

#include <algorithm>
#include <numeric>

#include "furniture_varied.h"

namespace asu::sim::house {

namespace {

// The limits of a varied house (house_furnish.cpp stops its extras at 360 parts and 7000
// triangles; the trim, screens, clutter and pictures keep within these).
constexpr std::size_t kMaxHouseParts = 400;
constexpr std::size_t kMaxHouseTriangles = 9000;     // of primitives
constexpr std::size_t kMaxHouseAllTriangles = 12000;  // with library meshes

// Parts, triangles of the primitives (library meshes have a budget of their own,
// house_library.h), and all triangles.
struct Cost {
  std::size_t parts = 0, triangles = 0, all_triangles = 0;
  void add(const SceneObject& o) {
    std::vector<WorldTriangle> scratch;
    for (const Part& p : o.parts) {
      const std::size_t before = scratch.size();
      AppendWorldTriangles(p, o.class_id, 0, 16, &scratch);
      if (p.shape != ShapeType::kMesh) triangles += scratch.size() - before;
    }
    parts += o.parts.size();
    all_triangles += scratch.size();
  }
};

Cost HouseCost(const std::vector<SceneObject>& structure, const Furnishing& furnishing) {
  Cost cost;
  for (const SceneObject& o : structure) cost.add(o);
  for (const SceneObject& o : furnishing.objects) cost.add(o);
  return cost;
}

bool WithinBudget(const Cost& c) {
  return c.parts <= kMaxHouseParts && c.triangles <= kMaxHouseTriangles &&
         c.all_triangles <= kMaxHouseAllTriangles;
}

// The highest upright box or cylinder top of the object between 0.3 and 1.3 m, at least 0.1 m^2
// (a cylinder counts by its inscribed square): the face frame (centre of the top face, z up, x
// and y along the part) and its extents. With only_topmost, nothing of the object may be higher
// (a bookshelf's inner boards hold books).
bool TopSurface(const SceneObject& o, bool only_topmost, Isometry3d* T_map_face,
                Eigen::Vector2d* size_m) {
  double best = -1.0, highest = 0.0;
  for (const Part& p : o.parts) highest = std::max(highest, PartBounds(p).max().z());
  for (const Part& p : o.parts) {
    if (p.shape != ShapeType::kBox && p.shape != ShapeType::kCylinder) continue;
    if (p.T_map_part.linear()(2, 2) < 0.999) continue;
    const Eigen::Vector2d size = p.shape == ShapeType::kBox
                                     ? Eigen::Vector2d(p.size_m.x(), p.size_m.y())
                                     : Eigen::Vector2d::Constant(std::sqrt(2.0) * p.size_m.x());
    const double top = p.T_map_part.translation().z() + 0.5 * p.size_m.z();
    if (top < 0.3 || top > 1.3 || size.prod() < 0.1 || top <= best) continue;
    best = top;
    *T_map_face = p.T_map_part;
    T_map_face->translation().z() = top;
    *size_m = size;
  }
  return best > 0.0 && (!only_topmost || best >= highest - 1e-6);
}

// How much of each end of a desk top is kept for clutter; the screen stays between.
double DeskEndWidth(double top_width_m) { return std::min(0.25, 0.2 * top_width_m); }

// A flat screen on a foot, in the frame of the desk top's upper face centre (+y the desk front).
std::vector<Part> ScreenParts(double top_width_m, double top_depth_m, Rng* rng) {
  const double room_m = top_width_m - 2 * DeskEndWidth(top_width_m) - 0.12;
  const double w = std::min(Uniform(rng, 0.45, 0.75), room_m);
  const double h = w * Uniform(rng, 0.5, 0.65);
  const double lift = Uniform(rng, 0.06, 0.16), y = -0.5 * top_depth_m + Uniform(rng, 0.1, 0.18);
  const Rgb body = Chance(rng, 0.7) ? Rgb{{25, 25, 28}} : WideColour(rng);
  const Rgb glass = {{12, 12, 16}};
  std::vector<Part> parts;
  parts.push_back(BoxPart({0, y, 0.008}, {0.22, 0.16, 0.016}, body));
  parts.push_back(BoxPart({0, y - 0.02, 0.5 * (lift + 0.016)}, {0.05, 0.03, lift}, body));
  parts.push_back(BoxPart({0, y + 0.01, lift + 0.5 * h}, {w, 0.03, h}, body));
  parts.push_back(BoxPart({0, y + 0.027, lift + 0.5 * h}, {w - 0.02, 0.004, h - 0.02}, glass));
  return parts;
}

}  // namespace

HouseConfig VariedDimensions(const HouseConfig& config, Rng* rng) {
  HouseConfig c = config;
  c.wall_height_m = Uniform(rng, 2.3, 3.2);
  c.wall_thickness_m = Uniform(rng, 0.08, std::min(0.25, 2.0 * config.robot_radius_m));
  c.door_height_m = Uniform(rng, 2.0, std::min(2.2, c.wall_height_m - 0.1));
  return c;
}

void TrimToBudget(const std::vector<SceneObject>& structure, Furnishing* furnishing) {
  Cost cost = HouseCost(structure, *furnishing);
  while (!furnishing->objects.empty() && !WithinBudget(cost)) {
    Cost last;
    last.add(furnishing->objects.back());
    cost.parts -= last.parts;
    cost.triangles -= last.triangles;
    cost.all_triangles -= last.all_triangles;
    furnishing->objects.pop_back();
    furnishing->room_of.pop_back();
  }
  furnishing->support_of.resize(std::min(furnishing->support_of.size(),
                                         furnishing->objects.size()));
}

void AddDeskScreens(const std::vector<SceneObject>& structure, Furnishing* furnishing, Rng* rng) {
  Cost cost = HouseCost(structure, *furnishing);
  furnishing->support_of.resize(furnishing->objects.size(), -1);
  const std::size_t pieces = furnishing->objects.size();
  for (std::size_t i = 0; i < pieces; ++i) {
    const SceneObject& desk = furnishing->objects[i];
    if (desk.class_id != ToId(SemanticClass::kDesk) || desk.parts.empty() || !Chance(rng, 0.75)) {
      continue;
    }
    const Part& top = desk.parts.front();
    SceneObject screen;
    screen.class_id = ToId(SemanticClass::kTelevision);
    Isometry3d T_map_face = top.T_map_part;
    T_map_face.translation() += T_map_face.linear() * Vector3d(0, 0, 0.5 * top.size_m.z());
    for (Part p : ScreenParts(top.size_m.x(), top.size_m.y(), rng)) {
      p.T_map_part = T_map_face * p.T_map_part;
      screen.parts.push_back(p);
    }
    Cost after = cost;
    after.add(screen);
    if (!WithinBudget(after)) break;
    cost = after;
    furnishing->objects.push_back(screen);
    furnishing->room_of.push_back(furnishing->room_of[i]);
    furnishing->support_of.push_back(static_cast<int>(i));
  }
}

void AddSurfaceClutter(const std::vector<SceneObject>& structure, Furnishing* furnishing,
                       Rng* rng) {
  Cost cost = HouseCost(structure, *furnishing);
  // In a random order, so that a house that runs out of budget is not cluttered room by room.
  std::vector<std::size_t> order(furnishing->objects.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), *rng);
  for (std::size_t i : order) {
    SceneObject& o = furnishing->objects[i];
    const SemanticClass c = static_cast<SemanticClass>(o.class_id);
    if (c != SemanticClass::kTable && c != SemanticClass::kDesk && c != SemanticClass::kCabinet &&
        c != SemanticClass::kNightStand && c != SemanticClass::kOtherFurniture &&
        c != SemanticClass::kBookshelf) {
      continue;
    }
    Isometry3d T_map_face;
    Eigen::Vector2d size;
    if (!Chance(rng, 0.7) ||
        !TopSurface(o, c == SemanticClass::kBookshelf, &T_map_face, &size)) {
      continue;
    }
    std::vector<Part> items;
    if (c == SemanticClass::kDesk) {  // the middle is for the screen and the keyboard
      const double end_w = DeskEndWidth(size.x());
      const double s = Chance(rng, 0.5) ? 1.0 : -1.0;
      AddClutter(s * 0.5 * (size.x() - end_w - 0.04), 0, 0, end_w, size.y() - 0.08, 0.3, 2, rng,
                 &items);
    } else {
      AddClutter(0, 0, 0, size.x() - 0.08, size.y() - 0.08, 0.35, 3, rng, &items);
    }
    SceneObject clutter;
    clutter.class_id = o.class_id;
    for (Part& p : items) {
      p.T_map_part = T_map_face * p.T_map_part;
      clutter.parts.push_back(p);
    }
    Cost after = cost;
    after.add(clutter);
    if (!WithinBudget(after)) continue;
    cost = after;
    o.parts.insert(o.parts.end(), clutter.parts.begin(), clutter.parts.end());
  }
}

void AddWallPictures(const std::vector<Room>& rooms, double wall_height_m,
                     std::vector<SceneObject>* objects, Rng* rng) {
  Cost cost;
  std::vector<Eigen::AlignedBox3d> furniture;  // bounds of everything standing in the rooms
  for (const SceneObject& o : *objects) {
    cost.add(o);
    const SemanticClass c = static_cast<SemanticClass>(o.class_id);
    if (c == SemanticClass::kWall || c == SemanticClass::kFloor || c == SemanticClass::kCeiling) {
      continue;
    }
    for (const Part& p : o.parts) furniture.push_back(PartBounds(p));
  }
  auto in_a_room = [&](const Eigen::Vector2d& q) {
    for (const Room& r : rooms) {
      if ((q.array() > r.min_m.array()).all() && (q.array() < r.max_m.array()).all()) return true;
    }
    return false;
  };
  for (SceneObject& wall : *objects) {
    if (wall.class_id != ToId(SemanticClass::kWall)) continue;
    const std::size_t boxes = wall.parts.size();
    for (std::size_t k = 0; k < boxes; ++k) {
      const Eigen::AlignedBox3d b = PartBounds(wall.parts[k]);
      const Vector3d size = b.sizes();
      const int along = size.x() >= size.y() ? 0 : 1, across = 1 - along;
      if (b.min().z() > 1e-6 || b.max().z() < wall_height_m - 1e-6 || size[along] < 1.0 ||
          size[along] < 3.0 * size[across] || !Chance(rng, 0.3)) {
        continue;
      }
      const double w = Uniform(rng, 0.3, std::min(1.4, size[along] - 0.4));
      const double h = Uniform(rng, 0.25, 0.9);
      const double z0 = Uniform(rng, 1.25, std::max(1.25, std::min(1.7, wall_height_m - 0.2 - h)));
      if (z0 + h > wall_height_m - 0.15) continue;
      const double depth = Uniform(rng, 0.025, 0.04);
      const int side = Chance(rng, 0.5) ? 1 : -1;
      const double face = side > 0 ? b.max()[across] : b.min()[across];
      const double mid = b.center()[along] + Uniform(rng, -0.5, 0.5) * (size[along] - w - 0.4);
      Eigen::Vector2d probe;
      probe[along] = mid;
      probe[across] = face + side * 0.3;
      if (!in_a_room(probe)) continue;
      Eigen::AlignedBox3d area;
      Vector3d lo, hi;
      lo[along] = mid - 0.5 * w - 0.05, hi[along] = mid + 0.5 * w + 0.05;
      lo[across] = std::min(face, face + side * (depth + 0.05));
      hi[across] = std::max(face, face + side * (depth + 0.05));
      lo.z() = z0 - 0.05, hi.z() = z0 + h + 0.05;
      area = Eigen::AlignedBox3d(lo, hi);
      bool clear = true;
      for (const Eigen::AlignedBox3d& f : furniture) clear = clear && !f.intersects(area);
      if (!clear) continue;
      auto slab = [&](double inset, double d, const Rgb& rgb) {
        Vector3d centre, extent;
        centre[along] = mid, extent[along] = w - 2 * inset;
        centre[across] = face + side * 0.5 * d, extent[across] = d;
        centre.z() = z0 + 0.5 * h, extent.z() = h - 2 * inset;
        return BoxPart(centre, extent, rgb);
      };
      SceneObject picture;
      picture.parts.push_back(slab(0.0, depth - 0.005, WideColour(rng)));
      Part canvas = slab(Uniform(rng, 0.02, 0.08), depth, WideColour(rng));
      canvas.texture.pattern = Chance(rng, 0.5) ? TexturePattern::kNoise : TexturePattern::kStripes;
      canvas.texture.scale_m = Uniform(rng, 0.02, 0.15);
      canvas.texture.axis = Chance(rng, 0.5) ? along : 2;
      canvas.texture.rgb2 = WideColour(rng);
      picture.parts.push_back(canvas);
      Cost after = cost;
      after.add(picture);
      if (!WithinBudget(after)) return;
      cost = after;
      wall.parts.insert(wall.parts.end(), picture.parts.begin(), picture.parts.end());
    }
  }
}

void AddTextures(std::vector<SceneObject>* objects, Rng* rng) {
  for (SceneObject& o : *objects) {
    const SemanticClass c = static_cast<SemanticClass>(o.class_id);
    Texture tex;
    const double pick = Uniform(rng, 0.0, 1.0);
    if (c == SemanticClass::kFloor) {
      if (pick < 0.35) {  // planks
        tex = {TexturePattern::kStripes, Uniform(rng, 0.08, 0.25), UniformInt(rng, 0, 1), {}};
      } else if (pick < 0.6) {  // tiles
        tex = {TexturePattern::kChecker, Uniform(rng, 0.2, 0.6), 0, {}};
      } else if (pick < 0.75) {
        tex = {TexturePattern::kNoise, Uniform(rng, 0.03, 0.3), 0, {}};
      }
    } else if (c == SemanticClass::kWall || c == SemanticClass::kCeiling) {
      if (pick < 0.2) {  // wallpaper stripes, alternating along the run
        tex = {TexturePattern::kStripes, Uniform(rng, 0.04, 0.3), -1, {}};
      } else if (pick < 0.35) {
        tex = {TexturePattern::kNoise, Uniform(rng, 0.05, 0.4), 0, {}};
      } else if (pick < 0.42) {
        tex = {TexturePattern::kChecker, Uniform(rng, 0.3, 0.8), 0, {}};
      }
    } else if (pick < 0.3) {  // furniture and doors: grain, weave, speckle
      const TexturePattern patterns[] = {TexturePattern::kStripes, TexturePattern::kChecker,
                                         TexturePattern::kNoise};
      tex = {patterns[UniformInt(rng, 0, 2)], Uniform(rng, 0.015, 0.15), UniformInt(rng, 0, 2),
             {}};
    }
    if (tex.pattern == TexturePattern::kNone) continue;
    const bool contrast = Chance(rng, 0.3);
    const Rgb second = WideColour(rng);
    const double shade = Chance(rng, 0.5) ? Uniform(rng, 0.55, 0.85) : Uniform(rng, 1.15, 1.5);
    const Rgb main = o.parts.front().rgb;
    for (Part& p : o.parts) {
      if (p.rgb != main) continue;  // the main material only: not window panes, handles, books
      p.texture = tex;
      if (tex.axis < 0) {  // along the longer horizontal side of the part
        p.texture.axis = std::abs(p.size_m.x()) >= std::abs(p.size_m.y()) ? 0 : 1;
      }
      p.texture.rgb2 = contrast ? second : Shade(p.rgb, shade);
    }
  }
}

}  // namespace asu::sim::house
