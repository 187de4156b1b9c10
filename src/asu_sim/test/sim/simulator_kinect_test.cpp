// The Simulator's depth sensor: the default noise model renders exactly as a bare Renderer does
// (runs and benchmarks unchanged); kinect_v1 adds the Kinect artefacts to every frame.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "asu_sim/simulator.h"

namespace asu::sim {
namespace {

// A 4 x 4 m room with a cabinet ahead of the robot (which starts at the origin facing +x).
Scene CabinetRoom() {
  Scene s;
  s.name = "cabinet_room";
  s.floor_area_m2 = 16;
  auto add = [&s](SemanticClass c, const Vector3d& center, const Vector3d& size) {
    SceneObject o;
    o.instance_id = static_cast<InstanceId>(s.objects.size() + 1);
    o.class_id = ToId(c);
    o.name = std::string(ClassName(o.class_id)) + "_" + std::to_string(o.instance_id);
    Part p;
    p.T_map_part.translation() = center;
    p.size_m = size;
    o.parts.push_back(p);
    s.objects.push_back(o);
  };
  add(SemanticClass::kFloor, Vector3d(0, 0, -0.025), Vector3d(4, 4, 0.05));
  add(SemanticClass::kWall, Vector3d(2.05, 0, 1.3), Vector3d(0.1, 4, 2.6));
  add(SemanticClass::kWall, Vector3d(0, 2.05, 1.3), Vector3d(4, 0.1, 2.6));
  add(SemanticClass::kWall, Vector3d(0, -2.05, 1.3), Vector3d(4, 0.1, 2.6));
  add(SemanticClass::kCabinet, Vector3d(1.2, -0.3, 0.5), Vector3d(0.4, 0.6, 1.0));
  return s;
}

TEST(SimulatorKinect, DefaultNoiseRendersAsTheBareRenderer) {
  const SimulatorConfig config;
  ASSERT_EQ(config.render.noise.model, DepthNoiseModel::kGaussian);
  Simulator sim(CabinetRoom(), config);
  const CameraFrame& frame = sim.renderNow();
  Renderer renderer(CabinetRoom(), config.render);
  RenderedFrame expected;
  renderer.render(frame.T_map_optical, &expected);
  ASSERT_EQ(frame.images.depth_m.size(), expected.depth_m.size());
  EXPECT_EQ(std::memcmp(frame.images.depth_m.data(), expected.depth_m.data(),
                        expected.depth_m.size() * sizeof(float)),
            0);
}

TEST(SimulatorKinect, KinectV1FramesHaveDropoutsAndDisparitySteps) {
  SimulatorConfig config;
  config.render.noise.model = DepthNoiseModel::kKinectV1;
  ASSERT_TRUE(config.validate().ok());
  Simulator sim(CabinetRoom(), config);
  SimulatorConfig clean_config = config;
  clean_config.render.noise.model = DepthNoiseModel::kNone;
  Simulator clean_sim(CabinetRoom(), clean_config);
  for (int f = 0; f < 2; ++f) {  // the same poses: both robots stand still
    const CameraFrame& frame = sim.renderNow();
    const CameraFrame& clean = clean_sim.renderNow();
    std::size_t valid = 0, dropped = 0, off_step = 0;
    for (std::size_t i = 0; i < clean.images.depth_m.size(); ++i) {
      const float truth = clean.images.depth_m[i], z = frame.images.depth_m[i];
      if (!std::isfinite(truth)) continue;
      ++valid;
      if (std::isnan(z)) {
        ++dropped;
        continue;
      }
      const double k = 348.0 / z;
      off_step += std::abs(k - std::round(k)) > 1e-3;
    }
    EXPECT_EQ(off_step, 0u);
    // The cabinet's shadow and edges, the floor far ahead at a glancing angle, speckle.
    EXPECT_GT(dropped, valid / 100);
    EXPECT_LT(dropped, valid / 3);
  }
}

}  // namespace
}  // namespace asu::sim
