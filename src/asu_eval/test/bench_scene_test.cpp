// The benchmark's test scenes are made exactly like the dataset tool's training scenes.
#include "asu_eval/bench_scene.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "asu_eval/label_targets.h"
#include "asu_semantic/semantic_input.h"
#include "asu_sim/ground_truth.h"
#include "asu_sim/navigability.h"

namespace asu::semantic {
namespace {

namespace fs = std::filesystem;

TEST(BenchScene, HouseEqualsTheDatasetToolsScene) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("bench_scene_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  DatasetExportConfig config;
  config.out_dir = dir.string();
  config.split = "test";
  config.frames = 12;
  config.snapshot_frames = {12};
  // The benchmark's test houses are surveyed as before the realistic training sensor: classic
  // houses, the Gaussian depth noise and true poses; the dataset tool made them so with these.
  config.house_style = sim::HouseStyle::kClassic;
  config.noise = sim::DepthNoiseConfig();
  config.pose_error.translation_sigma_m = 0.0;
  config.pose_error.vertical_sigma_m = 0.0;
  config.pose_error.yaw_sigma_deg = 0.0;
  config.pose_error.roll_pitch_sigma_deg = 0.0;
  const std::uint32_t seed = 3000;
  SceneExportSummary summary;
  const Status exported = ExportSceneSnapshots(config, seed, &summary);
  ASSERT_TRUE(exported.ok()) << exported.message();
  nlohmann::json meta;
  std::ifstream(fs::path(SnapshotDir(config, seed, 12)) / "meta.json") >> meta;
  fs::remove_all(dir);

  BenchScene bs;
  const Status made = MakeHouseBenchScene(config, seed, &bs);
  ASSERT_TRUE(made.ok()) << made.message();
  EXPECT_EQ(bs.target_floor_area_m2, meta["target_floor_area_m2"].get<double>());
  EXPECT_EQ(bs.scene.floor_area_m2, meta["floor_area_m2"].get<double>());
  EXPECT_EQ(bs.start_moved_m, meta["survey_start_moved_m"].get<double>());
  ASSERT_EQ(bs.poses.size(), 12u);
  EXPECT_EQ(bs.render.noise.seed, seed);

  // The same frames fused give the same volume and the same targets.
  fusion::TsdfVolume volume{fusion::TsdfConfig()};
  const Status fused = FuseWholeSurvey(bs, &volume);
  ASSERT_TRUE(fused.ok()) << fused.message();
  const GroundTruthLookup lookup(sim::ComputeGroundTruth(bs.scene, volume.config().voxel_size_m));
  std::vector<std::uint8_t> target(kBlockVoxels);
  std::vector<std::uint16_t> instance(kBlockVoxels);
  std::size_t targets = 0;
  for (const auto& kv : volume.blocks()) {
    targets += TargetsForBlock(volume, *kv.second, lookup, target.data(), instance.data());
  }
  EXPECT_EQ(volume.numBlocks(), meta["num_blocks"].get<std::size_t>());
  EXPECT_EQ(targets, meta["num_target_voxels"].get<std::size_t>());
  EXPECT_GT(targets, 0u);
}

TEST(BenchScene, SurveyStartMovesIntoTheLargestFreeRegion) {
  sim::Scene scene;
  ASSERT_TRUE(sim::GenerateHouse(sim::HouseConfig(), 3001, &scene).ok());
  const sim::RobotConfig robot;
  const sim::SurveyConfig survey = BenchSurveyConfig(DatasetExportConfig(), 3001);
  // A start outside the house is moved onto the nearest free cell of the largest region.
  sim::Scene moved = scene;
  moved.start_pose.x_m = scene.bounds().max().x() + 5.0;
  const double d = PlaceSurveyStart(robot, survey, &moved);
  EXPECT_GT(d, 5.0);
  const sim::FreeSpaceGrid grid = sim::BuildFreeSpaceGrid(
      moved, robot.body_radius_m + survey.clearance_m, robot.camera_height_m);
  EXPECT_TRUE(grid.isFree(Eigen::Vector2d(moved.start_pose.x_m, moved.start_pose.y_m)));
  // Placed once, it stays.
  sim::Scene again = moved;
  EXPECT_EQ(PlaceSurveyStart(robot, survey, &again), 0.0);
  EXPECT_EQ(again.start_pose.x_m, moved.start_pose.x_m);
}

}  // namespace
}  // namespace asu::semantic
