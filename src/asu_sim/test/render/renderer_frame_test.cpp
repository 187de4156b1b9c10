// Whole frames: config validation, a furnished room against the ray caster from many poses,
// flat shading, noise on rendered depth, and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>
#include <string>

#include "asu_sim/renderer.h"
#include "box_ray_caster.h"

namespace asu::sim {
namespace {

using testing::BoxObject;
using testing::CameraPose;
using testing::CheckAgainstRayCaster;
using testing::FrameCheck;

bool Rejects(const RenderConfig& config, const std::string& field) {
  const Status status = config.validate();
  EXPECT_FALSE(status.ok()) << field;
  EXPECT_NE(status.message().find(field), std::string::npos) << status.message();
  return !status.ok();
}

TEST(RenderConfigTest, ValidateNamesTheBadField) {
  EXPECT_TRUE(RenderConfig().validate().ok());
  RenderConfig c;
  c.max_depth_m = c.min_depth_m;
  Rejects(c, "max_depth_m");
  c = RenderConfig();
  c.max_depth_m = std::nan("");
  Rejects(c, "max_depth_m");
  c = RenderConfig();
  c.min_depth_m = 0.0;
  Rejects(c, "min_depth_m");
  c = RenderConfig();
  c.near_clip_m = 0.0;
  Rejects(c, "near_clip_m");
  c = RenderConfig();
  c.near_clip_m = 0.6;  // beyond min_depth_m
  Rejects(c, "near_clip_m");
  c = RenderConfig();
  c.round_segments = 2;
  Rejects(c, "round_segments");
  c = RenderConfig();
  c.camera.width_px = 0;
  Rejects(c, "camera.width_px");
  c = RenderConfig();
  c.camera.fy_px = -1.0;
  Rejects(c, "camera.fy_px");
  c = RenderConfig();
  c.noise.sigma_m = -0.01;
  Rejects(c, "noise.sigma_m");
  c = RenderConfig();
  c.noise.kinect_sigma_per_m2 = std::nan("");
  Rejects(c, "noise.kinect_sigma_per_m2");
}

// A 6 x 8 m room (floor, ceiling, four walls) with box furniture of several classes.
Scene FurnishedRoom() {
  Scene scene;
  InstanceId id = 1;
  auto add = [&](SemanticClass c, const Vector3d& centre, const Vector3d& size) {
    scene.objects.push_back(BoxObject(id, ToId(c), centre, size,
                                      {{static_cast<std::uint8_t>(40 * id % 256), 120, 200}}));
    ++id;
  };
  add(SemanticClass::kFloor, {3, 4, -0.05}, {6.2, 8.2, 0.1});
  add(SemanticClass::kCeiling, {3, 4, 2.65}, {6.2, 8.2, 0.1});
  add(SemanticClass::kWall, {-0.05, 4, 1.3}, {0.1, 8.2, 2.6});
  add(SemanticClass::kWall, {6.05, 4, 1.3}, {0.1, 8.2, 2.6});
  add(SemanticClass::kWall, {3, -0.05, 1.3}, {6.2, 0.1, 2.6});
  add(SemanticClass::kWall, {3, 8.05, 1.3}, {6.2, 0.1, 2.6});
  add(SemanticClass::kTable, {2.0, 5.0, 0.72}, {1.2, 0.8, 0.05});
  add(SemanticClass::kTable, {2.5, 5.3, 0.35}, {0.06, 0.06, 0.7});
  add(SemanticClass::kBed, {4.8, 1.4, 0.3}, {2.0, 1.6, 0.6});
  add(SemanticClass::kCabinet, {0.3, 1.0, 0.9}, {0.5, 1.2, 1.8});
  add(SemanticClass::kChair, {3.2, 3.1, 0.45}, {0.45, 0.45, 0.9});
  add(SemanticClass::kSofa, {5.4, 6.5, 0.4}, {0.9, 2.0, 0.8});
  add(SemanticClass::kBookshelf, {3.0, 7.8, 1.0}, {1.5, 0.35, 2.0});
  return scene;
}

TEST(RendererFrameTest, FurnishedRoomMatchesTheRayCasterFromManyPoses) {
  const Scene scene = FurnishedRoom();
  RenderConfig config;
  config.noise.model = DepthNoiseModel::kNone;
  Renderer renderer(scene, config);
  EXPECT_EQ(renderer.numTriangles(), SceneTriangles(scene).size());
  RenderedFrame frame;
  int poses = 0;
  for (int k = 0; k < 6; ++k) {
    const double yaw = k * M_PI / 3.0;
    const Isometry3d T_map_optical =
        CameraPose(Vector3d(1.5 + 0.5 * std::cos(yaw), 3.8, 1.0), yaw, 0.1 * std::sin(yaw));
    renderer.render(T_map_optical, &frame);
    const FrameCheck check = CheckAgainstRayCaster(scene, config, T_map_optical, frame);
    EXPECT_EQ(check.mismatches, 0) << "yaw " << yaw;
    EXPECT_EQ(check.seen, check.checked) << "yaw " << yaw;  // a closed room: everything is seen
    EXPECT_GT(check.valid_depth, 200000) << "yaw " << yaw;
    EXPECT_LT(check.skipped, 15000) << "yaw " << yaw;
    ++poses;
  }
  EXPECT_EQ(poses, 6);
}

// The renderer skips the far faces of closed primitives; meshes are always drawn two-sided. The
// same triangles given as meshes must therefore give the very same images.
TEST(RendererFrameTest, ClosedPrimitivesRenderLikeTheirTwoSidedMeshes) {
  Scene primitives;
  auto add = [&](ShapeType shape, const Vector3d& centre, const Vector3d& size, double yaw,
                 double roll) {
    SceneObject object;
    object.instance_id = static_cast<InstanceId>(primitives.objects.size() + 1);
    object.class_id = ToId(SemanticClass::kOtherFurniture);
    Part part;
    part.shape = shape;
    part.T_map_part = MakeIsometryRpy(centre, roll, 0.2, yaw);
    part.size_m = size;
    part.rgb = {{90, static_cast<std::uint8_t>(30 * object.instance_id), 160}};
    object.parts.push_back(part);
    primitives.objects.push_back(object);
  };
  add(ShapeType::kBox, {3.0, 0.5, 1.0}, {0.8, 1.5, 0.6}, 0.4, 0.1);
  add(ShapeType::kBox, {3.3, 0.9, 1.2}, {0.5, 0.5, 0.5}, -0.3, 0.7);  // overlaps the first
  add(ShapeType::kCylinder, {2.5, -0.8, 0.9}, {0.3, 0.3, 1.6}, 0.0, 1.2);
  add(ShapeType::kCylinder, {1.2, 0.0, 1.0}, {0.6, 0.6, 0.4}, 0.5, 0.0);  // holds a camera
  add(ShapeType::kSphere, {2.0, 1.3, 1.1}, {0.4, 0.4, 0.4}, 0.0, 0.0);
  Scene meshes = primitives;
  for (SceneObject& object : meshes.objects) {
    std::vector<WorldTriangle> triangles;
    AppendWorldTriangles(object.parts[0], object.class_id, object.instance_id, 16, &triangles);
    auto mesh = std::make_shared<TriangleMesh>();
    for (const WorldTriangle& w : triangles) {
      const int first = static_cast<int>(mesh->vertices.size());
      for (const Eigen::Vector3f& v : w.v) mesh->vertices.push_back(v);
      mesh->triangles.emplace_back(first, first + 1, first + 2);
    }
    object.parts[0].shape = ShapeType::kMesh;
    object.parts[0].mesh = mesh;
    object.parts[0].T_map_part = Isometry3d::Identity();
  }
  RenderConfig config;
  config.noise.model = DepthNoiseModel::kNone;
  Renderer culled(primitives, config);
  Renderer two_sided(meshes, config);
  ASSERT_EQ(culled.numTriangles(), two_sided.numTriangles());
  RenderedFrame a, b;
  for (const Isometry3d& T_map_optical :
       {CameraPose(Vector3d(0.0, 0.0, 1.0)), CameraPose(Vector3d(0.5, 0.6, 1.4), -0.2, 0.3),
        CameraPose(Vector3d(1.2, 0.0, 1.0), 0.1),         // inside the short cylinder
        CameraPose(Vector3d(2.0, 0.87, 1.1), 1.5707963),  // 3 cm from the sphere
        CameraPose(Vector3d(5.0, 0.2, 1.0), M_PI)}) {     // from behind
    culled.render(T_map_optical, &a);
    two_sided.render(T_map_optical, &b);
    int seen = 0;
    for (std::uint16_t id : a.instance_id) seen += id != 0;
    EXPECT_GT(seen, 5000);
    EXPECT_EQ(std::memcmp(a.depth_m.data(), b.depth_m.data(), a.depth_m.size() * 4), 0);
    EXPECT_EQ(a.instance_id, b.instance_id);
    EXPECT_EQ(a.class_id, b.class_id);
    EXPECT_EQ(a.rgb, b.rgb);
  }
}

TEST(RendererFrameTest, FlatShadingKeepsTheHueAndSeparatesFaces) {
  Scene scene;
  SceneObject box = BoxObject(1, ToId(SemanticClass::kCabinet), Vector3d(3.0, 0.0, 1.0),
                              Vector3d(1.0, 1.0, 1.0), {{200, 100, 50}});
  box.parts[0].T_map_part.linear() =
      Eigen::AngleAxisd(0.5, Vector3d::UnitZ()).toRotationMatrix();  // two side faces in view
  scene.objects.push_back(box);
  Renderer renderer(scene, RenderConfig());
  RenderedFrame frame;
  renderer.render(CameraPose(Vector3d(0.0, 0.0, 1.0)), &frame);
  // Rows through the box's centre: left of the vertical edge one face, right of it the other.
  std::set<int> reds;
  for (int u = 0; u < 640; ++u) {
    const std::size_t i = 240 * 640 + u;
    if (frame.instance_id[i] != 1) {
      EXPECT_EQ(frame.rgb[3 * i] + frame.rgb[3 * i + 1] + frame.rgb[3 * i + 2], 0);
      continue;
    }
    const int r = frame.rgb[3 * i], g = frame.rgb[3 * i + 1], b = frame.rgb[3 * i + 2];
    EXPECT_LE(r, 200);
    EXPECT_GT(r, 60);  // ambient keeps surfaces visible
    EXPECT_NEAR(g, r / 2.0, 1.0);
    EXPECT_NEAR(b, r / 4.0, 1.0);
    reds.insert(r);
  }
  EXPECT_EQ(reds.size(), 2u);
}

Scene FlatWall() {
  Scene scene;
  scene.objects.push_back(
      BoxObject(1, ToId(SemanticClass::kWall), Vector3d(2.55, 0.0, 1.0), Vector3d(0.1, 8, 6)));
  return scene;
}

TEST(RendererFrameTest, GaussianNoiseOnRenderedDepthHasTheConfiguredSigma) {
  const Scene scene = FlatWall();
  RenderConfig clean_config;
  clean_config.noise.model = DepthNoiseModel::kNone;
  RenderConfig noisy_config;  // the default: Gaussian, sigma 0.03 m
  ASSERT_EQ(noisy_config.noise.model, DepthNoiseModel::kGaussian);
  ASSERT_DOUBLE_EQ(noisy_config.noise.sigma_m, 0.03);
  Renderer clean(scene, clean_config);
  Renderer noisy(scene, noisy_config);
  RenderedFrame a, b;
  const Isometry3d T_map_optical = CameraPose(Vector3d(0.0, 0.0, 1.0), 0.2);
  clean.render(T_map_optical, &a);
  noisy.render(T_map_optical, &b);
  double sum = 0.0, sum_sq = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < a.depth_m.size(); ++i) {
    ASSERT_EQ(std::isfinite(a.depth_m[i]), std::isfinite(b.depth_m[i]));
    ASSERT_EQ(a.class_id[i], b.class_id[i]);
    if (!std::isfinite(a.depth_m[i])) continue;
    const double e = b.depth_m[i] - a.depth_m[i];
    sum += e;
    sum_sq += e * e;
    ++n;
  }
  ASSERT_GT(n, 250000);
  const double mean = sum / n;
  const double sigma = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_LT(std::abs(mean), 0.1 * 0.03);
  EXPECT_NEAR(sigma, 0.03, 0.1 * 0.03);
  EXPECT_NEAR(sigma, 0.03, 0.01 * 0.03);  // far tighter in fact: 250k samples
}

TEST(RendererFrameTest, DepthRangeIsCheckedBeforeTheNoise) {
  // Like a sensor: a surface inside the range stays valid even where noise pushes it beyond
  // max_depth_m, and a surface beyond it stays invalid even where noise would bring it back.
  RenderConfig config;
  config.noise.sigma_m = 0.05;
  for (double wall_m : {4.47, 4.53}) {
    Scene scene;
    scene.objects.push_back(BoxObject(1, ToId(SemanticClass::kWall), Vector3d(wall_m + 0.05, 0, 1),
                                      Vector3d(0.1, 20, 20)));
    Renderer renderer(scene, config);
    RenderedFrame frame;
    renderer.render(CameraPose(Vector3d(0.0, 0.0, 1.0)), &frame);
    int valid = 0, beyond = 0, labelled = 0;
    for (std::size_t i = 0; i < frame.depth_m.size(); ++i) {
      labelled += frame.class_id[i] == ToId(SemanticClass::kWall);
      if (!std::isfinite(frame.depth_m[i])) {
        EXPECT_EQ(frame.depth_m[i], INFINITY);  // REP-118 "too far"
        continue;
      }
      ++valid;
      beyond += frame.depth_m[i] > config.max_depth_m;
    }
    EXPECT_EQ(labelled, 640 * 480);
    if (wall_m < config.max_depth_m) {
      EXPECT_EQ(valid, 640 * 480);
      EXPECT_GT(beyond, 0.2 * 640 * 480);  // P(noise > 3 cm) = 27 %
    } else {
      EXPECT_EQ(valid, 0);
    }
  }
}

TEST(RendererFrameTest, SameSeedSameImagesOtherSeedOtherDepth) {
  const Scene scene = FurnishedRoom();
  RenderConfig config;
  config.noise.seed = 42;
  Renderer first(scene, config);
  Renderer second(scene, config);
  config.noise.seed = 43;
  Renderer other(scene, config);
  RenderedFrame a, b, c;
  for (int k = 0; k < 3; ++k) {
    const Isometry3d T_map_optical = CameraPose(Vector3d(2.0, 3.0, 1.0), 0.7 * k);
    first.render(T_map_optical, &a);
    second.render(T_map_optical, &b);
    other.render(T_map_optical, &c);
    EXPECT_EQ(std::memcmp(a.depth_m.data(), b.depth_m.data(), a.depth_m.size() * 4), 0);
    EXPECT_EQ(a.rgb, b.rgb);
    EXPECT_EQ(a.class_id, b.class_id);
    EXPECT_EQ(a.instance_id, b.instance_id);
    EXPECT_NE(std::memcmp(a.depth_m.data(), c.depth_m.data(), a.depth_m.size() * 4), 0);
    EXPECT_EQ(a.class_id, c.class_id);
  }
  // Restarting the stream gives the first frame again.
  first.reseedNoise(42);
  second.reseedNoise(42);
  first.render(CameraPose(Vector3d(2.0, 3.0, 1.0)), &a);
  second.render(CameraPose(Vector3d(2.0, 3.0, 1.0), 0.7), &b);
  second.reseedNoise(42);
  second.render(CameraPose(Vector3d(2.0, 3.0, 1.0)), &b);
  EXPECT_EQ(std::memcmp(a.depth_m.data(), b.depth_m.data(), a.depth_m.size() * 4), 0);
}

TEST(RendererFrameTest, EmptySceneSeesNothing) {
  Renderer renderer{Scene(), RenderConfig()};
  EXPECT_EQ(renderer.numTriangles(), 0u);
  RenderedFrame frame;
  renderer.render(CameraPose(Vector3d(0.0, 0.0, 1.0)), &frame);
  ASSERT_EQ(frame.depth_m.size(), 640u * 480u);
  for (std::size_t i = 0; i < frame.depth_m.size(); ++i) {
    ASSERT_EQ(frame.depth_m[i], INFINITY);  // nothing within range: "too far"
    ASSERT_EQ(frame.class_id[i], 0);
    ASSERT_EQ(frame.instance_id[i], 0);
  }
}

}  // namespace
}  // namespace asu::sim
