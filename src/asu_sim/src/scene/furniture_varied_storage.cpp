// Varied-style storage, electronics, lamps and plants. Carcasses are shallower than the footprint
// by the depth of their fronts (0.04 m), as in house_furniture_models.cpp.
#include <algorithm>
#include <cmath>

#include "furniture_varied.h"

namespace asu::sim::house {

namespace {

constexpr double kFrontDepthM = 0.04;

// A cabinet carcass w x d x h standing on a plinth, on legs or flush on the floor, with fronts
// (door_cols doors, drawer_rows rows of drawers, or both; at most 4 across).
FurnitureModel Cabinet(Rng* rng, SemanticClass c, const char* kind, double w, double d, double h,
                       int door_cols, int drawer_rows) {
  door_cols = std::min(door_cols, 4);
  FurnitureModel m;
  m.semantic_class = c;
  m.kind = kind;
  const Rgb body = WideColour(rng);
  const Rgb front = Chance(rng, 0.6) ? Shade(body, Uniform(rng, 0.85, 1.15)) : WideColour(rng);
  const Rgb handle = WideColour(rng);
  const Rgb* handles = Chance(rng, 0.6) ? &handle : nullptr;
  m.half_m = {0.5 * w, 0.5 * d};
  const int base = UniformInt(rng, 0, 2);  // 0 plinth, 1 legs, 2 flush
  const double base_h = base == 2 ? 0.0 : Uniform(rng, 0.06, 0.18);
  const double body_d = d - kFrontDepthM, body_y = -0.5 * kFrontDepthM;
  m.parts.push_back(
      BoxPart({0, body_y, 0.5 * (h + base_h)}, {w, body_d, h - base_h}, body));
  if (base == 0) {
    m.parts.push_back(BoxPart({0, body_y - 0.03, 0.5 * base_h}, {w - 0.06, body_d - 0.06, base_h},
                              Shade(body, 0.6)));
  } else if (base == 1) {
    std::vector<Part> legs;
    AddFourLegs(w, body_d, base_h, 0.04, 0.03, Chance(rng, 0.5), handle, &legs);
    for (Part& p : legs) p.T_map_part.translation().y() += body_y;
    m.parts.insert(m.parts.end(), legs.begin(), legs.end());
  }
  const double z0 = base_h + 0.01, z1 = h - 0.02;
  const double split = drawer_rows > 0 && door_cols > 0 ? z1 - 0.18 * drawer_rows : z0;
  if (drawer_rows > 0) {
    AddFronts(door_cols > 0 ? door_cols : std::min(2, static_cast<int>(w / 0.9) + 1),
              drawer_rows, w, 0.5 * d, door_cols > 0 ? split : z0, z1, front, handles, false,
              &m.parts);
  }
  if (door_cols > 0) {
    AddFronts(door_cols, 1, w, 0.5 * d, z0, drawer_rows > 0 ? split : z1, front, handles, true,
              &m.parts);
  }
  return m;
}

}  // namespace

FurnitureModel VariedKitchenCounter(Rng* rng, double max_width_m) {
  const double w = std::min(Uniform(rng, 0.9, 2.8), std::max(0.9, max_width_m));
  const int doors = std::max(1, static_cast<int>(std::round(w / Uniform(rng, 0.5, 0.8))));
  FurnitureModel m = Cabinet(rng, SemanticClass::kCabinet, "kitchen_counter", w,
                             Uniform(rng, 0.55, 0.68), Uniform(rng, 0.85, 0.95), doors,
                             UniformInt(rng, 0, 1));
  // A worktop over the whole footprint.
  const Part& carcass = m.parts.front();
  const double h = carcass.T_map_part.translation().z() + 0.5 * carcass.size_m.z();
  const double top_t = Uniform(rng, 0.02, 0.05);
  m.parts.push_back(
      BoxPart({0, 0, h + 0.5 * top_t}, {w, 2 * m.half_m.y(), top_t}, WideColour(rng)));
  return m;
}

FurnitureModel VariedSideboard(Rng* rng) {
  const double w = Uniform(rng, 0.8, 1.8);
  const bool drawers = Chance(rng, 0.4);
  return Cabinet(rng, SemanticClass::kCabinet, "sideboard", w, Uniform(rng, 0.38, 0.52),
                 Uniform(rng, 0.6, 1.0), drawers && Chance(rng, 0.5) ? 0 : UniformInt(rng, 2, 4),
                 drawers ? UniformInt(rng, 1, 3) : 0);
}

FurnitureModel VariedFilingCabinet(Rng* rng) {
  const int drawers = UniformInt(rng, 2, 4);
  return Cabinet(rng, SemanticClass::kCabinet, "filing_cabinet", Uniform(rng, 0.38, 0.55),
                 Uniform(rng, 0.45, 0.65), 0.29 * drawers + Uniform(rng, 0.03, 0.1), 0, drawers);
}

FurnitureModel VariedBookshelf(Rng* rng) {
  FurnitureModel m;
  m.semantic_class = SemanticClass::kBookshelf;
  m.kind = "bookshelf";
  const double w = Uniform(rng, 0.5, 1.6), d = Uniform(rng, 0.24, 0.42), h = Uniform(rng, 0.8, 2.2);
  const double board_t = Uniform(rng, 0.015, 0.04);
  const bool back = Chance(rng, 0.75);
  const double back_t = back ? 0.01 : 0.0;
  const int shelves = std::clamp(static_cast<int>(h / Uniform(rng, 0.28, 0.45)), 2, 6);
  const Rgb wood = WideColour(rng);
  m.half_m = {0.5 * w, 0.5 * d};
  for (int s : {-1, 1}) {
    m.parts.push_back(BoxPart({s * 0.5 * (w - board_t), 0, 0.5 * h}, {board_t, d, h}, wood));
  }
  const double inner_w = w - 2 * board_t;
  if (back) {
    m.parts.push_back(BoxPart({0, -0.5 * d + 0.5 * back_t, 0.5 * h}, {inner_w, back_t, h}, wood));
  }
  const double pitch = (h - board_t) / shelves;
  const double fill = Uniform(rng, 0.6, 1.0);  // how full of books this shelf is kept
  for (int i = 0; i <= shelves; ++i) {
    const double z = 0.5 * board_t + i * pitch;
    m.parts.push_back(BoxPart({0, 0.5 * back_t, z}, {inner_w, d - back_t, board_t}, wood));
    if (i == shelves) break;
    const double free_h = pitch - board_t;
    if (!Chance(rng, fill)) {  // an ornament or a box instead of books
      AddClutter(0, 0.5 * back_t, z + 0.5 * board_t, inner_w - 0.04, d - back_t - 0.02,
                 free_h - 0.02, 1, rng, &m.parts);
      continue;
    }
    double x = -0.5 * inner_w + Uniform(rng, 0.0, 0.06);
    const int runs = UniformInt(rng, 1, 3);  // runs of books of one height
    for (int r = 0; r < runs; ++r) {
      const double run_w = Uniform(rng, 0.2, 0.6) * inner_w;
      if (x + run_w > 0.5 * inner_w - 0.01) break;
      const double bh = Uniform(rng, 0.55, 0.92) * free_h;
      const double bd = Uniform(rng, 0.6, 0.95) * (d - back_t);
      m.parts.push_back(BoxPart({x + 0.5 * run_w, -0.5 * d + back_t + 0.5 * bd,
                                 z + 0.5 * board_t + 0.5 * bh},
                                {run_w, bd, bh}, WideColour(rng)));
      x += run_w + Uniform(rng, 0.0, 0.12);
    }
  }
  return m;
}

FurnitureModel VariedTelevision(Rng* rng) {
  FurnitureModel m;
  m.semantic_class = SemanticClass::kTelevision;
  m.kind = "television";
  const double w = Uniform(rng, 0.7, 1.6), sh = w * Uniform(rng, 0.52, 0.62);
  const double depth = Uniform(rng, 0.03, 0.09), centre_z = Uniform(rng, 0.8, 1.25);
  const double base_d = Uniform(rng, 0.28, 0.4);
  const Rgb frame = Chance(rng, 0.7) ? Rgb{{25, 25, 28}} : WideColour(rng);
  const Rgb glass = {{12, 12, 16}};
  m.half_m = {0.5 * w, 0.5 * base_d};
  const double column_top = centre_z - 0.3 * sh;
  if (Chance(rng, 0.5)) {  // a plate and a column
    const double base_w = Uniform(rng, 0.35, 0.7);
    m.parts.push_back(BoxPart({0, 0, 0.015}, {std::min(base_w, w), base_d, 0.03}, frame));
    m.parts.push_back(
        BoxPart({0, -0.05, 0.5 * column_top}, {0.08, 0.05, column_top - 0.03}, frame));
  } else {  // two feet with posts near the ends
    for (int s : {-1, 1}) {
      const double x = s * 0.35 * w;
      m.parts.push_back(BoxPart({x, 0, 0.015}, {0.06, base_d, 0.03}, frame));
      m.parts.push_back(
          BoxPart({x, -0.05, 0.5 * column_top}, {0.04, 0.03, column_top - 0.03}, frame));
    }
  }
  m.parts.push_back(BoxPart({0, -0.01, centre_z}, {w, depth, sh}, frame));
  m.parts.push_back(BoxPart({0, 0.5 * depth - 0.01 + 0.003, centre_z},
                            {w - Uniform(rng, 0.01, 0.05), 0.006, sh - 0.03}, glass));
  return m;
}

FurnitureModel VariedFloorLamp(Rng* rng) {
  FurnitureModel m;
  m.semantic_class = SemanticClass::kLamp;
  m.kind = "floor_lamp";
  const double base_r = Uniform(rng, 0.1, 0.2), pole_h = Uniform(rng, 1.1, 1.7);
  const double shade_r = Uniform(rng, 0.12, 0.26), shade_h = Uniform(rng, 0.15, 0.4);
  const Rgb metal = WideColour(rng), shade = WideColour(rng);
  const double r = std::max(base_r, shade_r);
  m.half_m = {r, r};
  if (Chance(rng, 0.7)) {
    m.parts.push_back(CylinderPart({0, 0, 0.015}, base_r, 0.03, metal));
  } else {
    m.parts.push_back(BoxPart({0, 0, 0.015}, {1.4 * base_r, 1.4 * base_r, 0.03}, metal));
  }
  m.parts.push_back(CylinderPart({0, 0, 0.03 + 0.5 * pole_h}, Uniform(rng, 0.01, 0.025), pole_h,
                                 metal));
  const int style = UniformInt(rng, 0, 2);
  const double top = 0.03 + pole_h;
  if (style == 0) {
    m.parts.push_back(CylinderPart({0, 0, top - 0.3 * shade_h}, shade_r, shade_h, shade));
  } else if (style == 1) {  // a tapered shade as two stacked drums
    m.parts.push_back(CylinderPart({0, 0, top - 0.5 * shade_h}, shade_r, 0.5 * shade_h, shade));
    m.parts.push_back(CylinderPart({0, 0, top}, 0.7 * shade_r, 0.5 * shade_h, shade));
  } else {  // a globe
    m.parts.push_back(SpherePart({0, 0, top + 0.6 * shade_r}, shade_r, shade));
  }
  return m;
}

FurnitureModel VariedPlant(Rng* rng) {
  FurnitureModel m;
  m.semantic_class = SemanticClass::kPlant;
  const double pot_r = Uniform(rng, 0.1, 0.25), pot_h = Uniform(rng, 0.2, 0.5);
  const Rgb pot = WideColour(rng);
  // Foliage stays green (a plant's colour is a fact of the world, not of our palettes), over a
  // wide range of greens.
  auto green = [rng]() {
    return Rgb{{static_cast<std::uint8_t>(UniformInt(rng, 20, 120)),
                static_cast<std::uint8_t>(UniformInt(rng, 70, 180)),
                static_cast<std::uint8_t>(UniformInt(rng, 20, 100))}};
  };
  if (Chance(rng, 0.3)) {
    m.parts.push_back(BoxPart({0, 0, 0.5 * pot_h}, {1.6 * pot_r, 1.6 * pot_r, pot_h}, pot));
  } else {
    m.parts.push_back(CylinderPart({0, 0, 0.5 * pot_h}, pot_r, pot_h, pot));
  }
  double top_z = pot_h, reach = pot_r;
  const int style = UniformInt(rng, 0, 2);
  m.kind = style == 0 ? "tree_plant" : (style == 1 ? "bush_plant" : "column_plant");
  if (style == 0) {
    const double trunk_h = Uniform(rng, 0.4, 1.0);
    m.parts.push_back(CylinderPart({0, 0, pot_h + 0.5 * trunk_h}, 0.025, trunk_h, {{100, 70, 40}}));
    top_z += trunk_h;
  }
  if (style == 2) {  // tall leaves or a cactus: a slim upright cylinder
    const double lr = Uniform(rng, 0.6, 0.9) * pot_r, lh = Uniform(rng, 0.4, 1.0);
    m.parts.push_back(CylinderPart({0, 0, pot_h + 0.5 * lh}, lr, lh, green()));
  } else {
    const int blobs = UniformInt(rng, 1, 3);
    const double r1 = Uniform(rng, 1.0, 1.7) * pot_r;
    m.parts.push_back(SpherePart({0, 0, top_z + 0.8 * r1}, r1, green()));
    reach = std::max(reach, r1);
    for (int i = 1; i < blobs; ++i) {
      const double r2 = Uniform(rng, 0.5, 0.8) * r1, a = Uniform(rng, -M_PI, M_PI);
      const Eigen::Vector2d off = 0.5 * r1 * Eigen::Vector2d(std::cos(a), std::sin(a));
      m.parts.push_back(SpherePart({off.x(), off.y(), top_z + (0.9 + 0.5 * i) * r1}, r2, green()));
      reach = std::max(reach, off.cwiseAbs().maxCoeff() + r2);
    }
  }
  m.half_m = {std::max(reach, 0.8 * pot_r), std::max(reach, 0.8 * pot_r)};
  return m;
}

FurnitureModel VariedNightStand(Rng* rng) {
  const int style = UniformInt(rng, 0, 2);  // drawers, a door, or a drawer over an open shelf
  return Cabinet(rng, SemanticClass::kNightStand, "night_stand", Uniform(rng, 0.35, 0.6),
                 Uniform(rng, 0.32, 0.48), Uniform(rng, 0.4, 0.7), style == 1 ? 1 : 0,
                 style == 0 ? UniformInt(rng, 1, 3) : (style == 2 ? 1 : 0));
}

FurnitureModel VariedWardrobe(Rng* rng) {
  const double w = Uniform(rng, 0.6, 2.2);
  const int doors = std::clamp(static_cast<int>(std::round(w / Uniform(rng, 0.4, 0.7))), 1, 4);
  return Cabinet(rng, SemanticClass::kCabinet, "wardrobe", w, Uniform(rng, 0.5, 0.66),
                 Uniform(rng, 1.7, 2.2), doors, Chance(rng, 0.3) ? 1 : 0);
}

FurnitureModel VariedDresser(Rng* rng) {
  const double w = Uniform(rng, 0.7, 1.6);
  return Cabinet(rng, SemanticClass::kOtherFurniture, "dresser", w, Uniform(rng, 0.4, 0.55),
                 Uniform(rng, 0.7, 1.25), 0, UniformInt(rng, 2, 5));
}

}  // namespace asu::sim::house
