#include "asu_eval/pose_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace asu::semantic {
namespace {

constexpr double kDeg = M_PI / 180.0;

Isometry3d SomePose() { return MakeIsometryRpy(Vector3d(3.0, -2.0, 1.0), 0.1, -0.2, 1.3); }

TEST(PoseErrorTest, DisabledGivesTheTruePose) {
  PoseErrorConfig config;
  config.translation_sigma_m = config.vertical_sigma_m = 0.0;
  config.yaw_sigma_deg = config.roll_pitch_sigma_deg = 0.0;
  ASSERT_TRUE(config.validate().ok());
  EXPECT_FALSE(config.enabled());
  PoseErrorModel model(config, 1);
  const Isometry3d T = SomePose();
  EXPECT_TRUE(model.next(T).isApprox(T, 0.0));
  EXPECT_TRUE(PoseErrorConfig().enabled());
}

TEST(PoseErrorTest, OffsetIsAppliedAtTheCameraCentre) {
  PoseErrorModel model(PoseErrorConfig(), 3);
  const Isometry3d T = SomePose();
  const Isometry3d fused = model.next(T);
  const PoseOffset& e = model.offset();
  EXPECT_TRUE((fused.translation() - T.translation()).isApprox(e.translation_m, 1e-12));
  // The error rotation, about map axes, is R_fused * R_true^-1: its yaw is e.rpy_rad.z().
  const Eigen::Matrix3d R = fused.linear() * T.linear().transpose();
  EXPECT_NEAR(std::atan2(R(1, 0), R(0, 0)), e.rpy_rad.z(), 1e-9);
  EXPECT_NEAR(std::asin(-R(2, 0)), e.rpy_rad.y(), 1e-9);
  EXPECT_GT(e.translation_m.norm(), 0.0);
}

TEST(PoseErrorTest, DriftIsBoundedSmoothAndHasTheConfiguredSpread) {
  const PoseErrorConfig config;  // 2 cm, 0.5 deg, tau 50 frames, bound 2.5 sigma
  PoseErrorModel model(config, 11);
  const Isometry3d T = Isometry3d::Identity();
  constexpr int kFrames = 20000;
  double sum_sq_x = 0.0, sum_sq_yaw = 0.0, sum_step_x = 0.0, max_x = 0.0, max_yaw = 0.0;
  double max_roll = 0.0, max_z = 0.0;
  double previous_x = 0.0;
  for (int f = 0; f < kFrames; ++f) {
    model.next(T);
    const PoseOffset& e = model.offset();
    sum_sq_x += e.translation_m.x() * e.translation_m.x();
    sum_sq_yaw += e.rpy_rad.z() * e.rpy_rad.z();
    if (f > 0) sum_step_x += std::abs(e.translation_m.x() - previous_x);
    previous_x = e.translation_m.x();
    max_x = std::max(max_x, std::abs(e.translation_m.x()));
    max_yaw = std::max(max_yaw, std::abs(e.rpy_rad.z()));
    max_roll = std::max(max_roll, std::abs(e.rpy_rad.x()));
    max_z = std::max(max_z, std::abs(e.translation_m.z()));
  }
  EXPECT_LE(max_x, 2.5 * 0.02 + 1e-12);
  EXPECT_LE(max_yaw, 2.5 * 0.5 * kDeg + 1e-12);
  EXPECT_LE(max_roll, 2.5 * 0.15 * kDeg + 1e-12);
  EXPECT_LE(max_z, 2.5 * 0.005 + 1e-12);
  EXPECT_GT(max_x, 1.5 * 0.02);  // it does wander
  EXPECT_NEAR(std::sqrt(sum_sq_x / kFrames), 0.02, 0.004);
  EXPECT_NEAR(std::sqrt(sum_sq_yaw / kFrames), 0.5 * kDeg, 0.1 * kDeg);
  // Slow: the mean step between frames is sigma * sqrt(1 - a^2) * sqrt(2 / pi) = 0.16 sigma.
  EXPECT_NEAR(sum_step_x / (kFrames - 1), 0.02 * std::sqrt(1.0 - std::exp(-2.0 / 50.0)) *
                                              std::sqrt(2.0 / M_PI),
              0.0005);
}

TEST(PoseErrorTest, SameSeedSameDriftOtherSeedOther) {
  auto run = [](std::uint64_t seed) {
    PoseErrorModel model(PoseErrorConfig(), seed);
    std::vector<double> values;
    for (int f = 0; f < 100; ++f) {
      const Isometry3d fused = model.next(SomePose());
      values.push_back(fused.translation().x());
      values.push_back(fused.linear()(0, 1));
    }
    return values;
  };
  EXPECT_EQ(run(4), run(4));
  EXPECT_NE(run(4), run(5));
}

TEST(PoseErrorTest, ValidateNamesTheField) {
  EXPECT_TRUE(PoseErrorConfig().validate().ok());
  auto message = [](auto edit) {
    PoseErrorConfig c;
    edit(&c);
    return c.validate().message();
  };
  EXPECT_NE(message([](auto* c) { c->translation_sigma_m = -0.01; }).find("translation_sigma_m"),
            std::string::npos);
  EXPECT_NE(message([](auto* c) { c->vertical_sigma_m = NAN; }).find("vertical_sigma_m"),
            std::string::npos);
  EXPECT_NE(message([](auto* c) { c->yaw_sigma_deg = 45.0; }).find("yaw_sigma_deg"),
            std::string::npos);
  EXPECT_NE(message([](auto* c) { c->roll_pitch_sigma_deg = -1.0; }).find("roll_pitch_sigma_deg"),
            std::string::npos);
  EXPECT_NE(message([](auto* c) { c->correlation_frames = 0.5; }).find("correlation_frames"),
            std::string::npos);
  EXPECT_NE(message([](auto* c) { c->bound_sigmas = 0.0; }).find("bound_sigmas"),
            std::string::npos);
}

}  // namespace
}  // namespace asu::semantic
