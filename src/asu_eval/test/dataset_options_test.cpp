#include "asu_eval/dataset_options.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace asu::semantic {
namespace {

std::vector<std::string> Args(std::vector<std::string> extra) {
  std::vector<std::string> args{"--seeds", "1-3,7", "--split", "train", "--out", "/tmp/d"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

std::string ErrorOf(const std::vector<std::string>& args) {
  DatasetToolOptions options;
  const Status s = ParseDatasetToolArgs(args, &options);
  return s.ok() ? "ok" : s.message();
}

TEST(DatasetOptionsTest, DefaultsAreTheRealisticSensor) {
  DatasetToolOptions options;
  ASSERT_TRUE(ParseDatasetToolArgs(Args({}), &options).ok());
  EXPECT_EQ(options.seeds, (std::vector<std::uint32_t>{1, 2, 3, 7}));
  EXPECT_EQ(options.config.split, "train");
  EXPECT_EQ(options.config.out_dir, "/tmp/d");
  EXPECT_EQ(options.config.snapshot_frames, (std::vector<int>{150, 300, 600, 900}));
  EXPECT_EQ(options.config.noise.model, sim::DepthNoiseModel::kKinectV1);
  EXPECT_TRUE(options.config.pose_error.enabled());
  EXPECT_DOUBLE_EQ(options.config.pose_error.translation_sigma_m, 0.02);
  EXPECT_DOUBLE_EQ(options.config.pose_error.yaw_sigma_deg, 0.5);
  EXPECT_EQ(options.config.house_style, sim::HouseStyle::kVaried);
  EXPECT_TRUE(options.config.model_library_dir.empty());
  EXPECT_FALSE(options.help);
}

TEST(DatasetOptionsTest, HouseAndLibraryFlags) {
  DatasetToolOptions options;
  ASSERT_TRUE(ParseDatasetToolArgs(Args({"--house-style", "classic", "--model-library", "/m",
                                         "--library-exclude", "goetz_sofa,kitchen_*",
                                         "--library-fraction", "0.25"}),
                                   &options)
                  .ok());
  EXPECT_EQ(options.config.house_style, sim::HouseStyle::kClassic);
  EXPECT_EQ(options.config.model_library_dir, "/m");
  EXPECT_EQ(options.config.library_exclude,
            (std::vector<std::string>{"goetz_sofa", "kitchen_*"}));
  EXPECT_TRUE(options.config.library_include.empty());
  EXPECT_DOUBLE_EQ(options.config.library_fraction, 0.25);
  EXPECT_EQ(options.config.model_library, nullptr);  // the tool loads it
  ASSERT_TRUE(ParseDatasetToolArgs(Args({"--model-library", "/m", "--library-models", "sofa"}),
                                   &options)
                  .ok());
  EXPECT_EQ(options.config.library_include, (std::vector<std::string>{"sofa"}));
  EXPECT_EQ(ErrorOf(Args({"--house-style", "fancy"})).rfind("--house-style:", 0), 0u);
  EXPECT_EQ(ErrorOf(Args({"--library-models", "sofa"})).rfind("--library-models:", 0), 0u);
  EXPECT_EQ(ErrorOf(Args({"--model-library", "/m", "--library-fraction", "2"}))
                .rfind("--library-fraction:", 0),
            0u);
}

TEST(DatasetOptionsTest, SensorAndPoseErrorFlags) {
  DatasetToolOptions options;
  ASSERT_TRUE(ParseDatasetToolArgs(Args({"--sensor", "gaussian", "--pose-error-m", "0.03",
                                         "--pose-error-deg", "1", "--frames", "60"}),
                                   &options)
                  .ok());
  EXPECT_EQ(options.config.noise.model, sim::DepthNoiseModel::kGaussian);
  EXPECT_DOUBLE_EQ(options.config.pose_error.translation_sigma_m, 0.03);
  EXPECT_DOUBLE_EQ(options.config.pose_error.vertical_sigma_m, 0.0075);
  EXPECT_DOUBLE_EQ(options.config.pose_error.yaw_sigma_deg, 1.0);
  EXPECT_DOUBLE_EQ(options.config.pose_error.roll_pitch_sigma_deg, 0.3);
  EXPECT_EQ(options.config.snapshot_frames, (std::vector<int>{10, 20, 40, 60}));
  ASSERT_TRUE(ParseDatasetToolArgs(Args({"--pose-error-m", "0", "--pose-error-deg", "0",
                                         "--sensor", "kinect"}),
                                   &options)
                  .ok());
  EXPECT_FALSE(options.config.pose_error.enabled());
  EXPECT_EQ(options.config.noise.model, sim::DepthNoiseModel::kKinect);
}

TEST(DatasetOptionsTest, ErrorsNameTheOption) {
  EXPECT_EQ(ErrorOf(Args({"--sensor", "kinect2"})).rfind("--sensor:", 0), 0u);
  EXPECT_EQ(ErrorOf(Args({"--pose-error-m", "x"})).rfind("--pose-error-m:", 0), 0u);
  EXPECT_EQ(ErrorOf(Args({"--pose-error-m", "-1"})).rfind("--pose-error-m", 0), 0u);
  EXPECT_NE(ErrorOf(Args({"--pose-error-deg", "90"})).find("yaw_sigma_deg"), std::string::npos);
  EXPECT_EQ(ErrorOf(Args({"--snapshots", "300,150"})).rfind("--snapshots:", 0), 0u);
  EXPECT_EQ(ErrorOf(Args({"--step-m", "0"})).rfind("--step-m:", 0), 0u);
  EXPECT_EQ(ErrorOf(Args({"--bogus", "1"})), "--bogus: unknown argument");
  EXPECT_EQ(ErrorOf(Args({"--frames"})), "--frames: needs a value");
  EXPECT_EQ(ErrorOf({"--split", "a", "--out", "b"}), "--seeds: required");
  EXPECT_EQ(ErrorOf({"--seeds", "5-3", "--out", "b"}).rfind("--seeds:", 0), 0u);
  DatasetToolOptions options;
  ASSERT_TRUE(ParseDatasetToolArgs({"--help"}, &options).ok());
  EXPECT_TRUE(options.help);
  EXPECT_NE(std::string(DatasetToolUsage()).find("--sensor"), std::string::npos);
}

}  // namespace
}  // namespace asu::semantic
