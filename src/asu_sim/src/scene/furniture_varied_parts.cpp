// Varied-style part builders: rotated boxes, legs, door and drawer fronts, and small clutter.
#include <algorithm>
#include <cmath>

#include "furniture_varied.h"

namespace asu::sim::house {

Part RotatedBoxPart(const Vector3d& centre_m, const Vector3d& size_m, double yaw_rad,
                    const Rgb& rgb) {
  Part p = BoxPart(centre_m, size_m, rgb);
  p.T_map_part.linear() = Eigen::AngleAxisd(yaw_rad, Vector3d::UnitZ()).toRotationMatrix();
  return p;
}

void AddFourLegs(double w, double d, double top_z, double leg_m, double inset_m, bool round,
                 const Rgb& rgb, std::vector<Part>* parts) {
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      const Vector3d c(sx * (0.5 * w - inset_m - 0.5 * leg_m),
                       sy * (0.5 * d - inset_m - 0.5 * leg_m), 0.5 * top_z);
      parts->push_back(round ? CylinderPart(c, 0.5 * leg_m, top_z, rgb)
                             : BoxPart(c, {leg_m, leg_m, top_z}, rgb));
    }
  }
}

void AddClutter(double x, double y, double z, double w, double d, double max_h_m, int max_items,
                Rng* rng, std::vector<Part>* parts) {
  const int items = UniformInt(rng, 0, max_items);
  if (items == 0 || w < 0.15 || d < 0.12 || max_h_m < 0.05) return;
  const double slot = w / items;
  for (int i = 0; i < items; ++i) {
    if (!Chance(rng, 0.8)) continue;  // some slots stay empty
    const double cx = x - 0.5 * w + (i + 0.5) * slot;
    const double room_w = std::min(slot - 0.02, 0.4), room_d = std::min(d - 0.04, 0.4);
    if (room_w < 0.06 || room_d < 0.06) continue;
    const double cy = y + Uniform(rng, -0.5, 0.5) * (d - 0.04 - room_d);
    const Rgb rgb = WideColour(rng);
    const int kind = UniformInt(rng, 0, 4);
    if (kind == 0) {  // a stack of lying books
      const int books = UniformInt(rng, 1, 3);
      double top = z;
      for (int b = 0; b < books && top - z < max_h_m - 0.05; ++b) {
        const double t = Uniform(rng, 0.02, 0.05);
        const Vector3d size(room_w * Uniform(rng, 0.6, 1.0), room_d * Uniform(rng, 0.6, 1.0), t);
        parts->push_back(BoxPart({cx, cy, top + 0.5 * t}, size, b == 0 ? rgb : WideColour(rng)));
        top += t;
      }
    } else if (kind == 1) {  // a box
      const double h = std::min(max_h_m, Uniform(rng, 0.05, 0.3));
      const Vector3d size(room_w * Uniform(rng, 0.5, 1.0), room_d * Uniform(rng, 0.5, 1.0), h);
      parts->push_back(BoxPart({cx, cy, z + 0.5 * h}, size, rgb));
    } else if (kind == 2) {  // a vase or a bowl
      const double r = 0.5 * std::min(room_w, room_d) * Uniform(rng, 0.5, 1.0);
      const double h = std::min(max_h_m, Chance(rng, 0.5) ? Uniform(rng, 0.15, 0.35) : 0.6 * r);
      parts->push_back(CylinderPart({cx, cy, z + 0.5 * h}, r, h, rgb));
    } else if (kind == 3 && max_h_m > 0.2) {  // a small potted plant
      const double r = 0.5 * std::min(room_w, room_d) * Uniform(rng, 0.5, 0.8);
      const double pot_h = std::min(0.4 * max_h_m, Uniform(rng, 0.08, 0.16));
      parts->push_back(CylinderPart({cx, cy, z + 0.5 * pot_h}, r, pot_h, rgb));
      const double leaf_r = std::min({1.2 * r, 0.5 * std::min(room_w, room_d),
                                      0.5 * (max_h_m - pot_h)});
      const Rgb green = {{static_cast<std::uint8_t>(UniformInt(rng, 30, 110)),
                          static_cast<std::uint8_t>(UniformInt(rng, 90, 170)),
                          static_cast<std::uint8_t>(UniformInt(rng, 30, 90))}};
      parts->push_back(SpherePart({cx, cy, z + pot_h + leaf_r}, leaf_r, green));
    } else {  // standing books, side by side
      const int books = UniformInt(rng, 2, 5);
      const double h = std::min(max_h_m, Uniform(rng, 0.15, 0.3));
      const double t = std::min(0.05, room_w / books);
      for (int b = 0; b < books; ++b) {
        parts->push_back(BoxPart({cx - 0.5 * room_w + (b + 0.5) * t, cy, z + 0.5 * h * 0.95},
                                 {0.9 * t, std::min(room_d, 0.2), 0.95 * h}, WideColour(rng)));
      }
    }
  }
}

void AddFronts(int cols, int rows, double w, double front_y, double z0, double z1,
               const Rgb& front, const Rgb* handle, bool vertical_handles,
               std::vector<Part>* parts) {
  const double cw = w / cols, rh = (z1 - z0) / rows;
  for (int c = 0; c < cols; ++c) {
    for (int r = 0; r < rows; ++r) {
      const double x = -0.5 * w + (c + 0.5) * cw, z = z0 + (r + 0.5) * rh;
      parts->push_back(BoxPart({x, front_y - 0.03, z}, {cw - 0.01, 0.02, rh - 0.01}, front));
      if (handle == nullptr) continue;
      const double hx = vertical_handles && cols > 1 ? x + (c < cols / 2 ? 0.35 : -0.35) * cw : x;
      const Vector3d size = vertical_handles ? Vector3d(0.02, 0.02, std::min(0.14, 0.5 * rh))
                                             : Vector3d(std::min(0.14, 0.5 * cw), 0.02, 0.02);
      const double hz = vertical_handles ? z : z + 0.3 * rh;
      parts->push_back(BoxPart({hx, front_y - 0.01, hz}, size, *handle));
    }
  }
}

}  // namespace asu::sim::house
