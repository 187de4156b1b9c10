// Internal to the renderer: procedural surface textures (asu::sim::Texture) evaluated per pixel
// in the resolve pass, at the surface point the pixel sees, in the frame of the part it belongs to.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "asu_sim/scene.h"

namespace asu::sim::render_internal {

// A textured part as the resolve pass needs it: the pattern, and the part frame from the map.
struct TextureRecord {
  Texture texture;
  float inv_scale;
  Eigen::Matrix3f R_part_map;
  Eigen::Vector3f t_part_map;
};

// Per triangle: 0 for a flat colour, else (record index + 1) << 2 | the part axis closest to the
// triangle's normal (the axis a checker or noise pattern leaves out on that face).
inline std::uint32_t TextureRef(std::size_t record, int face_axis) {
  return static_cast<std::uint32_t>(record + 1) << 2 | static_cast<std::uint32_t>(face_axis);
}

// A cheap integer hash of a noise cell to [0, 1).
inline float CellNoise(int a, int b, int c) {
  std::uint32_t h = static_cast<std::uint32_t>(a) * 73856093u ^
                    static_cast<std::uint32_t>(b) * 19349663u ^
                    static_cast<std::uint32_t>(c) * 83492791u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return static_cast<float>(h & 0xffffu) * (1.0f / 65536.0f);
}

// floor() without a library call (the x86-64 baseline has no rounding instruction).
inline int FloorToInt(float x) {
  const int i = static_cast<int>(x);
  return i - (x < static_cast<float>(i));
}

// How much of rgb2 the pattern puts at the part-frame point p on a face across face_axis.
inline float PatternMix(const Texture& tex, float inv_scale, const Eigen::Vector3f& p,
                        int face_axis) {
  const int a = face_axis == 0 ? 1 : 0;
  const int b = face_axis == 2 ? 1 : 2;
  const int ca = FloorToInt(p[a] * inv_scale);
  const int cb = FloorToInt(p[b] * inv_scale);
  switch (tex.pattern) {
    case TexturePattern::kStripes:
      if (tex.axis == face_axis) return 0.0f;
      return static_cast<float>(FloorToInt(p[tex.axis] * inv_scale) & 1);
    case TexturePattern::kChecker:
      return static_cast<float>((ca + cb) & 1);
    case TexturePattern::kNoise:
      return CellNoise(ca, cb, face_axis);
    default:
      return 0.0f;
  }
}

// The colour (R | G << 8 | B << 16) at the optical-frame surface point p_optical on a face
// across face_axis of the textured part rec, with the flat-shading factor of its triangle.
inline std::uint32_t TexturedRgb(const TextureRecord& rec, const Eigen::Matrix3f& R_part_optical,
                                 const Eigen::Vector3f& t_part_optical, int face_axis,
                                 const Rgb& base, float shade, const Eigen::Vector3f& p_optical) {
  const Eigen::Vector3f p_part = R_part_optical * p_optical + t_part_optical;
  const float mix = PatternMix(rec.texture, rec.inv_scale, p_part, face_axis);
  std::uint32_t packed = 0;
  for (int c = 0; c < 3; ++c) {
    const float second = static_cast<float>(rec.texture.rgb2[c]);
    const float value = shade * (base[c] + mix * (second - base[c]));
    packed |= static_cast<std::uint32_t>(std::min(255.0f, value + 0.5f)) << (8 * c);
  }
  return packed;
}

}  // namespace asu::sim::render_internal
