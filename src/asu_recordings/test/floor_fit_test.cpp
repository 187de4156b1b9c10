#include "asu_recordings/floor_fit.h"

#include <gtest/gtest.h>

#include <random>

#include "synthetic_views.h"

namespace asu::recordings {
namespace {

using testing::LookAlong;
using testing::PlanePatch;
using testing::RenderFrame;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// A recording's world in which the floor is tilted by 20 deg and 1.1 m below the origin.
struct TiltedRoom {
  Eigen::Matrix3d R_world_room = (Eigen::AngleAxisd(20.0 * kDeg, Vector3d(1, 1, 0).normalized()) *
                                  Eigen::AngleAxisd(0.4, Vector3d::UnitZ()))
                                     .toRotationMatrix();
  Vector3d origin_world = Vector3d(0.3, -0.2, -1.1);  // the room's floor origin in the world
  Vector3d up() const { return R_world_room * Vector3d::UnitZ(); }
  Vector3d toWorld(const Vector3d& p_room) const { return R_world_room * p_room + origin_world; }
  // A plane of the room (normal and a point in room coordinates) in the world.
  PlanePatch plane(const Vector3d& n_room, const Vector3d& point_room, double radius_m,
                   cv::Vec3b rgb = cv::Vec3b(128, 128, 128)) const {
    PlanePatch p;
    p.n = R_world_room * n_room;
    p.centre = toWorld(point_room);
    p.d = -p.n.dot(p.centre);
    p.radius_m = radius_m;
    p.rgb = rgb;
    return p;
  }
};

FloorFitConfig SmallCameraConfig() {
  FloorFitConfig c;
  c.pixel_stride = 2;  // the small camera has 1/16 of the Kinect's pixels
  return c;
}

FloorSamples Sample(const std::vector<PlanePatch>& scene, const TiltedRoom& room,
                    const std::vector<std::pair<Vector3d, Vector3d>>& views, double noise_m) {
  const FloorFitConfig config = SmallCameraConfig();
  FloorSamples samples;
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.0f, static_cast<float>(noise_m));
  const PinholeCamera camera = testing::SmallCamera();
  for (std::size_t i = 0; i < views.size(); ++i) {
    const Isometry3d T =
        LookAlong(room.toWorld(views[i].first), room.R_world_room * views[i].second, room.up());
    RgbdFrame f = RenderFrame(scene, camera, T, i);
    if (noise_m > 0.0) {
      for (auto it = f.depth_m.begin<float>(); it != f.depth_m.end<float>(); ++it) {
        if (!std::isnan(*it)) *it += noise(rng);
      }
    }
    samples.add(f, camera, config);
  }
  return samples;
}

// Cameras 1.4 m up, looking 25-35 deg down, around the room.
std::vector<std::pair<Vector3d, Vector3d>> HandheldViews() {
  return {{{0, 0, 1.4}, {1, 0, -0.5}},
          {{0.5, 0.2, 1.35}, {1, 0.3, -0.6}},
          {{1, 0.5, 1.45}, {0.8, 1, -0.7}},
          {{1.2, 1, 1.4}, {0, 1, -0.55}}};
}

void ExpectFloorAtZeroAndNormalUp(const FloorFit& fit, const TiltedRoom& room) {
  ASSERT_TRUE(fit.found) << fit.message;
  EXPECT_LT(std::acos(std::min(1.0, fit.normal_world.dot(room.up()))), 1.0 * kDeg);
  EXPECT_LT(std::acos(std::min(1.0, (fit.T_map_world.linear() * room.up()).z())), 1.0 * kDeg);
  for (const Vector3d& p_room :
       {Vector3d(0, 0, 0), Vector3d(3, 0, 0), Vector3d(0, 3, 0), Vector3d(2, 2, 0)}) {
    EXPECT_NEAR((fit.T_map_world * room.toWorld(p_room)).z(), 0.0, 0.01) << p_room.transpose();
  }
  // Above the floor is +z in the map.
  EXPECT_NEAR((fit.T_map_world * room.toWorld(Vector3d(1, 1, 1.4))).z(), 1.4, 0.01);
}

TEST(FloorFit, RecoversATiltedFloorUnderATableAndBesideAWall) {
  const TiltedRoom room;
  const std::vector<PlanePatch> scene = {
      room.plane(Vector3d::UnitZ(), Vector3d::Zero(), 1e9),                        // floor
      room.plane(Vector3d::UnitZ(), Vector3d(2.2, 0.6, 0.75), 0.5, {90, 60, 30}),  // table top
      room.plane(Vector3d::UnitX(), Vector3d(4, 0, 0), 1e9, {220, 220, 200})};     // wall
  const FloorSamples samples = Sample(scene, room, HandheldViews(), 0.0);
  const FloorFit fit = FitFloor(samples, SmallCameraConfig());
  ExpectFloorAtZeroAndNormalUp(fit, room);
  EXPECT_LT(fit.rms_m, 1e-3);
}

TEST(FloorFit, ToleratesDepthNoise) {
  const TiltedRoom room;
  const std::vector<PlanePatch> scene = {room.plane(Vector3d::UnitZ(), Vector3d::Zero(), 1e9),
                                         room.plane(Vector3d::UnitX(), Vector3d(4, 0, 0), 1e9)};
  const FloorFit fit = FitFloor(Sample(scene, room, HandheldViews(), 0.005), SmallCameraConfig());
  ExpectFloorAtZeroAndNormalUp(fit, room);
}

// A robot-like camera: 1 m up, horizontal, in a closed 5 x 4 m room with a ceiling: the floor is
// a small share of what it sees.
TEST(FloorFit, HorizontalCamerasInAClosedRoom) {
  const TiltedRoom room;
  const std::vector<PlanePatch> scene = {room.plane(Vector3d::UnitZ(), Vector3d::Zero(), 1e9),
                                         room.plane(Vector3d::UnitZ(), Vector3d(0, 0, 2.6), 1e9),
                                         room.plane(Vector3d::UnitX(), Vector3d(3, 0, 0), 1e9),
                                         room.plane(Vector3d::UnitX(), Vector3d(-2, 0, 0), 1e9),
                                         room.plane(Vector3d::UnitY(), Vector3d(0, 2, 0), 1e9),
                                         room.plane(Vector3d::UnitY(), Vector3d(0, -2, 0), 1e9)};
  const FloorSamples samples = Sample(scene, room,
                                      {{{0, 0, 1.0}, {1, 0, 0}},
                                       {{0.3, 0.2, 1.0}, {0, 1, 0}},
                                       {{0.5, -0.5, 1.0}, {-1, 0.2, 0}},
                                       {{0, 0, 1.0}, {0.3, -1, 0}}},
                                      0.005);
  const FloorFit fit = FitFloor(samples, SmallCameraConfig());
  ExpectFloorAtZeroAndNormalUp(fit, room);
  EXPECT_LT(fit.inliers, fit.points / 4) << "the floor should be a small share here";
}

// Level cameras 1.1 m up with a large table top (0.75 m) filling much of the lower image: the
// floor is seen only beyond it and at the sides, and is still the one found, not the table.
TEST(FloorFit, LevelCamerasOverALargeTableFindTheFloorBelowIt) {
  const TiltedRoom room;
  const std::vector<PlanePatch> scene = {
      room.plane(Vector3d::UnitZ(), Vector3d::Zero(), 1e9),
      room.plane(Vector3d::UnitZ(), Vector3d(2.0, 0.0, 0.75), 1.0, {90, 60, 30}),  // table top
      room.plane(Vector3d::UnitX(), Vector3d(4.5, 0, 0), 1e9),
      room.plane(Vector3d::UnitY(), Vector3d(0, 2.5, 0), 1e9),
      room.plane(Vector3d::UnitY(), Vector3d(0, -2.5, 0), 1e9)};
  const FloorSamples samples = Sample(scene, room,
                                      {{{0, 0, 1.1}, {1, 0, 0}},
                                       {{0.2, 0.3, 1.1}, {1, -0.2, 0}},
                                       {{0.1, -0.4, 1.1}, {1, 0.3, 0}},
                                       {{0.3, 0.1, 1.1}, {1, 0.1, -0.05}}},
                                      0.005);
  const FloorFit fit = FitFloor(samples, SmallCameraConfig());
  ExpectFloorAtZeroAndNormalUp(fit, room);
}

TEST(FloorFit, SameSeedSameResult) {
  const TiltedRoom room;
  const std::vector<PlanePatch> scene = {room.plane(Vector3d::UnitZ(), Vector3d::Zero(), 1e9)};
  const FloorSamples samples = Sample(scene, room, HandheldViews(), 0.01);
  const FloorFit a = FitFloor(samples, SmallCameraConfig()),
                 b = FitFloor(samples, SmallCameraConfig());
  EXPECT_TRUE(a.T_map_world.isApprox(b.T_map_world, 0.0));
}

TEST(FloorFit, NoFloorWhenOnlyAWallIsSeenFallsBackToTheCamerasUp) {
  const TiltedRoom room;
  const std::vector<PlanePatch> scene = {room.plane(Vector3d::UnitX(), Vector3d(2, 0, 0), 1e9)};
  // Looking straight at the wall, 5 deg up: no floor in view.
  const FloorSamples samples =
      Sample(scene, room, {{{0, 0, 1.4}, {1, 0, 0.09}}, {{0, 0.5, 1.4}, {1, 0.1, 0.09}}}, 0.0);
  ASSERT_GT(samples.points_world.size(), 1000u);
  const FloorFit fit = FitFloor(samples, SmallCameraConfig());
  EXPECT_FALSE(fit.found);
  EXPECT_NE(fit.message.find("no floor"), std::string::npos) << fit.message;
  // The fallback: the cameras' mean up (5 deg off the true up here) along +z.
  const Vector3d up_map = fit.T_map_world.linear() * samples.up_sum_world.normalized();
  EXPECT_NEAR(up_map.z(), 1.0, 1e-9);
}

TEST(FloorFit, ACeilingAboveTheCamerasIsNotAFloor) {
  const TiltedRoom room;
  const std::vector<PlanePatch> scene = {room.plane(Vector3d::UnitZ(), Vector3d(0, 0, 2.6), 1e9)};
  const FloorSamples samples =
      Sample(scene, room, {{{0, 0, 1.4}, {1, 0, 0.8}}, {{1, 0, 1.4}, {1, 0.5, 0.9}}}, 0.0);
  ASSERT_GT(samples.points_world.size(), 1000u);
  EXPECT_FALSE(FitFloor(samples, SmallCameraConfig()).found);
}

TEST(FloorFit, NoPosedFramesNoPoints) {
  FloorSamples samples;
  RgbdFrame f;
  f.has_pose = false;
  EXPECT_FALSE(samples.add(f, testing::SmallCamera(), FloorFitConfig()));
  const FloorFit fit = FitFloor(samples, FloorFitConfig());
  EXPECT_FALSE(fit.found);
  EXPECT_TRUE(fit.T_map_world.isApprox(Isometry3d::Identity()));
}

TEST(FloorFit, MapFromPlanePutsThePlaneAtZero) {
  const Vector3d n = Vector3d(0.1, -0.2, 0.97).normalized();
  const Isometry3d T = MapFromPlane(n, -0.8);
  const Vector3d on_plane = 0.8 * n + n.unitOrthogonal() * 2.0;
  EXPECT_NEAR((T * on_plane).z(), 0.0, 1e-12);
  EXPECT_NEAR((T.linear() * n - Vector3d::UnitZ()).norm(), 0.0, 1e-12);
}

TEST(FloorFitConfig, ValidateNamesTheField) {
  FloorFitConfig c;
  EXPECT_TRUE(c.validate().ok());
  c.max_tilt_deg = 95.0;
  EXPECT_NE(c.validate().message().find("max_tilt_deg"), std::string::npos);
}

}  // namespace
}  // namespace asu::recordings
