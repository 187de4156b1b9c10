// Random helpers, footprints, and the seating, table, desk, bed and sofa models. Sizes follow
// common furniture dimensions so that the rendered shapes look like what a NYU-trained eye expects.
#include "furniture.h"

#include <algorithm>
#include <cmath>

#include "furniture_varied.h"

namespace asu::sim::house {

double Uniform(Rng* rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(*rng);
}

int UniformInt(Rng* rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(*rng);
}

bool Chance(Rng* rng, double p) { return Uniform(rng, 0.0, 1.0) < p; }

Rgb PickColour(Rng* rng, const std::vector<Rgb>& palette, int jitter) {
  if (rng->varied() && palette.size() > 1) return WideColour(rng);
  const Rgb& base = palette[UniformInt(rng, 0, static_cast<int>(palette.size()) - 1)];
  Rgb out;
  for (int c = 0; c < 3; ++c) {
    out[c] =
        static_cast<std::uint8_t>(std::clamp(base[c] + UniformInt(rng, -jitter, jitter), 0, 255));
  }
  return out;
}

namespace {

Rgb FromHsv(double hue_deg, double sat, double val) {
  const double c = val * sat, h = std::fmod(hue_deg, 360.0) / 60.0;
  const double x = c * (1.0 - std::abs(std::fmod(h, 2.0) - 1.0)), m = val - c;
  double r = 0, g = 0, b = 0;
  if (h < 1) {
    r = c, g = x;
  } else if (h < 2) {
    r = x, g = c;
  } else if (h < 3) {
    g = c, b = x;
  } else if (h < 4) {
    g = x, b = c;
  } else if (h < 5) {
    r = x, b = c;
  } else {
    r = c, b = x;
  }
  auto byte = [m](double v) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(255.0 * (v + m)), 0L, 255L));
  };
  return {{byte(r), byte(g), byte(b)}};
}

}  // namespace

Rgb WideColour(Rng* rng) {
  const double kind = Uniform(rng, 0.0, 1.0);
  if (kind < 0.35) {  // near-neutral: black, greys, whites, slightly tinted
    return FromHsv(Uniform(rng, 0.0, 360.0), Uniform(rng, 0.0, 0.08), Uniform(rng, 0.08, 0.97));
  }
  if (kind < 0.6) {  // wood, leather, terracotta and sand tones
    return FromHsv(Uniform(rng, 15.0, 45.0), Uniform(rng, 0.25, 0.75), Uniform(rng, 0.2, 0.9));
  }
  return FromHsv(Uniform(rng, 0.0, 360.0), Uniform(rng, 0.1, 0.9), Uniform(rng, 0.15, 0.95));
}

Rgb Shade(const Rgb& rgb, double factor) {
  Rgb out;
  for (int c = 0; c < 3; ++c) {
    const long v = std::lround(factor * rgb[c] + (factor > 1.0 ? 10.0 : 0.0));
    out[c] = static_cast<std::uint8_t>(std::clamp(v, 0L, 255L));
  }
  return out;
}

const std::vector<Rgb>& WoodPalette() {
  static const std::vector<Rgb> p = {{{150, 111, 51}}, {{120, 81, 45}},   {{193, 154, 107}},
                                     {{101, 67, 33}},  {{222, 184, 135}}, {{160, 120, 90}}};
  return p;
}

const std::vector<Rgb>& FabricPalette() {
  static const std::vector<Rgb> p = {{{90, 110, 140}},  {{140, 60, 60}}, {{80, 120, 90}},
                                     {{170, 160, 140}}, {{60, 60, 70}},  {{180, 120, 60}},
                                     {{120, 90, 130}}};
  return p;
}

const std::vector<Rgb>& PaintPalette() {
  static const std::vector<Rgb> p = {{{235, 235, 230}}, {{200, 200, 200}}, {{70, 70, 75}},
                                     {{245, 240, 225}}, {{190, 210, 220}}, {{215, 200, 170}}};
  return p;
}

const std::vector<Rgb>& MetalPalette() {
  static const std::vector<Rgb> p = {{{170, 170, 175}}, {{80, 80, 85}}, {{40, 40, 40}}};
  return p;
}

std::array<Eigen::Vector2d, 4> FootprintCorners(const Footprint& f) {
  const Eigen::Vector2d ax(std::cos(f.yaw_rad), std::sin(f.yaw_rad));
  const Eigen::Vector2d ay(-ax.y(), ax.x());
  const Eigen::Vector2d u = ax * f.half_m.x(), v = ay * f.half_m.y();
  return {f.centre_m - u - v, f.centre_m + u - v, f.centre_m + u + v, f.centre_m - u + v};
}

bool FootprintsOverlap(const Footprint& a, const Footprint& b, double gap_m) {
  // Separating axis test on the four edge normals; each rectangle is grown by half the gap.
  const Footprint* rects[2] = {&a, &b};
  for (const Footprint* r : rects) {
    const Eigen::Vector2d ax(std::cos(r->yaw_rad), std::sin(r->yaw_rad));
    const Eigen::Vector2d axes[2] = {ax, Eigen::Vector2d(-ax.y(), ax.x())};
    for (const Eigen::Vector2d& n : axes) {
      double extent = 0.0;
      for (const Footprint* q : rects) {
        const Eigen::Vector2d qx(std::cos(q->yaw_rad), std::sin(q->yaw_rad));
        const Eigen::Vector2d qy(-qx.y(), qx.x());
        extent += std::abs(n.dot(qx)) * q->half_m.x() + std::abs(n.dot(qy)) * q->half_m.y();
      }
      if (std::abs(n.dot(b.centre_m - a.centre_m)) >= extent + gap_m) return false;
    }
  }
  return true;
}

Part BoxPart(const Vector3d& centre_m, const Vector3d& size_m, const Rgb& rgb) {
  Part p;
  p.shape = ShapeType::kBox;
  p.T_map_part.translation() = centre_m;
  p.size_m = size_m;
  p.rgb = rgb;
  return p;
}

Part CylinderPart(const Vector3d& centre_m, double radius_m, double length_m, const Rgb& rgb) {
  Part p;
  p.shape = ShapeType::kCylinder;
  p.T_map_part.translation() = centre_m;
  p.size_m = Vector3d(radius_m, radius_m, length_m);
  p.rgb = rgb;
  return p;
}

Part SpherePart(const Vector3d& centre_m, double radius_m, const Rgb& rgb) {
  Part p;
  p.shape = ShapeType::kSphere;
  p.T_map_part.translation() = centre_m;
  p.size_m = Vector3d::Constant(radius_m);
  p.rgb = rgb;
  return p;
}

SceneObject InstantiateModel(const FurnitureModel& model, const Pose2d& pose) {
  SceneObject o;
  o.class_id = ToId(model.semantic_class);
  const Isometry3d T_map_model = IsometryFromPose2d(pose);
  o.parts = model.parts;
  for (Part& p : o.parts) p.T_map_part = T_map_model * p.T_map_part;
  return o;
}

Footprint FootprintAt(const FurnitureModel& model, const Pose2d& pose) {
  Footprint f;
  f.centre_m = Eigen::Vector2d(pose.x_m, pose.y_m);
  f.yaw_rad = pose.yaw_rad;
  f.half_m = model.half_m;
  return f;
}

namespace {

// Four square legs under a w x d top, inset from its edges, from the floor to leg_top_m.
void AddLegs(double w, double d, double leg_top_m, double leg_m, double inset_m, const Rgb& rgb,
             std::vector<Part>* parts) {
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      const double x = sx * (0.5 * w - inset_m - 0.5 * leg_m);
      const double y = sy * (0.5 * d - inset_m - 0.5 * leg_m);
      parts->push_back(BoxPart({x, y, 0.5 * leg_top_m}, {leg_m, leg_m, leg_top_m}, rgb));
    }
  }
}

}  // namespace

FurnitureModel MakeDiningChair(Rng* rng) {
  if (rng->varied()) return VariedDiningChair(rng);
  FurnitureModel m;
  m.semantic_class = SemanticClass::kChair;
  m.kind = "dining_chair";
  const double w = Uniform(rng, 0.42, 0.5), d = Uniform(rng, 0.44, 0.52);
  const double seat_z = Uniform(rng, 0.43, 0.48), seat_t = 0.04;
  const double back_h = Uniform(rng, 0.35, 0.5);
  const Rgb wood = PickColour(rng, WoodPalette());
  const Rgb seat = Chance(rng, 0.5) ? wood : PickColour(rng, FabricPalette());
  m.half_m = {0.5 * w, 0.5 * d};
  m.parts.push_back(BoxPart({0, 0, seat_z - 0.5 * seat_t}, {w, d, seat_t}, seat));
  AddLegs(w, d, seat_z - seat_t, 0.035, 0.01, wood, &m.parts);
  m.parts.push_back(BoxPart({0, -0.5 * d + 0.02, seat_z + 0.5 * back_h}, {w, 0.04, back_h}, wood));
  return m;
}

FurnitureModel MakeOfficeChair(Rng* rng) {
  if (rng->varied()) return VariedOfficeChair(rng);
  FurnitureModel m;
  m.semantic_class = SemanticClass::kChair;
  m.kind = "office_chair";
  const double w = Uniform(rng, 0.46, 0.54), d = Uniform(rng, 0.46, 0.52);
  const double seat_z = Uniform(rng, 0.45, 0.52), base_r = Uniform(rng, 0.28, 0.32);
  const Rgb dark = PickColour(rng, MetalPalette(), 6);
  const Rgb fabric = PickColour(rng, FabricPalette());
  const double back_h = Uniform(rng, 0.45, 0.6);
  m.half_m = {std::max(0.5 * w, base_r), std::max(0.5 * d, base_r)};
  // Star base as two crossed bars, a gas column, the seat and a backrest on a post.
  m.parts.push_back(BoxPart({0, 0, 0.025}, {2 * base_r, 0.05, 0.05}, dark));
  m.parts.push_back(BoxPart({0, 0, 0.025}, {0.05, 2 * base_r, 0.05}, dark));
  m.parts.push_back(CylinderPart({0, 0, 0.5 * (seat_z - 0.08) + 0.04}, 0.025, seat_z - 0.08, dark));
  m.parts.push_back(BoxPart({0, 0, seat_z - 0.04}, {w, d, 0.08}, fabric));
  m.parts.push_back(
      BoxPart({0, -0.5 * d + 0.03, seat_z + 0.5 * back_h}, {w * 0.9, 0.06, back_h}, fabric));
  return m;
}

FurnitureModel MakeArmchair(Rng* rng) {
  if (rng->varied()) return VariedArmchair(rng);
  FurnitureModel m;
  m.semantic_class = SemanticClass::kChair;
  m.kind = "armchair";
  const double w = Uniform(rng, 0.7, 0.85), d = Uniform(rng, 0.7, 0.82);
  const double seat_z = Uniform(rng, 0.4, 0.45), arm_w = 0.12, arm_h = Uniform(rng, 0.58, 0.66);
  const double back_h = Uniform(rng, 0.75, 0.9), back_d = 0.16;
  const Rgb fabric = PickColour(rng, FabricPalette());
  const Rgb wood = PickColour(rng, WoodPalette());
  m.half_m = {0.5 * w, 0.5 * d};
  const double cushion_z0 = 0.12;
  m.parts.push_back(BoxPart({0, 0.5 * back_d, 0.5 * (seat_z + cushion_z0)},
                            {w - 2 * arm_w, d - back_d, seat_z - cushion_z0}, fabric));
  m.parts.push_back(BoxPart({0, -0.5 * d + 0.5 * back_d, 0.5 * (back_h + cushion_z0)},
                            {w, back_d, back_h - cushion_z0}, fabric));
  for (int s : {-1, 1}) {
    m.parts.push_back(BoxPart({s * 0.5 * (w - arm_w), 0.5 * back_d, 0.5 * (arm_h + cushion_z0)},
                              {arm_w, d - back_d, arm_h - cushion_z0}, fabric));
  }
  AddLegs(w, d, cushion_z0, 0.04, 0.02, wood, &m.parts);
  return m;
}

FurnitureModel MakeDiningTable(Rng* rng, double max_length_m) {
  if (rng->varied()) return VariedDiningTable(rng, max_length_m);
  FurnitureModel m;
  m.semantic_class = SemanticClass::kTable;
  m.kind = "dining_table";
  const double l = std::min(Uniform(rng, 1.2, 2.0), std::max(0.9, max_length_m));
  const double w = Uniform(rng, 0.8, 1.0), h = Uniform(rng, 0.73, 0.78), top_t = 0.04;
  const Rgb wood = PickColour(rng, WoodPalette());
  const Rgb legs = Chance(rng, 0.7) ? wood : PickColour(rng, MetalPalette(), 5);
  m.half_m = {0.5 * l, 0.5 * w};
  m.parts.push_back(BoxPart({0, 0, h - 0.5 * top_t}, {l, w, top_t}, wood));
  AddLegs(l, w, h - top_t, Uniform(rng, 0.05, 0.08), 0.05, legs, &m.parts);
  return m;
}

FurnitureModel MakeCoffeeTable(Rng* rng) {
  if (rng->varied()) return VariedCoffeeTable(rng);
  FurnitureModel m;
  m.semantic_class = SemanticClass::kTable;
  m.kind = "coffee_table";
  const double l = Uniform(rng, 0.9, 1.3), w = Uniform(rng, 0.5, 0.7), h = Uniform(rng, 0.4, 0.48);
  const Rgb wood = PickColour(rng, WoodPalette());
  m.half_m = {0.5 * l, 0.5 * w};
  m.parts.push_back(BoxPart({0, 0, h - 0.025}, {l, w, 0.05}, wood));
  AddLegs(l, w, h - 0.05, 0.05, 0.03, wood, &m.parts);
  if (Chance(rng, 0.5)) {  // a lower shelf between the legs
    m.parts.push_back(BoxPart({0, 0, 0.12}, {l - 0.16, w - 0.16, 0.02}, wood));
  }
  return m;
}

FurnitureModel MakeDesk(Rng* rng) {
  if (rng->varied()) return VariedDesk(rng);
  FurnitureModel m;
  m.semantic_class = SemanticClass::kDesk;
  m.kind = "desk";
  const double w = Uniform(rng, 1.2, 1.6), d = Uniform(rng, 0.6, 0.75),
               h = Uniform(rng, 0.72, 0.76);
  const double top_t = 0.03, panel_t = 0.03, block_w = Uniform(rng, 0.38, 0.45);
  const Rgb body =
      Chance(rng, 0.6) ? PickColour(rng, WoodPalette()) : PickColour(rng, PaintPalette());
  const Rgb handle = PickColour(rng, MetalPalette(), 5);
  const double under = h - top_t;
  m.half_m = {0.5 * w, 0.5 * d};
  m.parts.push_back(BoxPart({0, 0, h - 0.5 * top_t}, {w, d, top_t}, body));
  // A side panel on one end, a drawer block on the other, a modesty panel at the back.
  const int block_side = Chance(rng, 0.5) ? 1 : -1;
  m.parts.push_back(
      BoxPart({-block_side * 0.5 * (w - panel_t), 0, 0.5 * under}, {panel_t, d, under}, body));
  const double block_x = block_side * 0.5 * (w - block_w);
  m.parts.push_back(BoxPart({block_x, -0.01, 0.5 * under}, {block_w, d - 0.04, under}, body));
  m.parts.push_back(BoxPart({0, -0.5 * d + 0.1, under - 0.2}, {w - 2 * panel_t, 0.02, 0.35}, body));
  const int drawers = UniformInt(rng, 2, 3);
  for (int i = 0; i < drawers; ++i) {
    const double z = under * (i + 0.5) / drawers;
    m.parts.push_back(BoxPart({block_x, 0.5 * d - 0.04, z}, {0.12, 0.02, 0.02}, handle));
  }
  return m;
}

FurnitureModel MakeBed(Rng* rng, double max_width_m) {
  if (rng->varied()) return VariedBed(rng, max_width_m);
  FurnitureModel m;
  m.semantic_class = SemanticClass::kBed;
  m.kind = "bed";
  const double widths[] = {0.9, 1.2, 1.4, 1.6, 1.8};
  double w = widths[UniformInt(rng, 0, 4)];
  while (w > max_width_m && w > 0.9) w -= 0.2;
  w += 0.1;  // the frame is a little wider than the mattress
  const double l = Uniform(rng, 2.05, 2.2), frame_h = Uniform(rng, 0.25, 0.35);
  const double mattress_t = Uniform(rng, 0.18, 0.25), head_t = 0.06,
               head_h = Uniform(rng, 0.85, 1.1);
  const Rgb wood = PickColour(rng, WoodPalette());
  const Rgb sheet = PickColour(rng, PaintPalette(), 8);
  const Rgb blanket = PickColour(rng, FabricPalette());
  m.half_m = {0.5 * w, 0.5 * l};
  const double body_l = l - head_t, body_y = 0.5 * head_t;
  m.parts.push_back(BoxPart({0, body_y, 0.5 * frame_h}, {w, body_l, frame_h}, wood));
  const double mattress_top = frame_h + mattress_t;
  m.parts.push_back(BoxPart({0, body_y, frame_h + 0.5 * mattress_t},
                            {w - 0.1, body_l - 0.06, mattress_t}, sheet));
  m.parts.push_back(BoxPart({0, -0.5 * l + 0.5 * head_t, 0.5 * head_h}, {w, head_t, head_h}, wood));
  // The blanket covers the foot two thirds, the pillow(s) lie at the head.
  const double blanket_l = 0.62 * body_l;
  m.parts.push_back(BoxPart({0, 0.5 * l - 0.5 * blanket_l - 0.02, mattress_top + 0.02},
                            {w - 0.06, blanket_l, 0.04}, blanket));
  const int pillows = w > 1.2 ? 2 : 1;
  const double pillow_w = (w - 0.2) / pillows - 0.05;
  for (int i = 0; i < pillows; ++i) {
    const double x = pillows == 1 ? 0.0 : (i == 0 ? -1 : 1) * 0.25 * (w - 0.2);
    m.parts.push_back(
        BoxPart({x, -0.5 * l + head_t + 0.25, mattress_top + 0.06}, {pillow_w, 0.38, 0.12}, sheet));
  }
  return m;
}

FurnitureModel MakeSofa(Rng* rng, double max_width_m) {
  if (rng->varied()) return VariedSofa(rng, max_width_m);
  FurnitureModel m;
  m.semantic_class = SemanticClass::kSofa;
  m.kind = "sofa";
  const double w = std::min(Uniform(rng, 1.6, 2.4), std::max(1.4, max_width_m));
  const double d = Uniform(rng, 0.85, 0.95), seat_z = Uniform(rng, 0.4, 0.46);
  const double back_h = Uniform(rng, 0.78, 0.9), back_d = Uniform(rng, 0.18, 0.24);
  const double arm_w = Uniform(rng, 0.15, 0.22), arm_h = Uniform(rng, 0.55, 0.65);
  const Rgb fabric = PickColour(rng, FabricPalette());
  const Rgb cushion = PickColour(rng, std::vector<Rgb>{fabric}, 15);
  m.half_m = {0.5 * w, 0.5 * d};
  const double inner_w = w - 2 * arm_w, seat_d = d - back_d, base_h = seat_z - 0.12;
  m.parts.push_back(BoxPart({0, 0.5 * back_d, 0.5 * base_h}, {inner_w, seat_d, base_h}, fabric));
  m.parts.push_back(
      BoxPart({0, -0.5 * d + 0.5 * back_d, 0.5 * back_h}, {w, back_d, back_h}, fabric));
  for (int s : {-1, 1}) {
    m.parts.push_back(BoxPart({s * 0.5 * (w - arm_w), 0.5 * back_d, 0.5 * arm_h},
                              {arm_w, seat_d, arm_h}, fabric));
  }
  const int cushions = inner_w > 1.5 ? 3 : 2;
  const double cw = inner_w / cushions;
  for (int i = 0; i < cushions; ++i) {
    const double x = -0.5 * inner_w + (i + 0.5) * cw;
    m.parts.push_back(
        BoxPart({x, 0.5 * back_d, base_h + 0.06}, {cw - 0.02, seat_d - 0.02, 0.12}, cushion));
  }
  return m;
}

}  // namespace asu::sim::house
