#include "asu_recordings/wall_alignment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "asu_recordings/floor_fit.h"
#include "synthetic_views.h"

namespace asu::recordings {
namespace {

using testing::LookAlong;
using testing::PlanePatch;
using testing::RenderFrame;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// The room's frame in the recording's world: turned by yaw about the world's z, then (optionally)
// tilted, with the floor at the origin.
struct Room {
  Eigen::Matrix3d R_world_room;
  Vector3d origin_world = Vector3d(0.4, -0.3, -1.2);
  explicit Room(double yaw_rad, const Eigen::Matrix3d& tilt = Eigen::Matrix3d::Identity())
      : R_world_room(tilt * Eigen::AngleAxisd(yaw_rad, Vector3d::UnitZ()).toRotationMatrix()) {}
  Vector3d toWorld(const Vector3d& p) const { return R_world_room * p + origin_world; }
  PlanePatch plane(const Vector3d& n_room, const Vector3d& point_room) const {
    PlanePatch p;
    p.n = R_world_room * n_room;
    p.centre = toWorld(point_room);
    p.d = -p.n.dot(p.centre);
    return p;
  }
};

// A 5 x 4 m box room, 2.6 m high.
std::vector<PlanePatch> BoxRoom(const Room& room) {
  return {room.plane(Vector3d::UnitZ(), Vector3d::Zero()),
          room.plane(Vector3d::UnitZ(), Vector3d(0, 0, 2.6)),
          room.plane(Vector3d::UnitX(), Vector3d(3, 0, 0)),
          room.plane(Vector3d::UnitX(), Vector3d(-2, 0, 0)),
          room.plane(Vector3d::UnitY(), Vector3d(0, 2, 0)),
          room.plane(Vector3d::UnitY(), Vector3d(0, -2, 0))};
}

WallAlignmentConfig SmallCameraConfig() {
  WallAlignmentConfig c;
  c.pixel_stride = 2;  // the small camera has 1/16 of the Kinect's pixels
  return c;
}

// Views from 1.3 m up, 15 deg down, at headings that are not the room's axes.
WallSamples Sample(const std::vector<PlanePatch>& scene, const Room& room, double noise_m) {
  const PinholeCamera camera = testing::SmallCamera();
  const Vector3d up = room.R_world_room * Vector3d::UnitZ();
  WallSamples samples;
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.0f, static_cast<float>(noise_m));
  int i = 0;
  for (double heading_deg : {20.0, 75.0, 140.0, 200.0, 290.0}) {
    const double h = heading_deg * kDeg;
    const Vector3d forward_room(std::cos(h), std::sin(h), -0.27);
    const Isometry3d T = LookAlong(room.toWorld(Vector3d(0.3 * i - 0.5, 0.2 * i - 0.4, 1.3)),
                                   room.R_world_room * forward_room, up);
    RgbdFrame f = RenderFrame(scene, camera, T, i++);
    if (noise_m > 0.0) {
      for (auto it = f.depth_m.begin<float>(); it != f.depth_m.end<float>(); ++it) {
        if (!std::isnan(*it)) *it += noise(rng);
      }
    }
    EXPECT_TRUE(samples.add(f, camera, SmallCameraConfig()));
  }
  return samples;
}

// The angle of the room's x axis in the aligned map, to the nearest multiple of 90 deg.
double OffAxisDeg(const Eigen::Matrix3d& R_map_room) {
  const Vector3d x = R_map_room * Vector3d::UnitX();
  const double a = std::atan2(x.y(), x.x()) / kDeg;
  return std::remainder(a, 90.0);
}

class WallYaw : public ::testing::TestWithParam<double> {};

TEST_P(WallYaw, BoxRoomTurnedByAKnownYawIsRecoveredWithin1Deg) {
  const double yaw_deg = GetParam();
  const Room room(yaw_deg * kDeg);
  const WallSamples samples = Sample(BoxRoom(room), room, 0.003);
  const WallAlignment a =
      EstimateWallAlignment(samples, Eigen::Matrix3d::Identity(), SmallCameraConfig());
  ASSERT_TRUE(a.found) << a.message;
  // The smallest of the four turns that put the walls on the axes.
  const double expected_deg = -std::remainder(yaw_deg, 90.0);
  EXPECT_NEAR(a.yaw_rad / kDeg, expected_deg, 1.0) << a.message;
  EXPECT_GT(a.yaw_rad, -kPi / 4.0);
  EXPECT_LE(a.yaw_rad, kPi / 4.0);
  EXPECT_GT(a.support, 0.9) << a.message;
  EXPECT_NE(a.message.find("walls aligned"), std::string::npos) << a.message;
  const Isometry3d T_map_world = TurnAboutZ(Isometry3d::Identity(), a.yaw_rad);
  EXPECT_NEAR(OffAxisDeg(T_map_world.linear() * room.R_world_room), 0.0, 1.0);
}

// 80 deg turns back by 10 deg (not by 80), -50 by -40, 100 by -10.
INSTANTIATE_TEST_SUITE_P(Yaws, WallYaw,
                         ::testing::Values(0.0, 7.0, 30.0, -20.0, 44.0, -44.0, 80.0, -50.0, 100.0,
                                           172.0));

TEST(WallAlignment, Modulo90PicksTheSmallestTurn) {
  const Room room(80.0 * kDeg);
  const WallAlignment a = EstimateWallAlignment(Sample(BoxRoom(room), room, 0.0),
                                                Eigen::Matrix3d::Identity(), SmallCameraConfig());
  ASSERT_TRUE(a.found) << a.message;
  EXPECT_NEAR(a.yaw_rad / kDeg, 10.0, 0.5);
}

TEST(WallAlignment, AfterTheFloorFitOfATiltedWorld) {
  const Eigen::Matrix3d tilt =
      Eigen::AngleAxisd(18.0 * kDeg, Vector3d(1, 2, 0).normalized()).toRotationMatrix();
  const Room room(33.0 * kDeg, tilt);
  const std::vector<PlanePatch> scene = BoxRoom(room);
  // The floor fit sees the same views.
  const PinholeCamera camera = testing::SmallCamera();
  FloorFitConfig floor_config;
  floor_config.pixel_stride = 2;
  FloorSamples floor;
  const Vector3d up = room.R_world_room * Vector3d::UnitZ();
  for (int i = 0; i < 5; ++i) {
    const double h = (20.0 + 70.0 * i) * kDeg;
    const Isometry3d T =
        LookAlong(room.toWorld(Vector3d(0.3 * i - 0.5, 0.1 * i, 1.3)),
                  room.R_world_room * Vector3d(std::cos(h), std::sin(h), -0.5), up);
    floor.add(RenderFrame(scene, camera, T, i), camera, floor_config);
  }
  const FloorFit fit = FitFloor(floor, floor_config);
  ASSERT_TRUE(fit.found) << fit.message;
  const WallAlignment a = EstimateWallAlignment(Sample(scene, room, 0.003),
                                                fit.T_map_world.linear(), SmallCameraConfig());
  ASSERT_TRUE(a.found) << a.message;
  const Isometry3d T_map_world = TurnAboutZ(fit.T_map_world, a.yaw_rad);
  const Eigen::Matrix3d R_map_room = T_map_world.linear() * room.R_world_room;
  EXPECT_NEAR(OffAxisDeg(R_map_room), 0.0, 1.0) << a.message;
  // The turn is about z: the floor stays level and at z = 0.
  EXPECT_NEAR(R_map_room(2, 2), 1.0, 1e-4);
  EXPECT_NEAR((T_map_world * room.toWorld(Vector3d(1, 1, 0))).z(), 0.0, 0.01);
}

TEST(WallAlignment, NoWallsKeepsTheHeading) {
  const Room room(25.0 * kDeg);
  const std::vector<PlanePatch> scene = {room.plane(Vector3d::UnitZ(), Vector3d::Zero())};
  const WallSamples samples = Sample(scene, room, 0.003);
  ASSERT_GT(samples.normals_world.size(), 1000u);
  const WallAlignment a =
      EstimateWallAlignment(samples, Eigen::Matrix3d::Identity(), SmallCameraConfig());
  EXPECT_FALSE(a.found);
  EXPECT_EQ(a.yaw_rad, 0.0);
  EXPECT_EQ(a.vertical_normals, 0);
  EXPECT_NE(a.message.find("the heading is kept"), std::string::npos) << a.message;
}

// A nine-sided room: wall normals every 40 deg, so every azimuth modulo 90 deg is about as common.
TEST(WallAlignment, NoClearDirectionKeepsTheHeading) {
  const Room room(0.0);
  std::vector<PlanePatch> scene = {room.plane(Vector3d::UnitZ(), Vector3d::Zero())};
  for (int k = 0; k < 9; ++k) {
    const Vector3d n(std::cos(40.0 * k * kDeg), std::sin(40.0 * k * kDeg), 0.0);
    scene.push_back(room.plane(n, 2.5 * n));
  }
  const WallAlignment a = EstimateWallAlignment(Sample(scene, room, 0.0),
                                                Eigen::Matrix3d::Identity(), SmallCameraConfig());
  EXPECT_FALSE(a.found) << a.message;
  EXPECT_GT(a.vertical_normals, 1000);
  EXPECT_LT(a.support, SmallCameraConfig().min_support);
  EXPECT_NE(a.message.find("no clear wall direction"), std::string::npos) << a.message;
}

TEST(WallAlignment, FramesWithoutAPoseAreIgnored) {
  WallSamples samples;
  RgbdFrame f;
  EXPECT_FALSE(samples.add(f, testing::SmallCamera(), WallAlignmentConfig()));
  EXPECT_EQ(samples.frames, 0);
  const WallAlignment a =
      EstimateWallAlignment(samples, Eigen::Matrix3d::Identity(), WallAlignmentConfig());
  EXPECT_FALSE(a.found);
  EXPECT_NE(a.message.find("0 vertical-surface normals"), std::string::npos) << a.message;
}

TEST(WallAlignment, TurnAboutZKeepsHeights) {
  const Isometry3d T = MakeIsometryRpy(Vector3d(1, 2, 3), 0.1, 0.2, 0.3);
  const Isometry3d turned = TurnAboutZ(T, 0.7);
  const Vector3d p(0.5, -1.0, 2.0);
  EXPECT_NEAR((turned * p).z(), (T * p).z(), 1e-12);
  EXPECT_NEAR(YawOf(turned), std::remainder(YawOf(T) + 0.7, 2.0 * kPi), 1e-9);
}

TEST(WallAlignmentConfig, ValidateNamesTheParameter) {
  WallAlignmentConfig c;
  EXPECT_TRUE(c.validate().ok());
  c.min_support = 1.5;
  EXPECT_NE(c.validate().message().find("wall_min_support"), std::string::npos);
  c = WallAlignmentConfig();
  c.max_tilt_deg = 60.0;
  EXPECT_NE(c.validate().message().find("wall_max_tilt_deg"), std::string::npos);
  c = WallAlignmentConfig();
  c.min_normals = 0;
  EXPECT_NE(c.validate().message().find("wall_min_normals"), std::string::npos);
}

}  // namespace
}  // namespace asu::recordings
