// Storage, electronics, lamps and plants. Fronts (doors, drawers, handles) sit inside the front
// edge of the footprint: the carcass is shallower than the footprint by the depth of its fittings.
#include <algorithm>
#include <cmath>

#include "furniture.h"
#include "furniture_varied.h"

namespace asu::sim::house {

namespace {

constexpr double kFittingDepthM = 0.04;  // front boards and handles together

// Handles for n equal doors or drawers across width w, at height z, on the front face.
void AddHandles(int n, double w, double d, double z, bool vertical, const Rgb& rgb,
                std::vector<Part>* parts) {
  const Vector3d size = vertical ? Vector3d(0.02, 0.025, 0.14) : Vector3d(0.12, 0.025, 0.02);
  for (int i = 0; i < n; ++i) {
    const double cell = w / n;
    // Doors open from the middle: the handle sits at the edge next to the neighbouring door.
    double x = -0.5 * w + (i + 0.5) * cell;
    if (vertical && n > 1) x += (i < n / 2 ? 0.35 : -0.35) * cell;
    parts->push_back(BoxPart({x, 0.5 * d - 0.0125, z}, size, rgb));
  }
}

}  // namespace

FurnitureModel MakeKitchenCounter(Rng* rng, double max_width_m) {
  if (rng->varied()) return VariedKitchenCounter(rng, max_width_m);
  FurnitureModel m;
  m.semantic_class = SemanticClass::kCabinet;
  m.kind = "kitchen_counter";
  const double w = std::min(Uniform(rng, 1.2, 2.6), std::max(0.9, max_width_m));
  const double d = 0.62, h = Uniform(rng, 0.88, 0.92), plinth = 0.1, top_t = 0.04;
  const Rgb front = PickColour(rng, PaintPalette());
  const Rgb stone = PickColour(rng, {{{60, 60, 60}}, {{220, 215, 205}}, {{150, 130, 110}}});
  const Rgb metal = PickColour(rng, MetalPalette(), 5);
  m.half_m = {0.5 * w, 0.5 * d};
  const double body_d = d - kFittingDepthM;
  m.parts.push_back(BoxPart({0, -0.5 * kFittingDepthM - 0.04, 0.5 * plinth},
                            {w - 0.04, body_d - 0.08, plinth}, metal));
  m.parts.push_back(BoxPart({0, -0.5 * kFittingDepthM, plinth + 0.5 * (h - top_t - plinth)},
                            {w, body_d, h - top_t - plinth}, front));
  m.parts.push_back(BoxPart({0, 0, h - 0.5 * top_t}, {w, d, top_t}, stone));
  const int doors = std::max(1, static_cast<int>(std::round(w / 0.6)));
  AddHandles(doors, w, d - 0.01, h - top_t - 0.1, false, metal, &m.parts);
  return m;
}

FurnitureModel MakeSideboard(Rng* rng) {
  if (rng->varied()) return VariedSideboard(rng);
  FurnitureModel m;
  m.semantic_class = SemanticClass::kCabinet;
  m.kind = "sideboard";
  const double w = Uniform(rng, 0.9, 1.6), d = Uniform(rng, 0.4, 0.48), h = Uniform(rng, 0.75, 0.9);
  const double leg_h = 0.12;
  const Rgb body =
      Chance(rng, 0.6) ? PickColour(rng, WoodPalette()) : PickColour(rng, PaintPalette());
  const Rgb metal = PickColour(rng, MetalPalette(), 5);
  m.half_m = {0.5 * w, 0.5 * d};
  const double body_d = d - kFittingDepthM;
  m.parts.push_back(
      BoxPart({0, -0.5 * kFittingDepthM, leg_h + 0.5 * (h - leg_h)}, {w, body_d, h - leg_h}, body));
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      m.parts.push_back(BoxPart(
          {sx * (0.5 * w - 0.05), -0.5 * kFittingDepthM + sy * (0.5 * body_d - 0.05), 0.5 * leg_h},
          {0.04, 0.04, leg_h}, body));
    }
  }
  const int doors = std::max(2, static_cast<int>(std::round(w / 0.45)));
  AddHandles(doors, w, d, leg_h + 0.7 * (h - leg_h), true, metal, &m.parts);
  return m;
}

FurnitureModel MakeFilingCabinet(Rng* rng) {
  if (rng->varied()) return VariedFilingCabinet(rng);
  FurnitureModel m;
  m.semantic_class = SemanticClass::kCabinet;
  m.kind = "filing_cabinet";
  const double w = Uniform(rng, 0.42, 0.5), d = Uniform(rng, 0.55, 0.62);
  const int drawers = UniformInt(rng, 2, 4);
  const double h = 0.33 * drawers + 0.03;
  const Rgb body = PickColour(rng, Chance(rng, 0.5) ? MetalPalette() : PaintPalette());
  const Rgb handle = PickColour(rng, MetalPalette(), 5);
  m.half_m = {0.5 * w, 0.5 * d};
  m.parts.push_back(BoxPart({0, -0.5 * kFittingDepthM, 0.5 * h}, {w, d - kFittingDepthM, h}, body));
  for (int i = 0; i < drawers; ++i) {
    m.parts.push_back(BoxPart({0, 0.5 * d - 0.0125, 0.33 * i + 0.25}, {0.14, 0.025, 0.03}, handle));
  }
  return m;
}

FurnitureModel MakeBookshelf(Rng* rng) {
  if (rng->varied()) return VariedBookshelf(rng);
  FurnitureModel m;
  m.semantic_class = SemanticClass::kBookshelf;
  m.kind = "bookshelf";
  const double w = Uniform(rng, 0.6, 1.2), d = Uniform(rng, 0.28, 0.38), h = Uniform(rng, 1.4, 2.0);
  const double board_t = 0.025, back_t = 0.01;
  const int shelves = std::clamp(static_cast<int>(h / 0.38), 3, 5);  // compartments
  const Rgb wood =
      Chance(rng, 0.7) ? PickColour(rng, WoodPalette()) : PickColour(rng, PaintPalette());
  m.half_m = {0.5 * w, 0.5 * d};
  for (int s : {-1, 1}) {
    m.parts.push_back(BoxPart({s * 0.5 * (w - board_t), 0, 0.5 * h}, {board_t, d, h}, wood));
  }
  const double inner_w = w - 2 * board_t;
  m.parts.push_back(BoxPart({0, -0.5 * d + 0.5 * back_t, 0.5 * h}, {inner_w, back_t, h}, wood));
  // Boards from the floor to the top, books standing on every board below the top.
  const double pitch = (h - board_t) / shelves;
  for (int i = 0; i <= shelves; ++i) {
    const double z = 0.5 * board_t + i * pitch;
    m.parts.push_back(BoxPart({0, 0.5 * back_t, z}, {inner_w, d - back_t, board_t}, wood));
    if (i == shelves) break;
    double x = -0.5 * inner_w + Uniform(rng, 0.01, 0.08);
    const int rows = UniformInt(rng, 1, 2);
    for (int b = 0; b < rows; ++b) {
      const double bw = Uniform(rng, 0.12, 0.32) * inner_w / 0.7;
      if (x + bw > 0.5 * inner_w - 0.01) break;
      const double bh = Uniform(rng, 0.6, 0.88) * (pitch - board_t);
      const double bd = Uniform(rng, 0.7, 0.9) * (d - back_t);
      m.parts.push_back(
          BoxPart({x + 0.5 * bw, -0.5 * d + back_t + 0.5 * bd, z + 0.5 * board_t + 0.5 * bh},
                  {bw, bd, bh}, PickColour(rng, FabricPalette(), 30)));
      x += bw + Uniform(rng, 0.02, 0.15);
    }
  }
  return m;
}

FurnitureModel MakeTelevision(Rng* rng) {
  if (rng->varied()) return VariedTelevision(rng);
  FurnitureModel m;
  m.semantic_class = SemanticClass::kTelevision;
  m.kind = "television";
  const double w = Uniform(rng, 0.9, 1.4), sh = 0.5625 * w, depth = 0.05;
  const double base_w = Uniform(rng, 0.5, 0.7), base_d = Uniform(rng, 0.32, 0.38);
  const double centre_z = Uniform(rng, 1.0, 1.15);
  const Rgb frame = PickColour(rng, MetalPalette(), 4);
  const Rgb glass = {{15, 15, 20}};
  m.half_m = {0.5 * std::max(w, base_w), 0.5 * base_d};
  // A floor stand: base plate, column, the panel with its darker glass on the front.
  m.parts.push_back(BoxPart({0, 0, 0.015}, {base_w, base_d, 0.03}, frame));
  const double column_top = centre_z - 0.2;
  m.parts.push_back(
      BoxPart({0, -0.06, 0.5 * (column_top + 0.03)}, {0.08, 0.05, column_top - 0.03}, frame));
  m.parts.push_back(BoxPart({0, -0.01, centre_z}, {w, depth, sh}, frame));
  m.parts.push_back(
      BoxPart({0, 0.5 * depth - 0.01 + 0.003, centre_z}, {w - 0.03, 0.006, sh - 0.03}, glass));
  return m;
}

FurnitureModel MakeFloorLamp(Rng* rng) {
  if (rng->varied()) return VariedFloorLamp(rng);
  FurnitureModel m;
  m.semantic_class = SemanticClass::kLamp;
  m.kind = "floor_lamp";
  const double base_r = Uniform(rng, 0.13, 0.16), pole_h = Uniform(rng, 1.3, 1.6);
  const double shade_r = Uniform(rng, 0.16, 0.22), shade_h = Uniform(rng, 0.24, 0.3);
  const Rgb metal = PickColour(rng, MetalPalette(), 5);
  const Rgb shade = PickColour(rng, {{{245, 235, 210}}, {{230, 230, 230}}, {{200, 170, 120}}});
  const double r = std::max(base_r, shade_r);
  m.half_m = {r, r};
  m.parts.push_back(CylinderPart({0, 0, 0.015}, base_r, 0.03, metal));
  m.parts.push_back(CylinderPart({0, 0, 0.03 + 0.5 * pole_h}, 0.013, pole_h, metal));
  m.parts.push_back(CylinderPart({0, 0, 0.03 + pole_h - 0.3 * shade_h}, shade_r, shade_h, shade));
  return m;
}

FurnitureModel MakePlant(Rng* rng) {
  if (rng->varied()) return VariedPlant(rng);
  FurnitureModel m;
  m.semantic_class = SemanticClass::kPlant;
  const double pot_r = Uniform(rng, 0.12, 0.2), pot_h = Uniform(rng, 0.25, 0.42);
  const Rgb pot =
      PickColour(rng, {{{170, 90, 60}}, {{230, 230, 225}}, {{60, 60, 65}}, {{120, 140, 160}}});
  const std::vector<Rgb> greens = {
      {{50, 120, 50}}, {{70, 140, 60}}, {{40, 95, 45}}, {{95, 150, 70}}};
  m.parts.push_back(CylinderPart({0, 0, 0.5 * pot_h}, pot_r, pot_h, pot));
  double top_z = pot_h, reach = pot_r;
  const bool tree = Chance(rng, 0.4);
  m.kind = tree ? "tree_plant" : "bush_plant";
  if (tree) {  // a trunk carries the foliage above head height of the pot
    const double trunk_h = Uniform(rng, 0.5, 0.9);
    m.parts.push_back(CylinderPart({0, 0, pot_h + 0.5 * trunk_h}, 0.025, trunk_h, {{100, 70, 40}}));
    top_z += trunk_h;
  }
  const double r1 = Uniform(rng, 1.1, 1.6) * pot_r;
  m.parts.push_back(SpherePart({0, 0, top_z + 0.8 * r1}, r1, PickColour(rng, greens)));
  reach = std::max(reach, r1);
  if (Chance(rng, 0.6)) {
    const double r2 = Uniform(rng, 0.55, 0.75) * r1, a = Uniform(rng, -M_PI, M_PI);
    const Eigen::Vector2d off = 0.45 * r1 * Eigen::Vector2d(std::cos(a), std::sin(a));
    m.parts.push_back(
        SpherePart({off.x(), off.y(), top_z + 1.5 * r1}, r2, PickColour(rng, greens)));
    reach = std::max(reach, off.cwiseAbs().maxCoeff() + r2);
  }
  m.half_m = {reach, reach};
  return m;
}

FurnitureModel MakeNightStand(Rng* rng) {
  if (rng->varied()) return VariedNightStand(rng);
  FurnitureModel m;
  m.semantic_class = SemanticClass::kNightStand;
  m.kind = "night_stand";
  const double w = Uniform(rng, 0.4, 0.55), d = Uniform(rng, 0.35, 0.45),
               h = Uniform(rng, 0.45, 0.6);
  const Rgb body =
      Chance(rng, 0.7) ? PickColour(rng, WoodPalette()) : PickColour(rng, PaintPalette());
  const Rgb front = PickColour(rng, std::vector<Rgb>{body}, 20);
  const Rgb metal = PickColour(rng, MetalPalette(), 5);
  m.half_m = {0.5 * w, 0.5 * d};
  m.parts.push_back(BoxPart({0, -0.5 * kFittingDepthM, 0.5 * h}, {w, d - kFittingDepthM, h}, body));
  m.parts.push_back(BoxPart({0, 0.5 * d - 0.035, h - 0.12}, {w - 0.04, 0.02, 0.16}, front));
  m.parts.push_back(BoxPart({0, 0.5 * d - 0.0125, h - 0.12}, {0.1, 0.025, 0.02}, metal));
  return m;
}

FurnitureModel MakeWardrobe(Rng* rng) {
  if (rng->varied()) return VariedWardrobe(rng);
  FurnitureModel m;
  // A cabinet, as the class map and Gazebo model libraries (PAL closet, wardrobe) name it.
  m.semantic_class = SemanticClass::kCabinet;
  m.kind = "wardrobe";
  const double w = Uniform(rng, 0.8, 2.0), d = Uniform(rng, 0.55, 0.65), h = Uniform(rng, 1.9, 2.2);
  const Rgb body =
      Chance(rng, 0.5) ? PickColour(rng, WoodPalette()) : PickColour(rng, PaintPalette());
  const Rgb metal = PickColour(rng, MetalPalette(), 5);
  const int doors = w > 1.3 ? 3 : 2;
  m.half_m = {0.5 * w, 0.5 * d};
  m.parts.push_back(BoxPart({0, -0.5 * kFittingDepthM, 0.5 * h}, {w, d - kFittingDepthM, h}, body));
  m.parts.push_back(BoxPart({0, -0.5 * kFittingDepthM, h - 0.03}, {w, d - kFittingDepthM, 0.06},
                            PickColour(rng, std::vector<Rgb>{body}, 25)));
  for (int i = 1; i < doors; ++i) {  // dark seams between the doors
    m.parts.push_back(BoxPart({-0.5 * w + i * w / doors, 0.5 * d - kFittingDepthM + 0.005, 0.5 * h},
                              {0.01, 0.01, h - 0.1}, {{40, 35, 30}}));
  }
  AddHandles(doors, w, d, 0.5 * h + 0.1, true, metal, &m.parts);
  return m;
}

FurnitureModel MakeDresser(Rng* rng) {
  if (rng->varied()) return VariedDresser(rng);
  FurnitureModel m;
  // NYU40 has a class of its own for dressers, which this catalog lacks (the class map agrees).
  m.semantic_class = SemanticClass::kOtherFurniture;
  m.kind = "dresser";
  const double w = Uniform(rng, 0.8, 1.4), d = Uniform(rng, 0.45, 0.5), h = Uniform(rng, 0.8, 1.0);
  const int drawers = UniformInt(rng, 3, 4);
  const Rgb body =
      Chance(rng, 0.7) ? PickColour(rng, WoodPalette()) : PickColour(rng, PaintPalette());
  const Rgb front = PickColour(rng, std::vector<Rgb>{body}, 20);
  const Rgb metal = PickColour(rng, MetalPalette(), 5);
  m.half_m = {0.5 * w, 0.5 * d};
  const double plinth = 0.08, pitch = (h - plinth - 0.03) / drawers;
  m.parts.push_back(BoxPart({0, -0.5 * kFittingDepthM, 0.5 * h}, {w, d - kFittingDepthM, h}, body));
  for (int i = 0; i < drawers; ++i) {
    const double z = plinth + (i + 0.5) * pitch;
    m.parts.push_back(BoxPart({0, 0.5 * d - 0.035, z}, {w - 0.05, 0.02, pitch - 0.025}, front));
    m.parts.push_back(BoxPart({0, 0.5 * d - 0.0125, z}, {0.16, 0.025, 0.02}, metal));
  }
  return m;
}

}  // namespace asu::sim::house
