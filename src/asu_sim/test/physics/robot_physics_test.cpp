// Motion, limits, pan, time keeping, reset and determinism of the ODE robot on an empty floor.
#include "asu_sim/robot_physics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace asu::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Advances the robot by duration_s in 5 ms calls (the simulator's own rhythm).
void RunFor(RobotPhysics* robot, double duration_s) {
  const int calls = static_cast<int>(std::lround(duration_s / 0.005));
  for (int i = 0; i < calls; ++i) robot->step(0.005);
}

TEST(RobotPhysicsTest, DrivesStraightAtTheCommandedSpeed) {
  const Scene empty;
  const Pose2d start{1.0, -2.0, 0.7};
  RobotPhysics robot(empty, RobotConfig{}, start);
  ASSERT_TRUE(robot.setCommand(0.3, 0.0));
  RunFor(&robot, 2.0);
  const Pose2d end = robot.pose();
  const double dx = end.x_m - start.x_m, dy = end.y_m - start.y_m;
  const double along_m = dx * std::cos(start.yaw_rad) + dy * std::sin(start.yaw_rad);
  const double lateral_m = -dx * std::sin(start.yaw_rad) + dy * std::cos(start.yaw_rad);
  EXPECT_NEAR(along_m, 0.6, 0.03);
  EXPECT_LT(std::abs(lateral_m), 0.002);
  EXPECT_NEAR(end.yaw_rad, start.yaw_rad, 0.002);
  EXPECT_NEAR(robot.linearVelocityMps().norm(), 0.3, 0.003);
  EXPECT_NEAR(robot.yawRateRadps(), 0.0, 1e-3);
  // base_link stays on the floor, upright.
  EXPECT_NEAR(robot.T_map_base().translation().z(), 0.0, 0.002);
  EXPECT_GT(robot.T_map_base().linear()(2, 2), 0.9999);
  // The wheels roll without slipping: angle times radius is the distance travelled.
  const double r = robot.config().wheel_radius_m;
  EXPECT_NEAR(robot.leftWheelAngleRad() * r, along_m, 0.002);
  EXPECT_NEAR(robot.rightWheelAngleRad() * r, along_m, 0.002);
  EXPECT_NEAR(robot.leftWheelRateRadps(), 0.3 / r, 0.05);
}

TEST(RobotPhysicsTest, ReachesTheCommandedSpeedWithinATenthOfASecond) {
  RobotPhysics robot(Scene{}, RobotConfig{}, Pose2d{});
  robot.setCommand(0.3, 0.0);
  RunFor(&robot, 0.02);
  EXPECT_LT(robot.linearVelocityMps().norm(), 0.2);  // a real acceleration, not a jump
  RunFor(&robot, 0.11);
  EXPECT_NEAR(robot.linearVelocityMps().x(), 0.3, 0.006);
}

TEST(RobotPhysicsTest, TurnsInPlaceAtTheCommandedRate) {
  RobotPhysics robot(Scene{}, RobotConfig{}, Pose2d{0.5, 0.5, 0.0});
  ASSERT_TRUE(robot.setCommand(0.0, 40.0 * kDeg));
  RunFor(&robot, 2.0);
  EXPECT_NEAR(robot.pose().yaw_rad, 80.0 * kDeg, 4.0 * kDeg);
  EXPECT_NEAR(robot.yawRateRadps(), 40.0 * kDeg, 0.5 * kDeg);
  EXPECT_NEAR(robot.pose().x_m, 0.5, 0.005);
  EXPECT_NEAR(robot.pose().y_m, 0.5, 0.005);
  // Turning left: the right wheel rolls forward, the left one backward.
  EXPECT_GT(robot.rightWheelAngleRad(), 0.5);
  EXPECT_NEAR(robot.leftWheelAngleRad(), -robot.rightWheelAngleRad(), 0.01);
}

TEST(RobotPhysicsTest, ClampsCommandsToTheSpeedLimits) {
  RobotPhysics robot(Scene{}, RobotConfig{}, Pose2d{});
  EXPECT_TRUE(robot.setCommand(1.0, 0.0));
  EXPECT_DOUBLE_EQ(robot.commandLinearMps(), 0.3);
  RunFor(&robot, 2.0);
  EXPECT_NEAR(robot.pose().x_m, 0.6, 0.03);
  EXPECT_NEAR(robot.linearVelocityMps().norm(), 0.3, 0.003);

  EXPECT_TRUE(robot.setCommand(-5.0, -3.0));
  EXPECT_DOUBLE_EQ(robot.commandLinearMps(), -0.3);
  EXPECT_NEAR(robot.commandAngularRadps(), -40.0 * kDeg, 1e-12);
}

TEST(RobotPhysicsTest, ScalesBothWheelsWhenOneWouldBeTooFast) {
  RobotConfig config;
  config.max_wheel_speed_mps = 0.3;
  RobotPhysics robot(Scene{}, config, Pose2d{});
  ASSERT_TRUE(robot.setCommand(0.3, 40.0 * kDeg));
  // Right wheel would need 0.3 + 0.15 * 0.698 = 0.405 m/s: both scaled by 0.3 / 0.405.
  const double scale = 0.3 / (0.3 + 0.15 * 40.0 * kDeg);
  EXPECT_NEAR(robot.commandLinearMps(), 0.3 * scale, 1e-12);
  EXPECT_NEAR(robot.commandAngularRadps(), 40.0 * kDeg * scale, 1e-12);
  RunFor(&robot, 1.0);
  EXPECT_NEAR(robot.rightWheelRateRadps() * config.wheel_radius_m, 0.3, 0.003);
  EXPECT_NEAR(robot.yawRateRadps(), 40.0 * kDeg * scale, 0.01);
}

TEST(RobotPhysicsTest, RejectsNonFiniteCommandsAndKeepsTheLastOne) {
  RobotPhysics robot(Scene{}, RobotConfig{}, Pose2d{});
  ASSERT_TRUE(robot.setCommand(0.2, 0.1));
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(robot.setCommand(std::nan(""), 0.0));
  EXPECT_FALSE(robot.setCommand(0.1, inf));
  EXPECT_FALSE(robot.setCommand(-inf, 0.0));
  EXPECT_DOUBLE_EQ(robot.commandLinearMps(), 0.2);
  EXPECT_NEAR(robot.commandAngularRadps(), 0.1, 1e-12);
  EXPECT_FALSE(robot.setPanTarget(std::nan("")));
  EXPECT_DOUBLE_EQ(robot.panTargetRad(), 0.0);
}

TEST(RobotPhysicsTest, PanFollowsTheTargetAtTheRateLimit) {
  RobotPhysics robot(Scene{}, RobotConfig{}, Pose2d{});
  ASSERT_TRUE(robot.setPanTarget(90.0 * kDeg));
  RunFor(&robot, 1.0);
  EXPECT_NEAR(robot.panRad(), 40.0 * kDeg, 1e-9);
  RunFor(&robot, 2.0);
  EXPECT_NEAR(robot.panRad(), 90.0 * kDeg, 1e-9);
  // The body does not turn with the camera.
  EXPECT_NEAR(robot.pose().yaw_rad, 0.0, 1e-6);
}

TEST(RobotPhysicsTest, PanTakesTheShortestWayAcrossPi) {
  RobotPhysics robot(Scene{}, RobotConfig{}, Pose2d{});
  robot.setPanTarget(170.0 * kDeg);
  RunFor(&robot, 5.0);
  ASSERT_NEAR(robot.panRad(), 170.0 * kDeg, 1e-9);
  robot.setPanTarget(-170.0 * kDeg);  // 20 degrees away through pi, 340 the other way
  for (int i = 0; i < 100; ++i) {
    robot.step(0.005);
    EXPECT_GE(std::abs(robot.panRad()), 170.0 * kDeg - 1e-9) << "went the long way";
    EXPECT_LE(robot.panRad(), kPi);
    EXPECT_GT(robot.panRad(), -kPi);
  }
  EXPECT_NEAR(robot.panRad(), -170.0 * kDeg, 1e-9);  // 20 degrees take exactly 0.5 s
}

TEST(RobotPhysicsTest, PanTargetIsWrapped) {
  RobotPhysics robot(Scene{}, RobotConfig{}, Pose2d{});
  ASSERT_TRUE(robot.setPanTarget(1.5 * kPi + 6.0 * kPi));
  EXPECT_NEAR(robot.panTargetRad(), -0.5 * kPi, 1e-9);
  ASSERT_TRUE(robot.setPanTarget(-3.0 * kPi));
  EXPECT_NEAR(robot.panTargetRad(), kPi, 1e-9);
}

TEST(RobotPhysicsTest, StepKeepsTheRemainderSoTimeIsExact) {
  RobotPhysics robot(Scene{}, RobotConfig{}, Pose2d{});
  robot.step(0.003);
  EXPECT_DOUBLE_EQ(robot.timeS(), 0.0);
  robot.step(0.003);
  EXPECT_DOUBLE_EQ(robot.timeS(), 0.005);
  robot.step(0.004);  // 0.001 + 0.004: exactly one more step
  EXPECT_DOUBLE_EQ(robot.timeS(), 0.010);
  for (int i = 0; i < 300; ++i) robot.step(1.0 / 30.0);
  EXPECT_NEAR(robot.timeS(), 10.01, 1e-9);
  robot.step(-1.0);
  robot.step(std::nan(""));
  EXPECT_NEAR(robot.timeS(), 10.01, 1e-9);
}

TEST(RobotPhysicsTest, ResetPutsTheRobotAtRestAtThePose) {
  RobotPhysics robot(Scene{}, RobotConfig{}, Pose2d{});
  robot.setCommand(0.3, 0.5);
  robot.setPanTarget(1.0);
  RunFor(&robot, 1.5);
  const double time_s = robot.timeS();
  const Pose2d pose{3.0, 4.0, -2.0};
  ASSERT_TRUE(robot.reset(pose));
  EXPECT_DOUBLE_EQ(robot.timeS(), time_s);
  EXPECT_NEAR(robot.pose().x_m, 3.0, 1e-9);
  EXPECT_NEAR(robot.pose().y_m, 4.0, 1e-9);
  EXPECT_NEAR(robot.pose().yaw_rad, -2.0, 1e-9);
  EXPECT_EQ(robot.linearVelocityMps().norm(), 0.0);
  EXPECT_EQ(robot.leftWheelAngleRad(), 0.0);
  EXPECT_EQ(robot.rightWheelAngleRad(), 0.0);
  EXPECT_EQ(robot.panRad(), 0.0);
  EXPECT_EQ(robot.commandLinearMps(), 0.0);
  RunFor(&robot, 1.0);  // no command: it stays where it was put
  EXPECT_NEAR(robot.pose().x_m, 3.0, 0.001);
  EXPECT_NEAR(robot.pose().y_m, 4.0, 0.001);
  EXPECT_NEAR(robot.pose().yaw_rad, -2.0, 0.001);
  EXPECT_EQ(robot.panRad(), 0.0);

  EXPECT_FALSE(robot.reset(Pose2d{std::nan(""), 0.0, 0.0}));
  EXPECT_NEAR(robot.pose().x_m, 3.0, 0.001);
}

// Drives a fixed command sequence and returns the final pose.
Pose2d DriveSequence(RobotPhysics* robot) {
  robot->setCommand(0.3, 0.0);
  RunFor(robot, 1.0);
  robot->setCommand(0.2, 0.6);
  RunFor(robot, 1.3);
  robot->setCommand(-0.1, -0.3);
  RunFor(robot, 0.7);
  return robot->pose();
}

TEST(RobotPhysicsTest, SameInputsGiveIdenticalPoses) {
  const Pose2d start{0.2, 0.3, 0.4};
  RobotPhysics a(Scene{}, RobotConfig{}, start);
  RobotPhysics b(Scene{}, RobotConfig{}, start);
  const Pose2d pa = DriveSequence(&a);
  const Pose2d pb = DriveSequence(&b);
  EXPECT_EQ(pa.x_m, pb.x_m);
  EXPECT_EQ(pa.y_m, pb.y_m);
  EXPECT_EQ(pa.yaw_rad, pb.yaw_rad);
  EXPECT_EQ(a.leftWheelAngleRad(), b.leftWheelAngleRad());
  EXPECT_GT(std::hypot(pa.x_m - start.x_m, pa.y_m - start.y_m), 0.3);  // it did move
  // A reset robot is in the state of a new one.
  ASSERT_TRUE(a.reset(start));
  const Pose2d pc = DriveSequence(&a);
  EXPECT_EQ(pc.x_m, pa.x_m);
  EXPECT_EQ(pc.y_m, pa.y_m);
  EXPECT_EQ(pc.yaw_rad, pa.yaw_rad);
}

TEST(RobotConfigTest, ValidateNamesTheBadField) {
  EXPECT_TRUE(RobotConfig{}.validate().ok());
  auto message_for = [](void (*change)(RobotConfig*)) {
    RobotConfig config;
    change(&config);
    const Status status = config.validate();
    return status.ok() ? std::string("ok") : status.message();
  };
  EXPECT_NE(message_for([](RobotConfig* c) { c->body_radius_m = 0.0; }).find("body_radius_m"),
            std::string::npos);
  EXPECT_NE(message_for([](RobotConfig* c) { c->body_mass_kg = -1.0; }).find("body_mass_kg"),
            std::string::npos);
  EXPECT_NE(
      message_for([](RobotConfig* c) { c->wheel_radius_m = std::nan(""); }).find("wheel_radius_m"),
      std::string::npos);
  EXPECT_NE(message_for([](RobotConfig* c) { c->physics_step_s = 0.1; }).find("physics_step_s"),
            std::string::npos);
  EXPECT_NE(message_for([](RobotConfig* c) { c->physics_step_s = 0.0; }).find("physics_step_s"),
            std::string::npos);
  EXPECT_NE(message_for([](RobotConfig* c) {
              c->max_linear_speed_mps = 0.0;
            }).find("max_linear_speed_mps"),
            std::string::npos);
  EXPECT_NE(message_for([](RobotConfig* c) {
              c->max_angular_speed_radps = std::numeric_limits<double>::infinity();
            }).find("max_angular_speed_radps"),
            std::string::npos);
  EXPECT_NE(message_for([](RobotConfig* c) {
              c->max_pan_speed_radps = -1.0;
            }).find("max_pan_speed_radps"),
            std::string::npos);
  EXPECT_NE(message_for([](RobotConfig* c) { c->friction_mu = 0.0; }).find("friction_mu"),
            std::string::npos);
  EXPECT_NE(message_for([](RobotConfig* c) { c->caster_radius_m = 0.3; }).find("caster_radius_m"),
            std::string::npos);
  EXPECT_NE(
      message_for([](RobotConfig* c) { c->ground_clearance_m = -0.01; }).find("ground_clearance_m"),
      std::string::npos);
  EXPECT_EQ(message_for([](RobotConfig* c) { c->physics_step_s = 0.05; }), "ok");

  RobotConfig bad;
  bad.wheel_separation_m = 0.0;
  EXPECT_THROW(RobotPhysics(Scene{}, bad, Pose2d{}), std::invalid_argument);
  EXPECT_THROW(RobotPhysics(Scene{}, RobotConfig{}, Pose2d{0.0, std::nan(""), 0.0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace asu::sim
