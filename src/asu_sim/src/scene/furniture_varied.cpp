// Varied-style seating, tables, desks, beds and sofas.
#include "furniture_varied.h"

#include <algorithm>
#include <cmath>

namespace asu::sim::house {

FurnitureModel VariedDiningChair(Rng* rng) {
  FurnitureModel m;
  m.semantic_class = SemanticClass::kChair;
  m.kind = "dining_chair";
  const double w = Uniform(rng, 0.38, 0.56), d = Uniform(rng, 0.4, 0.56);
  const double seat_z = Uniform(rng, 0.4, 0.5), seat_t = Uniform(rng, 0.025, 0.08);
  const double back_h = Uniform(rng, 0.22, 0.6);
  const Rgb frame = WideColour(rng), seat = Chance(rng, 0.5) ? frame : WideColour(rng);
  m.half_m = {0.5 * w, 0.5 * d};
  m.parts.push_back(BoxPart({0, 0, seat_z - 0.5 * seat_t}, {w, d, seat_t}, seat));
  const double leg = Uniform(rng, 0.025, 0.05);
  const int base = UniformInt(rng, 0, 9);
  if (base < 7) {
    AddFourLegs(w, d, seat_z - seat_t, leg, Uniform(rng, 0.0, 0.03), Chance(rng, 0.4), frame,
                &m.parts);
  } else if (base < 9) {  // a pedestal on a disc
    const double r = 0.5 * std::min(w, d) * Uniform(rng, 0.7, 0.95);
    m.parts.push_back(CylinderPart({0, 0, 0.01}, r, 0.02, frame));
    m.parts.push_back(CylinderPart({0, 0, 0.5 * seat_z}, Uniform(rng, 0.02, 0.04), seat_z - 0.04,
                                   frame));
  } else {  // sled: a runner and a post on each side
    for (int s : {-1, 1}) {
      const double x = s * (0.5 * w - 0.5 * leg);
      m.parts.push_back(BoxPart({x, 0, 0.5 * leg}, {leg, d, leg}, frame));
      m.parts.push_back(BoxPart({x, 0, 0.5 * seat_z}, {leg, leg, seat_z - seat_t}, frame));
    }
  }
  const double back_y = -0.5 * d + 0.02;
  if (Chance(rng, 0.6)) {  // a solid back panel
    m.parts.push_back(BoxPart({0, back_y, seat_z + 0.5 * back_h}, {w, 0.04, back_h}, frame));
  } else {  // two posts and rails
    for (int s : {-1, 1}) {
      m.parts.push_back(BoxPart({s * (0.5 * w - 0.02), back_y, seat_z + 0.5 * back_h},
                                {0.04, 0.04, back_h}, frame));
    }
    const int rails = UniformInt(rng, 1, 2);
    for (int i = 0; i < rails; ++i) {
      const double z = seat_z + back_h * (1.0 - (i + 0.5) * 0.5 / rails) - 0.03;
      m.parts.push_back(BoxPart({0, back_y, z}, {w - 0.08, 0.03, 0.06}, frame));
    }
  }
  if (Chance(rng, 0.25)) {  // arms: a panel on each side from the seat to the armrest
    const double arm_h = Uniform(rng, 0.18, 0.25);
    for (int s : {-1, 1}) {
      m.parts.push_back(BoxPart({s * (0.5 * w - 0.02), 0.02, seat_z + 0.5 * arm_h},
                                {0.04, d - 0.04, arm_h}, frame));
    }
  }
  return m;
}

FurnitureModel VariedOfficeChair(Rng* rng) {
  FurnitureModel m;
  m.semantic_class = SemanticClass::kChair;
  m.kind = "office_chair";
  const double w = Uniform(rng, 0.44, 0.58), d = Uniform(rng, 0.44, 0.56);
  const double seat_z = Uniform(rng, 0.42, 0.54), base_r = Uniform(rng, 0.26, 0.34);
  const double back_h = Uniform(rng, 0.35, 0.8), seat_t = Uniform(rng, 0.05, 0.1);
  const Rgb dark = WideColour(rng), fabric = WideColour(rng);
  m.half_m = {std::max(0.5 * w, base_r), std::max(0.5 * d, base_r)};
  const int spokes = Chance(rng, 0.6) ? 2 : UniformInt(rng, 4, 5);  // 2: two crossed bars
  const double turn = Uniform(rng, 0.0, M_PI);
  for (int i = 0; i < spokes && spokes == 2; ++i) {
    const double a = turn + 0.5 * M_PI * i;
    m.parts.push_back(RotatedBoxPart({0, 0, 0.02}, {1.9 * base_r * 0.7, 0.05, 0.04}, a, dark));
  }
  for (int i = 0; i < spokes && spokes > 2; ++i) {
    const double a = turn + 2.0 * M_PI * i / spokes;
    const double r = 0.5 * base_r;
    // Spokes end inside the square footprint whatever their direction.
    m.parts.push_back(RotatedBoxPart({r * std::cos(a) * 0.95, r * std::sin(a) * 0.95, 0.02},
                                     {base_r * 0.95, 0.045, 0.04}, a, dark));
  }
  m.parts.push_back(CylinderPart({0, 0, 0.5 * (seat_z - seat_t) + 0.025}, 0.025,
                                 seat_z - seat_t - 0.05, dark));
  m.parts.push_back(BoxPart({0, 0, seat_z - 0.5 * seat_t}, {w, d, seat_t}, fabric));
  const double back_d = Uniform(rng, 0.04, 0.08);
  m.parts.push_back(BoxPart({0, -0.5 * d + 0.5 * back_d, seat_z + 0.05 + 0.5 * back_h},
                            {w * Uniform(rng, 0.75, 1.0), back_d, back_h}, fabric));
  if (Chance(rng, 0.6)) {
    for (int s : {-1, 1}) {
      m.parts.push_back(BoxPart({s * (0.5 * w - 0.03), 0, seat_z + 0.11}, {0.05, 0.6 * d, 0.22},
                                dark));
    }
  }
  return m;
}

FurnitureModel VariedArmchair(Rng* rng) {
  FurnitureModel m;
  m.semantic_class = SemanticClass::kChair;
  m.kind = "armchair";
  const double w = Uniform(rng, 0.62, 0.95), d = Uniform(rng, 0.65, 0.9);
  const double seat_z = Uniform(rng, 0.38, 0.48), back_h = Uniform(rng, 0.65, 1.05);
  const double back_d = Uniform(rng, 0.1, 0.22);
  const bool arms = Chance(rng, 0.85);
  const double arm_w = arms ? Uniform(rng, 0.06, 0.2) : 0.0, arm_h = Uniform(rng, 0.52, 0.7);
  const Rgb fabric = WideColour(rng), wood = WideColour(rng);
  const bool legs = Chance(rng, 0.6);
  const double base_z = legs ? Uniform(rng, 0.06, 0.2) : 0.0;
  m.half_m = {0.5 * w, 0.5 * d};
  const double inner_w = w - 2 * arm_w;
  m.parts.push_back(BoxPart({0, 0.5 * back_d, 0.5 * (seat_z + base_z)},
                            {inner_w, d - back_d, seat_z - base_z}, fabric));
  m.parts.push_back(BoxPart({0, -0.5 * d + 0.5 * back_d, 0.5 * (back_h + base_z)},
                            {w, back_d, back_h - base_z}, fabric));
  if (arms) {
    for (int s : {-1, 1}) {
      m.parts.push_back(BoxPart({s * 0.5 * (w - arm_w), 0.5 * back_d, 0.5 * (arm_h + base_z)},
                                {arm_w, d - back_d, arm_h - base_z}, fabric));
    }
  }
  if (Chance(rng, 0.5)) {  // a loose seat cushion
    m.parts.push_back(BoxPart({0, 0.5 * back_d + 0.01, seat_z + 0.05},
                              {inner_w - 0.02, d - back_d - 0.03, 0.1}, Shade(fabric, 1.15)));
  }
  if (legs) AddFourLegs(w, d, base_z, 0.04, 0.02, Chance(rng, 0.5), wood, &m.parts);
  return m;
}

namespace {

// A table of length l, width w, height h: rectangular or round top, four legs, a pedestal or
// two trestles, maybe a lower shelf (between legs or trestles).
FurnitureModel Table(Rng* rng, const char* kind, double l, double w, double h,
                     double shelf_chance) {
  FurnitureModel m;
  m.semantic_class = SemanticClass::kTable;
  m.kind = kind;
  const bool round = Chance(rng, 0.3);
  if (round) l = w = std::min(l, std::max(w, 0.5 * (l + w)));
  const double top_t = Uniform(rng, 0.02, 0.06);
  const Rgb top = WideColour(rng), base = Chance(rng, 0.6) ? top : WideColour(rng);
  m.half_m = {0.5 * l, 0.5 * w};
  if (round) {
    m.parts.push_back(CylinderPart({0, 0, h - 0.5 * top_t}, 0.5 * l, top_t, top));
  } else {
    m.parts.push_back(BoxPart({0, 0, h - 0.5 * top_t}, {l, w, top_t}, top));
  }
  const int style = UniformInt(rng, 0, round ? 1 : 2);
  const double under = h - top_t;
  if (style == 0) {
    const double inset = round ? 0.15 * l : Uniform(rng, 0.0, 0.08);
    AddFourLegs(l, w, under, Uniform(rng, 0.03, 0.08), inset, Chance(rng, 0.4), base, &m.parts);
  } else if (style == 1) {  // pedestal on a foot
    const double foot = 0.5 * std::min(l, w) * Uniform(rng, 0.5, 0.8);
    m.parts.push_back(CylinderPart({0, 0, 0.015}, foot, 0.03, base));
    m.parts.push_back(CylinderPart({0, 0, 0.5 * under}, Uniform(rng, 0.03, 0.08), under, base));
  } else {  // trestles: a panel near each end on a foot bar
    const double panel = Uniform(rng, 0.03, 0.06);
    for (int s : {-1, 1}) {
      const double x = s * (0.5 * l - Uniform(rng, 0.1, 0.25));
      m.parts.push_back(BoxPart({x, 0, 0.5 * under}, {panel, 0.5 * w, under}, base));
      m.parts.push_back(BoxPart({x, 0, 0.025}, {0.08, w - 0.04, 0.05}, base));
    }
  }
  if (style != 1 && !round && Chance(rng, shelf_chance) && l > 0.5 && w > 0.4) {
    m.parts.push_back(BoxPart({0, 0, Uniform(rng, 0.1, 0.2)}, {l - 0.2, w - 0.2, 0.02}, base));
  }
  return m;
}

}  // namespace

FurnitureModel VariedDiningTable(Rng* rng, double max_length_m) {
  const double l = std::min(Uniform(rng, 0.9, 2.2), std::max(0.9, max_length_m));
  return Table(rng, "dining_table", l, std::min(l, Uniform(rng, 0.7, 1.05)),
               Uniform(rng, 0.7, 0.78), 0.0);
}

FurnitureModel VariedCoffeeTable(Rng* rng) {
  return Table(rng, "coffee_table", Uniform(rng, 0.6, 1.4), Uniform(rng, 0.45, 0.8),
               Uniform(rng, 0.32, 0.5), 0.4);
}

FurnitureModel VariedDesk(Rng* rng) {
  FurnitureModel m;
  m.semantic_class = SemanticClass::kDesk;
  m.kind = "desk";
  const double w = Uniform(rng, 1.0, 1.8), d = Uniform(rng, 0.55, 0.8), h = Uniform(rng, 0.7, 0.78);
  const double top_t = Uniform(rng, 0.02, 0.05);
  const Rgb body = WideColour(rng), frame = Chance(rng, 0.5) ? body : WideColour(rng);
  const Rgb handle = WideColour(rng);
  const double under = h - top_t;
  m.half_m = {0.5 * w, 0.5 * d};
  m.parts.push_back(BoxPart({0, 0, h - 0.5 * top_t}, {w, d, top_t}, body));  // parts[0]: the top
  const int style = UniformInt(rng, 0, 3);
  if (style == 0) {
    AddFourLegs(w, d, under, Uniform(rng, 0.03, 0.06), 0.02, Chance(rng, 0.3), frame, &m.parts);
  } else {
    // Side panels or drawer blocks at the ends: style 1 two panels, 2 a block and a panel,
    // 3 two blocks.
    for (int s : {-1, 1}) {
      const bool block = (style == 2 && s == 1) || style == 3;
      if (!block) {
        m.parts.push_back(
            BoxPart({s * (0.5 * w - 0.015), 0, 0.5 * under}, {0.03, d, under}, frame));
        continue;
      }
      const double bw = Uniform(rng, 0.35, 0.45);
      const double x = s * 0.5 * (w - bw);
      m.parts.push_back(BoxPart({x, -0.02, 0.5 * under}, {bw, d - 0.04, under}, frame));
      const int drawers = UniformInt(rng, 1, 3);
      std::vector<Part> fronts;
      AddFronts(1, drawers, bw, 0.5 * d, 0.02, under - 0.01, Shade(frame, 1.1), &handle, false,
                &fronts);
      for (Part& p : fronts) p.T_map_part.translation().x() += x;
      m.parts.insert(m.parts.end(), fronts.begin(), fronts.end());
    }
    if (Chance(rng, 0.6)) {  // modesty panel
      m.parts.push_back(BoxPart({0, -0.5 * d + 0.05, under - 0.2}, {w - 0.1, 0.02, 0.35}, frame));
    }
  }
  if (Chance(rng, 0.5)) {  // a keyboard in front of where the screen goes
    m.parts.push_back(BoxPart({Uniform(rng, -0.05, 0.05), 0.1 * d, h + 0.01}, {0.42, 0.14, 0.02},
                              Chance(rng, 0.6) ? Rgb{{30, 30, 32}} : WideColour(rng)));
  }
  return m;
}

FurnitureModel VariedBed(Rng* rng, double max_width_m) {
  FurnitureModel m;
  m.semantic_class = SemanticClass::kBed;
  m.kind = "bed";
  double w = Uniform(rng, 0.9, 2.0);
  w = std::max(1.0, std::min(w, max_width_m)) + 0.1;
  const double l = Uniform(rng, 2.0, 2.25), frame_h = Uniform(rng, 0.15, 0.45);
  const double mattress_t = Uniform(rng, 0.15, 0.3);
  const Rgb frame = WideColour(rng), sheet = WideColour(rng), blanket = WideColour(rng);
  const bool head = Chance(rng, 0.75), foot = Chance(rng, 0.3);
  const double head_t = head ? Uniform(rng, 0.04, 0.12) : 0.0, foot_t = foot ? 0.05 : 0.0;
  m.half_m = {0.5 * w, 0.5 * l};
  const double body_l = l - head_t - foot_t, body_y = 0.5 * (head_t - foot_t);
  const bool legs = Chance(rng, 0.4) && frame_h > 0.2;
  const double box_z0 = legs ? frame_h - 0.1 : 0.0;
  m.parts.push_back(BoxPart({0, body_y, 0.5 * (frame_h + box_z0)}, {w, body_l, frame_h - box_z0},
                            frame));
  if (legs) {
    std::vector<Part> leg_parts;
    AddFourLegs(w, body_l, box_z0, 0.06, 0.02, Chance(rng, 0.5), frame, &leg_parts);
    for (Part& p : leg_parts) p.T_map_part.translation().y() += body_y;
    m.parts.insert(m.parts.end(), leg_parts.begin(), leg_parts.end());
  }
  const double top = frame_h + mattress_t;
  m.parts.push_back(BoxPart({0, body_y, frame_h + 0.5 * mattress_t},
                            {w - 0.08, body_l - 0.04, mattress_t}, sheet));
  if (head) {
    const double head_h = top + Uniform(rng, 0.25, 0.8);
    m.parts.push_back(BoxPart({0, -0.5 * l + 0.5 * head_t, 0.5 * head_h}, {w, head_t, head_h},
                              Chance(rng, 0.7) ? frame : WideColour(rng)));
  }
  if (foot) {
    const double foot_h = top + Uniform(rng, -0.05, 0.25);
    m.parts.push_back(BoxPart({0, 0.5 * l - 0.025, 0.5 * foot_h}, {w, 0.05, foot_h}, frame));
  }
  if (Chance(rng, 0.75)) {
    const double blanket_l = Uniform(rng, 0.45, 0.8) * body_l;
    m.parts.push_back(BoxPart({0, body_y + 0.5 * body_l - 0.5 * blanket_l - 0.02, top + 0.02},
                              {w - 0.04, blanket_l, 0.04}, blanket));
  }
  const int pillows = std::min(w > 1.3 ? 3 : 1, UniformInt(rng, 1, 3));
  const double pillow_w = (w - 0.2) / pillows - 0.04;
  for (int i = 0; i < pillows; ++i) {
    const double x = -0.5 * (w - 0.2) + (i + 0.5) * (w - 0.2) / pillows;
    m.parts.push_back(BoxPart({x, -0.5 * l + head_t + 0.23, top + 0.06},
                              {pillow_w, Uniform(rng, 0.3, 0.42), 0.12},
                              Chance(rng, 0.5) ? sheet : WideColour(rng)));
  }
  return m;
}

FurnitureModel VariedSofa(Rng* rng, double max_width_m) {
  FurnitureModel m;
  m.semantic_class = SemanticClass::kSofa;
  m.kind = "sofa";
  const double w = std::min(Uniform(rng, 1.3, 2.6), std::max(1.3, max_width_m));
  const double d = Uniform(rng, 0.75, 1.0), seat_z = Uniform(rng, 0.36, 0.48);
  const double back_h = Uniform(rng, 0.65, 1.0), back_d = Uniform(rng, 0.12, 0.28);
  const int arm_style = UniformInt(rng, 0, 9);  // 0-6 two arms, 7 one, 8-9 none
  const int arms_n = arm_style < 7 ? 2 : (arm_style == 7 ? 1 : 0);
  const double arm_w = Uniform(rng, 0.08, 0.25), arm_h = Uniform(rng, 0.5, 0.72);
  const Rgb fabric = WideColour(rng);
  const Rgb cushion = Chance(rng, 0.7) ? Shade(fabric, Uniform(rng, 0.85, 1.15)) : WideColour(rng);
  const bool legs = Chance(rng, 0.5);
  const double base_z = legs ? Uniform(rng, 0.06, 0.16) : 0.0;
  m.half_m = {0.5 * w, 0.5 * d};
  const double left_arm = arms_n >= 1 ? arm_w : 0.0, right_arm = arms_n == 2 ? arm_w : 0.0;
  const double inner_w = w - left_arm - right_arm, inner_x = 0.5 * (left_arm - right_arm);
  const double seat_d = d - back_d, cushion_t = Uniform(rng, 0.08, 0.16);
  const double base_h = seat_z - cushion_t;
  m.parts.push_back(BoxPart({inner_x, 0.5 * back_d, 0.5 * (base_h + base_z)},
                            {inner_w, seat_d, base_h - base_z}, fabric));
  m.parts.push_back(BoxPart({0, -0.5 * d + 0.5 * back_d, 0.5 * (back_h + base_z)},
                            {w, back_d, back_h - base_z}, fabric));
  for (int s = 0; s < arms_n; ++s) {
    const double x = s == 0 ? -0.5 * w + 0.5 * arm_w : 0.5 * w - 0.5 * arm_w;
    m.parts.push_back(BoxPart({x, 0.5 * back_d, 0.5 * (arm_h + base_z)},
                              {arm_w, seat_d, arm_h - base_z}, fabric));
  }
  const int cushions = std::clamp(static_cast<int>(inner_w / Uniform(rng, 0.5, 1.0)), 1, 4);
  const double cw = inner_w / cushions;
  for (int i = 0; i < cushions; ++i) {
    const double x = inner_x - 0.5 * inner_w + (i + 0.5) * cw;
    m.parts.push_back(BoxPart({x, 0.5 * back_d, base_h + 0.5 * cushion_t},
                              {cw - 0.02, seat_d - 0.02, cushion_t}, cushion));
  }
  if (Chance(rng, 0.4) && seat_d > 0.5) {  // back cushions leaning on the back
    for (int i = 0; i < cushions; ++i) {
      const double x = inner_x - 0.5 * inner_w + (i + 0.5) * cw;
      const double ch = std::min(0.45, back_h - seat_z - 0.05);
      m.parts.push_back(BoxPart({x, -0.5 * d + back_d + 0.07, seat_z + 0.5 * ch},
                                {cw - 0.04, 0.14, ch}, cushion));
    }
  }
  if (legs) AddFourLegs(w, d, base_z, 0.04, 0.03, Chance(rng, 0.5), WideColour(rng), &m.parts);
  return m;
}

}  // namespace asu::sim::house
