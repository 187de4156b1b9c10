#include "asu_sim/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "asu_sim/scene_io.h"
#include "asu_sim/scene_source.h"

namespace asu::sim {
namespace {

// A 6 x 4 m room with one cabinet; the robot starts at the origin facing +x.
Scene Room() {
  Scene s;
  s.name = "room";
  s.floor_area_m2 = 24;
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
  add(SemanticClass::kFloor, Vector3d(0, 0, -0.025), Vector3d(6, 4, 0.05));
  add(SemanticClass::kWall, Vector3d(3.05, 0, 1.3), Vector3d(0.1, 4, 2.6));
  add(SemanticClass::kWall, Vector3d(-3.05, 0, 1.3), Vector3d(0.1, 4, 2.6));
  add(SemanticClass::kWall, Vector3d(0, 2.05, 1.3), Vector3d(6, 0.1, 2.6));
  add(SemanticClass::kWall, Vector3d(0, -2.05, 1.3), Vector3d(6, 0.1, 2.6));
  add(SemanticClass::kCabinet, Vector3d(2.5, 0, 0.5), Vector3d(0.5, 1.0, 1.0));
  return s;
}

TEST(Simulator, CameraRunsAt30HzInSimTime) {
  Simulator sim(Room(), SimulatorConfig());
  int frames = 0;
  for (int i = 0; i < 100; ++i) {  // 1 s in steps of 10 ms
    if (sim.step(0.01)) ++frames;
  }
  EXPECT_NEAR(sim.timeS(), 1.0, 1e-9);
  EXPECT_NEAR(frames, 30, 1);
}

TEST(Simulator, CameraPoseFollowsRobotAndPan) {
  SimulatorConfig config;
  config.render.noise.model = DepthNoiseModel::kNone;
  Simulator sim(Room(), config);
  sim.robot().setPanTarget(M_PI / 2);
  for (int i = 0; i < 300; ++i) sim.step(0.01);  // pan reaches 90 deg in 2.25 s
  const CameraFrame& f = sim.renderNow();
  EXPECT_NEAR(f.pan_rad, M_PI / 2, 1e-6);
  EXPECT_NEAR(f.T_map_optical.translation().z(), config.robot.camera_height_m, 0.01);
  // The optical axis points along map +y (left of the robot).
  const Vector3d axis = f.T_map_optical.linear() * Vector3d::UnitZ();
  EXPECT_NEAR(axis.y(), 1.0, 1e-3);
  // The wall at y = 2.0 is 2 m away along the axis: the centre pixel sees it.
  const int centre = 240 * f.images.width_px + 320;
  EXPECT_NEAR(f.images.depth_m[centre], 2.0, 0.01);
  EXPECT_EQ(f.images.class_id[centre], ToId(SemanticClass::kWall));
}

TEST(Simulator, TimeIsMonotonicAcrossResetAndNewScene) {
  Simulator sim(Room(), SimulatorConfig());
  for (int i = 0; i < 50; ++i) sim.step(0.01);
  sim.reset();
  EXPECT_NEAR(sim.timeS(), 0.5, 1e-9);
  Scene other = Room();
  other.name = "other";
  sim.setScene(other);
  EXPECT_NEAR(sim.timeS(), 0.5, 1e-9);
  EXPECT_EQ(sim.scene().name, "other");
  sim.step(0.01);
  EXPECT_NEAR(sim.timeS(), 0.51, 1e-9);
}

TEST(Simulator, SameSeedSameRun) {
  auto run = [](std::uint64_t noise_seed) {
    SimulatorConfig config;
    config.render.noise.seed = noise_seed;
    Simulator sim(Room(), config);
    std::vector<float> last;
    for (int i = 0; i < 100; ++i) {
      sim.robot().setCommand(0.2, 0.3);
      sim.robot().setPanTarget(std::sin(0.1 * i));
      if (const CameraFrame* f = sim.step(0.01)) last = f->images.depth_m;
    }
    return std::make_pair(last, sim.odometry().pose().x_m);
  };
  const auto a = run(5), b = run(5), c = run(6);
  ASSERT_EQ(a.first.size(), b.first.size());
  EXPECT_EQ(0, std::memcmp(a.first.data(), b.first.data(), a.first.size() * sizeof(float)));
  EXPECT_EQ(a.second, b.second);
  EXPECT_NE(0, std::memcmp(a.first.data(), c.first.data(), a.first.size() * sizeof(float)));
}

TEST(SceneSource, LoadsFilesAndSeedsAndRejectsUnknownTypes) {
  const std::string path = ::testing::TempDir() + "/room_scene.yaml";
  ASSERT_TRUE(SaveScene(Room(), path).ok());
  Scene scene;
  std::vector<std::string> report;
  SceneRequest request;
  request.path = path;
  ASSERT_TRUE(LoadSceneFromRequest(request, &scene, &report).ok());
  EXPECT_EQ(scene.objects.size(), 6u);
  request.path = ::testing::TempDir() + "/scene.txt";
  const Status bad = LoadSceneFromRequest(request, &scene, &report);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("unknown scene type"), std::string::npos);
  EXPECT_EQ(scene.objects.size(), 6u);  // untouched
  request.path.clear();
  request.seed = 11;
  ASSERT_TRUE(LoadSceneFromRequest(request, &scene, &report).ok());
  EXPECT_EQ(scene.seed, 11u);
  EXPECT_GE(scene.rooms.size(), 3u);
}

TEST(SimulatorConfig, ValidateNamesTheField) {
  SimulatorConfig config;
  config.camera_rate_hz = 0;
  EXPECT_NE(config.validate().message().find("camera_rate_hz"), std::string::npos);
  config = SimulatorConfig();
  config.render.max_depth_m = 0.1;
  EXPECT_NE(config.validate().message().find("render."), std::string::npos);
}

}  // namespace
}  // namespace asu::sim
