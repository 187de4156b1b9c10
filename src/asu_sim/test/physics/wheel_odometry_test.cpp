// Dead reckoning from wheel angles: exact geometry without noise, seeded noise, drift, and the
// estimate against the ODE robot's ground truth.
#include "asu_sim/wheel_odometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "asu_sim/robot_physics.h"

namespace asu::sim {
namespace {

constexpr double kRadiusM = 0.05;
constexpr double kSeparationM = 0.3;

OdometryNoiseConfig NoNoise() {
  OdometryNoiseConfig noise;
  noise.wheel_noise_fraction = 0.0;
  noise.yaw_drift_radps = 0.0;
  noise.scale_error_fraction = 0.0;
  return noise;
}

// Feeds wheel angles for a constant (v, w) drive of duration_s in dt_s updates.
void DriveConstant(WheelOdometry* odometry, double v_mps, double w_radps, double duration_s,
                   double* time_s, double* left_rad, double* right_rad, double dt_s = 0.005) {
  const double left_rate = (v_mps - 0.5 * kSeparationM * w_radps) / kRadiusM;
  const double right_rate = (v_mps + 0.5 * kSeparationM * w_radps) / kRadiusM;
  const int steps = static_cast<int>(std::lround(duration_s / dt_s));
  for (int i = 0; i < steps; ++i) {
    *time_s += dt_s;
    *left_rad += left_rate * dt_s;
    *right_rad += right_rate * dt_s;
    odometry->update(*time_s, *left_rad, *right_rad);
  }
}

TEST(WheelOdometryTest, EqualIncrementsDriveStraightAlongTheHeading) {
  WheelOdometry odometry(kRadiusM, kSeparationM, NoNoise());
  odometry.reset(Pose2d{1.0, 2.0, 0.5}, 3.0, -1.0);
  ASSERT_TRUE(odometry.update(1.0, 13.0, 9.0));  // both wheels +10 rad = 0.5 m
  EXPECT_NEAR(odometry.pose().x_m, 1.0 + 0.5 * std::cos(0.5), 1e-12);
  EXPECT_NEAR(odometry.pose().y_m, 2.0 + 0.5 * std::sin(0.5), 1e-12);
  EXPECT_NEAR(odometry.pose().yaw_rad, 0.5, 1e-12);
  EXPECT_EQ(odometry.linearVelocityMps(), 0.0);   // no time step yet after reset
  ASSERT_TRUE(odometry.update(3.0, 15.0, 11.0));  // 0.1 m in 2 s
  EXPECT_NEAR(odometry.linearVelocityMps(), 0.05, 1e-12);
  EXPECT_NEAR(odometry.angularVelocityRadps(), 0.0, 1e-12);
}

TEST(WheelOdometryTest, OppositeIncrementsTurnInPlace) {
  WheelOdometry odometry(kRadiusM, kSeparationM, NoNoise());
  odometry.reset(Pose2d{0.0, 0.0, 0.0}, 0.0, 0.0);
  odometry.update(0.0, 0.0, 0.0);
  // Each wheel 0.15 * (pi/2) along its circle: a quarter turn left.
  const double wheel_rad = 0.5 * kSeparationM * (M_PI / 2.0) / kRadiusM;
  odometry.update(2.0, -wheel_rad, wheel_rad);
  EXPECT_NEAR(odometry.pose().yaw_rad, M_PI / 2.0, 1e-12);
  EXPECT_NEAR(odometry.pose().x_m, 0.0, 1e-12);
  EXPECT_NEAR(odometry.pose().y_m, 0.0, 1e-12);
  EXPECT_NEAR(odometry.angularVelocityRadps(), M_PI / 4.0, 1e-12);
}

TEST(WheelOdometryTest, MidpointIntegrationFollowsAnArcExactly) {
  WheelOdometry odometry(kRadiusM, kSeparationM, NoNoise());
  odometry.reset(Pose2d{}, 0.0, 0.0);
  double t = 0.0, left = 0.0, right = 0.0;
  const double v = 0.3, w = 0.5, duration = 10.0;
  DriveConstant(&odometry, v, w, duration, &t, &left, &right);
  const double radius = v / w, angle = w * duration;
  EXPECT_NEAR(odometry.pose().x_m, radius * std::sin(angle), 1e-5);
  EXPECT_NEAR(odometry.pose().y_m, radius * (1.0 - std::cos(angle)), 1e-5);
  EXPECT_NEAR(odometry.pose().yaw_rad, WrapAngle(angle), 1e-9);
}

TEST(WheelOdometryTest, ScaleErrorAndYawDriftAreSystematic) {
  OdometryNoiseConfig noise = NoNoise();
  noise.scale_error_fraction = 0.01;
  WheelOdometry scaled(kRadiusM, kSeparationM, noise);
  scaled.reset(Pose2d{}, 0.0, 0.0);
  scaled.update(1.0, 20.0, 20.0);  // 1 m of true travel
  EXPECT_NEAR(scaled.pose().x_m, 1.01, 1e-12);

  noise = NoNoise();
  noise.yaw_drift_radps = 0.001;
  WheelOdometry drifting(kRadiusM, kSeparationM, noise);
  drifting.reset(Pose2d{}, 0.0, 0.0);
  for (int i = 0; i <= 10000; ++i) drifting.update(0.01 * i, 0.0, 0.0);  // 100 s standing still
  EXPECT_NEAR(drifting.pose().yaw_rad, 0.1, 1e-9);
  EXPECT_NEAR(drifting.pose().x_m, 0.0, 1e-12);
}

// Straight driving at 0.3 m/s with wheel noise; returns the position error after distance_m.
double NoisyStraightError(std::uint64_t seed, double distance_m, Pose2d* pose = nullptr) {
  OdometryNoiseConfig noise = NoNoise();
  noise.wheel_noise_fraction = 0.05;
  noise.seed = seed;
  WheelOdometry odometry(kRadiusM, kSeparationM, noise);
  odometry.reset(Pose2d{}, 0.0, 0.0);
  double t = 0.0, left = 0.0, right = 0.0;
  DriveConstant(&odometry, 0.3, 0.0, distance_m / 0.3, &t, &left, &right);
  if (pose != nullptr) *pose = odometry.pose();
  return std::hypot(odometry.pose().x_m - distance_m, odometry.pose().y_m);
}

TEST(WheelOdometryTest, NoiseIsSeededAndTheErrorGrowsWithDistance) {
  Pose2d a, b, c;
  NoisyStraightError(11, 2.0, &a);
  NoisyStraightError(11, 2.0, &b);
  NoisyStraightError(12, 2.0, &c);
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.y_m, b.y_m);
  EXPECT_EQ(a.yaw_rad, b.yaw_rad);
  EXPECT_NE(a.y_m, c.y_m);
  EXPECT_NE(a.yaw_rad, c.yaw_rad);
  double short_error = 0.0, long_error = 0.0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    short_error += NoisyStraightError(seed, 2.0);
    long_error += NoisyStraightError(seed, 20.0);
  }
  EXPECT_GT(short_error, 0.0);
  // Heading noise integrates into position: ten times the distance, far more than ten times
  // the error.
  EXPECT_GT(long_error, 10.0 * short_error);
}

TEST(WheelOdometryTest, NonFiniteInputIsIgnored) {
  WheelOdometry odometry(kRadiusM, kSeparationM, NoNoise());
  odometry.reset(Pose2d{1.0, 1.0, 0.0}, 0.0, 0.0);
  EXPECT_FALSE(odometry.update(1.0, std::nan(""), 0.0));
  EXPECT_FALSE(odometry.update(std::nan(""), 1.0, 1.0));
  EXPECT_EQ(odometry.pose().x_m, 1.0);
  EXPECT_TRUE(odometry.update(1.0, 2.0, 2.0));
  EXPECT_NEAR(odometry.pose().x_m, 1.1, 1e-12);
}

TEST(WheelOdometryTest, ZeroNoiseTracksTheRobotsGroundTruth) {
  RobotConfig config;
  RobotPhysics robot(Scene{}, config, Pose2d{0.5, -0.5, 0.3});
  WheelOdometry odometry(config.wheel_radius_m, config.wheel_separation_m, NoNoise());
  odometry.reset(robot.pose(), robot.leftWheelAngleRad(), robot.rightWheelAngleRad());
  // About 2.4 m: straight, a left arc, a turn on the spot, a right arc, straight.
  const double segments[][3] = {
      {0.3, 0.0, 3.0}, {0.25, 0.4, 2.0}, {0.0, -0.6, 1.5}, {0.3, -0.3, 2.0}, {0.3, 0.0, 1.5}};
  double path_m = 0.0;
  for (const auto& segment : segments) {
    robot.setCommand(segment[0], segment[1]);
    path_m += segment[0] * segment[2];
    const int steps = static_cast<int>(std::lround(segment[2] / 0.005));
    for (int i = 0; i < steps; ++i) {
      robot.step(0.005);
      odometry.update(robot.timeS(), robot.leftWheelAngleRad(), robot.rightWheelAngleRad());
    }
  }
  ASSERT_GT(path_m, 2.0);
  const Pose2d truth = robot.pose();
  EXPECT_GT(std::hypot(truth.x_m - 0.5, truth.y_m + 0.5), 1.0);  // it went somewhere
  EXPECT_LT(std::hypot(odometry.pose().x_m - truth.x_m, odometry.pose().y_m - truth.y_m), 0.01);
  EXPECT_NEAR(WrapAngle(odometry.pose().yaw_rad - truth.yaw_rad), 0.0, 0.005);
  EXPECT_NEAR(odometry.linearVelocityMps(), robot.linearVelocityMps().norm(), 0.01);
}

TEST(OdometryNoiseConfigTest, ValidateNamesTheBadField) {
  EXPECT_TRUE(OdometryNoiseConfig().validate().ok());
  OdometryNoiseConfig config;
  config.wheel_noise_fraction = -0.1;
  EXPECT_NE(config.validate().message().find("wheel_noise_fraction"), std::string::npos);
  config = OdometryNoiseConfig();
  config.wheel_noise_fraction = 1.0;
  EXPECT_FALSE(config.validate().ok());
  config = OdometryNoiseConfig();
  config.yaw_drift_radps = std::nan("");
  EXPECT_NE(config.validate().message().find("yaw_drift_radps"), std::string::npos);
  config = OdometryNoiseConfig();
  config.scale_error_fraction = -1.0;
  EXPECT_NE(config.validate().message().find("scale_error_fraction"), std::string::npos);

  EXPECT_THROW(WheelOdometry(0.0, kSeparationM, NoNoise()), std::invalid_argument);
  EXPECT_THROW(WheelOdometry(kRadiusM, -0.3, NoNoise()), std::invalid_argument);
  config.scale_error_fraction = 2.0;
  EXPECT_THROW(WheelOdometry(kRadiusM, kSeparationM, config), std::invalid_argument);
}

}  // namespace
}  // namespace asu::sim
