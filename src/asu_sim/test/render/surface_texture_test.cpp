// Procedural part textures in rendered frames: the pattern is evaluated at the surface point each
// pixel sees, in the part frame; untextured parts keep their flat colour.
#include <gtest/gtest.h>

#include <cmath>

#include "asu_sim/renderer.h"
#include "box_ray_caster.h"

namespace asu::sim {
namespace {

using testing::BoxObject;
using testing::CameraPose;

const Vector3d kCentre(3.0, 0.0, 1.0);  // the front face is x = 2.5, y in [-1, 1], z in [0.5, 1.5]

RenderConfig NoiseFree() {
  RenderConfig config;
  config.noise.model = DepthNoiseModel::kNone;
  return config;
}

struct Counts {
  int red = 0, blue = 0, wrong = 0, seen = 0;
};

// Renders the box with the texture from (0, 0, 1) looking along +x and compares every pixel of
// the front face, away from pattern edges, with expected(p_part) (true: rgb2 expected).
template <typename Expected>
Counts RenderAndCompare(const Texture& texture, Expected expected) {
  Scene scene;
  scene.objects.push_back(
      BoxObject(1, ToId(SemanticClass::kWall), kCentre, Vector3d(1.0, 2.0, 1.0), {{200, 0, 0}}));
  scene.objects.back().parts.front().texture = texture;
  const RenderConfig config = NoiseFree();
  Renderer renderer(scene, config);
  const Isometry3d T_map_optical = CameraPose(Vector3d(0.0, 0.0, 1.0));
  RenderedFrame frame;
  renderer.render(T_map_optical, &frame);
  const PinholeCamera& cam = config.camera;
  Counts counts;
  for (int v = 0; v < frame.height_px; ++v) {
    for (int u = 0; u < frame.width_px; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * frame.width_px + u;
      if (frame.instance_id[i] != 1) continue;
      const double z = frame.depth_m[i];
      const Vector3d p_optical(z * (u - cam.cx_px) / cam.fx_px, z * (v - cam.cy_px) / cam.fy_px, z);
      const Vector3d p_part = T_map_optical * p_optical - kCentre;
      // Skip pixels within 1 cm of a cell edge on the face (y, z), where float rounding may
      // pick either side.
      const Eigen::Vector2d cell = p_part.tail<2>() / texture.scale_m;
      if (((cell.array() - cell.array().round()).abs() * texture.scale_m < 0.01).any()) continue;
      ++counts.seen;
      const std::uint8_t r = frame.rgb[3 * i], b = frame.rgb[3 * i + 2];
      const bool is_blue = b > r;
      counts.blue += is_blue;
      counts.red += !is_blue;
      counts.wrong += is_blue != expected(p_part);
    }
  }
  return counts;
}

Texture Make(TexturePattern pattern, double scale_m, int axis) {
  Texture t;
  t.pattern = pattern;
  t.scale_m = scale_m;
  t.axis = axis;
  t.rgb2 = {{0, 0, 200}};
  return t;
}

TEST(SurfaceTexture, CheckerFollowsTheSurfacePoint) {
  const double s = 0.25;
  const Counts c = RenderAndCompare(Make(TexturePattern::kChecker, s, 0), [s](const Vector3d& p) {
    return ((static_cast<int>(std::floor(p.y() / s)) + static_cast<int>(std::floor(p.z() / s))) &
            1) != 0;
  });
  EXPECT_GT(c.seen, 50000);
  EXPECT_EQ(c.wrong, 0);
  EXPECT_GT(c.red, 20000);
  EXPECT_GT(c.blue, 20000);
}

TEST(SurfaceTexture, StripesAlternateAcrossTheirAxisOnly) {
  const double s = 0.1;
  const Counts across = RenderAndCompare(
      Make(TexturePattern::kStripes, s, 1),
      [s](const Vector3d& p) { return (static_cast<int>(std::floor(p.y() / s)) & 1) != 0; });
  EXPECT_EQ(across.wrong, 0);
  EXPECT_GT(across.blue, 20000);
  // Stripes across x, the face's own normal: the face seen is plain.
  const Counts along = RenderAndCompare(Make(TexturePattern::kStripes, s, 0),
                                        [](const Vector3d&) { return false; });
  EXPECT_GT(along.seen, 50000);
  EXPECT_EQ(along.wrong, 0);
}

TEST(SurfaceTexture, NoiseMixesBothColoursAndNoneIsFlat) {
  const Counts noise =
      RenderAndCompare(Make(TexturePattern::kNoise, 0.1, 0), [](const Vector3d&) { return false; });
  EXPECT_GT(noise.blue, 5000);  // cells more blue than red
  EXPECT_GT(noise.red, 5000);
  Texture none = Make(TexturePattern::kNone, 0.1, 0);
  const Counts flat = RenderAndCompare(none, [](const Vector3d&) { return false; });
  EXPECT_GT(flat.seen, 50000);
  EXPECT_EQ(flat.wrong, 0);
}

}  // namespace
}  // namespace asu::sim
