#include "asu_sim/survey_trajectory.h"

#include <gtest/gtest.h>

#include "asu_sim/house_generator.h"
#include "asu_sim/navigability.h"

namespace asu::sim {
namespace {

Scene House(std::uint32_t seed) {
  sim::HouseConfig config;
  config.target_floor_area_m2 = 150.0;
  Scene scene;
  EXPECT_TRUE(sim::GenerateHouse(config, seed, &scene).ok());
  return scene;
}

TEST(SurveyTrajectory, StaysInFreeSpaceWithFixedSteps) {
  const Scene scene = House(3);
  const RobotConfig robot;
  SurveyConfig config;
  std::vector<SurveyPose> poses;
  const Status s = MakeSurveyTrajectory(scene, robot, config, &poses);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(poses.size(), 300u);
  const sim::FreeSpaceGrid grid = sim::BuildFreeSpaceGrid(scene, robot.body_radius_m);
  double travelled_m = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector2d p(poses[i].base.x_m, poses[i].base.y_m);
    EXPECT_TRUE(grid.isFree(p)) << "pose " << i;
    EXPECT_LE(std::abs(poses[i].pan_rad), config.pan_amplitude_rad + 1e-9);
    EXPECT_NEAR(poses[i].T_map_optical.translation().z(), robot.camera_height_m, 1e-9);
    if (i > 0) {
      const double d = (p - Eigen::Vector2d(poses[i - 1].base.x_m, poses[i - 1].base.y_m)).norm();
      EXPECT_LE(d, config.step_m + 1e-6);
      travelled_m += d;
    }
  }
  EXPECT_GT(travelled_m, 0.8 * config.step_m * config.num_frames);  // it really goes places
}

TEST(SurveyTrajectory, SameSeedSamePathOtherSeedDiffers) {
  const Scene scene = House(4);
  SurveyConfig config;
  std::vector<SurveyPose> a, b, c;
  ASSERT_TRUE(MakeSurveyTrajectory(scene, RobotConfig(), config, &a).ok());
  ASSERT_TRUE(MakeSurveyTrajectory(scene, RobotConfig(), config, &b).ok());
  config.seed = 2;
  ASSERT_TRUE(MakeSurveyTrajectory(scene, RobotConfig(), config, &c).ok());
  EXPECT_EQ(a.back().base.x_m, b.back().base.x_m);
  EXPECT_EQ(a.back().base.y_m, b.back().base.y_m);
  EXPECT_NE(a.back().base.x_m + a.back().base.y_m, c.back().base.x_m + c.back().base.y_m);
}

TEST(SurveyTrajectory, RejectsBadConfigAndBlockedStart) {
  SurveyConfig config;
  config.num_frames = 0;
  EXPECT_NE(config.validate().message().find("num_frames"), std::string::npos);
  Scene scene = House(3);
  scene.start_pose = {1000.0, 1000.0, 0.0};
  std::vector<SurveyPose> poses;
  EXPECT_FALSE(MakeSurveyTrajectory(scene, RobotConfig(), SurveyConfig(), &poses).ok());
}

}  // namespace
}  // namespace asu::sim
