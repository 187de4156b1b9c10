// KinectSensor behind a Renderer: the noise model selects it, and a rendered box in front of a
// wall shows the projector shadow, edge dropouts and the disparity steps.
#include "asu_sim/kinect_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "box_ray_caster.h"

namespace asu::sim {
namespace {

using testing::BoxObject;
using testing::CameraPose;

RenderConfig KinectV1() {
  RenderConfig config;
  config.noise.model = DepthNoiseModel::kKinectV1;
  config.noise.seed = 5;
  return config;
}

// A wall 3 m ahead and a box whose front face is 1.5 m ahead, right of the image centre.
Scene BoxBeforeWall() {
  Scene scene;
  const ClassId wall = ToId(SemanticClass::kWall), table = ToId(SemanticClass::kTable);
  scene.objects.push_back(BoxObject(1, wall, Vector3d(3.05, 0.0, 1.0), Vector3d(0.1, 8.0, 4.0)));
  scene.objects.push_back(BoxObject(2, table, Vector3d(1.75, -0.3, 1.0), Vector3d(0.5, 0.6, 0.6)));
  return scene;
}

TEST(KinectSensorTest, OnlyKinectV1RendersCleanAndNeedsTheSensor) {
  for (DepthNoiseModel model : {DepthNoiseModel::kNone, DepthNoiseModel::kGaussian,
                                DepthNoiseModel::kKinect}) {
    RenderConfig config;
    config.noise.model = model;
    EXPECT_FALSE(NeedsKinectSensor(config.noise));
    EXPECT_EQ(RendererConfigFor(config).noise.model, model);
    EXPECT_EQ(MakeKinectSensor(config), nullptr);
  }
  const RenderConfig config = KinectV1();
  EXPECT_TRUE(NeedsKinectSensor(config.noise));
  EXPECT_EQ(RendererConfigFor(config).noise.model, DepthNoiseModel::kNone);
  EXPECT_NE(MakeKinectSensor(config), nullptr);
}

TEST(KinectSensorTest, RenderedBoxShowsShadowEdgesAndDisparitySteps) {
  const Scene scene = BoxBeforeWall();
  const RenderConfig config = KinectV1();
  ASSERT_TRUE(config.validate().ok());
  Renderer renderer(scene, RendererConfigFor(config));
  const std::unique_ptr<KinectSensor> kinect = MakeKinectSensor(config);
  ASSERT_NE(kinect, nullptr);
  RenderedFrame clean, frame;
  const Isometry3d pose = CameraPose(Vector3d(0.0, 0.0, 1.0));
  renderer.render(pose, &clean);
  frame = clean;
  kinect->apply(config.camera, &frame);
  const KinectArtifactsStats& stats = kinect->lastStats();
  // The box's left edge (y = 0) is at u = 319.5; the shadow on the wall left of it is about
  // 525 * 0.075 * (1/1.5 - 1/3) = 13 px wide.
  const int v = 240;
  int shadow = 0;
  for (int u = 300; u < 320; ++u) {
    const std::size_t i = v * 640 + u;
    ASSERT_EQ(clean.instance_id[i], 1) << u;
    shadow += std::isnan(frame.depth_m[i]);
  }
  EXPECT_GE(shadow, 11);
  EXPECT_GT(stats.shadow, 100u * 11);  // every row the box covers
  EXPECT_GT(stats.edge, 100u);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < frame.depth_m.size(); ++i) {
    const float z = frame.depth_m[i];
    if (!std::isfinite(z)) continue;
    ++kept;
    const double k = 580.0 * 0.075 / 0.125 / z;
    ASSERT_NEAR(k, std::round(k), 1e-3) << i;  // a representable depth
    ASSERT_NEAR(z, clean.depth_m[i], 0.2) << i;  // noisy, not wild
  }
  EXPECT_EQ(kept + stats.dropped(), stats.valid_in);
  // Colour, labels untouched.
  EXPECT_EQ(frame.rgb, clean.rgb);
  EXPECT_EQ(frame.class_id, clean.class_id);
}

TEST(KinectSensorTest, SameSeedSameFramesReseedRestarts) {
  const Scene scene = BoxBeforeWall();
  const RenderConfig config = KinectV1();
  Renderer renderer(scene, RendererConfigFor(config));
  RenderedFrame clean;
  renderer.render(CameraPose(Vector3d(0.0, 0.0, 1.0), 0.3), &clean);
  KinectSensor a(config.noise), b(config.noise);
  RenderedFrame fa = clean, fb = clean;
  a.apply(config.camera, &fa);
  b.apply(config.camera, &fb);
  const std::size_t bytes = fa.depth_m.size() * sizeof(float);
  EXPECT_EQ(std::memcmp(fa.depth_m.data(), fb.depth_m.data(), bytes), 0);
  RenderedFrame second = clean;
  a.apply(config.camera, &second);
  EXPECT_NE(std::memcmp(second.depth_m.data(), fa.depth_m.data(), bytes), 0);
  a.reseed(config.noise.seed);
  RenderedFrame restarted = clean;
  a.apply(config.camera, &restarted);
  EXPECT_EQ(std::memcmp(restarted.depth_m.data(), fa.depth_m.data(), bytes), 0);
}

}  // namespace
}  // namespace asu::sim
