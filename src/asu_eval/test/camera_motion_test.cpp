#include "asu_eval/camera_motion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "asu_eval/dataset_options.h"
#include "asu_eval/dataset_settings.h"

namespace asu::semantic {
namespace {

// A level survey camera at 1.2 m looking along map +x: optical z = map x, x = -map y, y = -map z.
Isometry3d LevelCamera() {
  Isometry3d T = Isometry3d::Identity();
  T.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  T.translation() = Vector3d(1.0, 2.0, 1.2);
  return T;
}

TEST(CameraMotion, SurveyLeavesThePoseAlone) {
  CameraMotion motion(CameraMotionConfig(), 3);
  const Isometry3d T = LevelCamera();
  EXPECT_TRUE(motion.next(T).isApprox(T));
}

TEST(CameraMotion, HandheldLooksDownWithinItsRangesAndRepeats) {
  CameraMotionConfig c;
  c.handheld = true;
  ASSERT_TRUE(c.validate().ok());
  CameraMotion a(c, 7), b(c, 7), other(c, 8);
  double pitch_sum = 0.0, differs = 0.0;
  const int n = 5000;
  for (int i = 0; i < n; ++i) {
    const Isometry3d T = a.next(LevelCamera());
    EXPECT_TRUE(T.isApprox(b.next(LevelCamera())));
    other.next(LevelCamera());
    differs += std::abs(other.pitchDeg() - a.pitchDeg());
    ASSERT_GE(a.pitchDeg(), c.pitch_min_deg);
    ASSERT_LE(a.pitchDeg(), c.pitch_max_deg);
    ASSERT_LE(std::abs(a.rollDeg()), c.roll_max_deg);
    ASSERT_GE(a.heightOffsetM(), c.height_min_m);
    ASSERT_LE(a.heightOffsetM(), c.height_max_m);
    // The optical axis dips by the pitch below the horizon; the centre moves up by the offset.
    const Vector3d forward = T.linear().col(2);
    EXPECT_NEAR(std::asin(-forward.z()) * 180.0 / M_PI, a.pitchDeg(), 1e-9);
    EXPECT_NEAR(T.translation().z(), 1.2 + a.heightOffsetM(), 1e-12);
    EXPECT_NEAR(T.translation().x(), 1.0, 1e-12);
    pitch_sum += a.pitchDeg();
  }
  EXPECT_NEAR(pitch_sum / n, c.pitch_mean_deg, 3.0);
  EXPECT_GT(differs / n, 1.0);  // another seed, another motion
}

TEST(CameraMotion, BadConfigIsNamedAndTheToolTakesTheOption) {
  CameraMotionConfig c;
  c.pitch_min_deg = 30.0;  // above the mean
  EXPECT_NE(c.validate().message().find("pitch_min_deg"), std::string::npos);
  DatasetToolOptions o;
  ASSERT_TRUE(ParseDatasetToolArgs({"--seeds", "1", "--split", "s", "--out", "/tmp/x",
                                    "--camera-motion", "handheld"},
                                   &o)
                  .ok());
  EXPECT_TRUE(o.config.camera_motion.handheld);
  EXPECT_EQ(CameraMotionSettingsJson(o.config.camera_motion)["model"], "handheld");
  EXPECT_TRUE(CameraMotionSettingsJson(CameraMotionConfig()).is_null());
  const Status bad = ParseDatasetToolArgs(
      {"--seeds", "1", "--split", "s", "--out", "/tmp/x", "--camera-motion", "drone"}, &o);
  EXPECT_NE(bad.message().find("--camera-motion"), std::string::npos) << bad.message();
}

}  // namespace
}  // namespace asu::semantic
