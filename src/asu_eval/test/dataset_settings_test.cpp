// The sensor and house settings in meta.json: what they record, and which old snapshots match.
#include "asu_eval/dataset_settings.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace asu::semantic {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(fs::path(::testing::TempDir()) /
              ("dataset_settings_test_" + std::to_string(::getpid()) + "_" + name)) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

DatasetExportConfig TinyConfig(const fs::path& out) {
  DatasetExportConfig config;
  config.out_dir = out.string();
  config.split = "unit";
  config.frames = 5;
  config.snapshot_frames = {5};
  config.area_min_m2 = 60.0;
  config.area_max_m2 = 90.0;
  return config;
}

TEST(DatasetSettingsTest, SensorJsonHoldsTheFieldsOfItsModelOnly) {
  sim::DepthNoiseConfig noise;
  noise.model = sim::DepthNoiseModel::kGaussian;
  noise.sigma_m = 0.02;
  EXPECT_EQ(DepthSensorSettingsJson(noise),
            nlohmann::json({{"model", "gaussian"}, {"sigma_m", 0.02}}));
  noise.model = sim::DepthNoiseModel::kKinect;
  EXPECT_EQ(DepthSensorSettingsJson(noise),
            nlohmann::json({{"model", "kinect"}, {"kinect_sigma_per_m2", 0.0028}}));
  noise.model = sim::DepthNoiseModel::kKinectV1;
  const nlohmann::json v1 = DepthSensorSettingsJson(noise);
  EXPECT_EQ(v1["artifacts"]["baseline_m"], 0.075);
  EXPECT_EQ(v1["artifacts"].size(), 13u);
  EXPECT_FALSE(v1.contains("sigma_m"));
  PoseErrorConfig off;
  off.translation_sigma_m = off.vertical_sigma_m = off.yaw_sigma_deg = off.roll_pitch_sigma_deg = 0;
  EXPECT_TRUE(PoseErrorSettingsJson(off).is_null());
  EXPECT_EQ(PoseErrorSettingsJson(PoseErrorConfig())["yaw_sigma_deg"], 0.5);
  EXPECT_TRUE(ModelLibrarySettingsJson(nullptr, 0.5).is_null());
  sim::ModelLibrary library;
  library.models.resize(2);
  library.models[0].name = "zebra_sofa";
  library.models[0].class_id = ToId(SemanticClass::kSofa);
  library.models[1].name = "alpha_chair";
  library.models[1].class_id = ToId(SemanticClass::kChair);
  EXPECT_TRUE(ModelLibrarySettingsJson(&library, 0.0).is_null());
  EXPECT_EQ(ModelLibrarySettingsJson(&library, 0.5).dump(),
            R"({"fraction":0.5,"models":{"alpha_chair":"chair","zebra_sofa":"sofa"}})");
  const nlohmann::json legacy = LegacyDatasetSettings();
  EXPECT_EQ(legacy["house_style"], "classic");
  EXPECT_EQ(legacy["depth_sensor"]["model"], "gaussian");
}

TEST(DatasetSettingsTest, MetaRecordsTheSensorAndOldSnapshotsMatchTheOldSensorOnly) {
  TempDir dir("sensor");
  DatasetExportConfig config = TinyConfig(dir.path());
  ASSERT_EQ(config.noise.model, sim::DepthNoiseModel::kKinectV1);  // the dataset default
  SceneExportSummary summary;
  {
    const Status st = ExportSceneSnapshots(config, 2, &summary);
    ASSERT_TRUE(st.ok()) << st.message();
  }
  const fs::path meta_path = fs::path(SnapshotDir(config, 2, 5)) / "meta.json";
  nlohmann::json meta = nlohmann::json::parse(ReadAll(meta_path));
  EXPECT_EQ(meta["depth_sensor"]["model"], "kinect_v1");
  EXPECT_EQ(meta["depth_sensor"]["artifacts"]["disparity_step_px"], 0.125);
  EXPECT_EQ(meta["pose_error"]["translation_sigma_m"], 0.02);
  // Another sensor does not reuse it.
  DatasetExportConfig gaussian = config;
  gaussian.noise.model = sim::DepthNoiseModel::kGaussian;
  Status s = ExportSceneSnapshots(gaussian, 2, &summary);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("depth_sensor"), std::string::npos) << s.message();

  // A snapshot from before the sensor was recorded stands for gaussian 0.03 m at the true pose.
  DatasetExportConfig legacy = gaussian;
  legacy.split = "legacy";
  legacy.pose_error.translation_sigma_m = legacy.pose_error.vertical_sigma_m = 0.0;
  legacy.pose_error.yaw_sigma_deg = legacy.pose_error.roll_pitch_sigma_deg = 0.0;
  legacy.house_style = sim::HouseStyle::kClassic;
  {
    const Status st = ExportSceneSnapshots(legacy, 2, &summary);
    ASSERT_TRUE(st.ok()) << st.message();
  }
  const fs::path legacy_meta = fs::path(SnapshotDir(legacy, 2, 5)) / "meta.json";
  meta = nlohmann::json::parse(ReadAll(legacy_meta));
  EXPECT_EQ(meta["depth_sensor"], nlohmann::json({{"model", "gaussian"}, {"sigma_m", 0.03}}));
  EXPECT_TRUE(meta["pose_error"].is_null());
  EXPECT_EQ(meta["house_style"], "classic");
  EXPECT_TRUE(meta["model_library"].is_null());
  for (const char* key : {"depth_sensor", "pose_error", "house_style", "model_library"}) {
    meta.erase(key);
  }
  std::ofstream(legacy_meta) << meta.dump(2);
  {
    const Status st = ExportSceneSnapshots(legacy, 2, &summary);
    ASSERT_TRUE(st.ok()) << st.message();
    EXPECT_EQ(summary.snapshots_skipped, 1);
  }
  DatasetExportConfig now = legacy;
  now.noise = DatasetDefaultNoise();
  s = ExportSceneSnapshots(now, 2, &summary);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("depth_sensor"), std::string::npos) << s.message();
  DatasetExportConfig drifting = legacy;
  drifting.pose_error = PoseErrorConfig();
  s = ExportSceneSnapshots(drifting, 2, &summary);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("pose_error"), std::string::npos) << s.message();
  DatasetExportConfig varied = legacy;
  varied.house_style = sim::HouseStyle::kVaried;
  s = ExportSceneSnapshots(varied, 2, &summary);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("house_style"), std::string::npos) << s.message();
}

// ../shared/models/pal_furniture (skipped without it): the library's models are recorded.
TEST(DatasetSettingsTest, ModelLibraryModelsAreRecorded) {
  // Through the workspace's symlink, as a user may give it.
  const fs::path pal = fs::path(ASU_SEMANTIC_TEST_DIR) / "../../../../shared/models/pal_furniture";
  if (!fs::is_directory(pal)) GTEST_SKIP() << "../shared/models/pal_furniture is absent";
  TempDir dir("library");
  DatasetExportConfig config = TinyConfig(dir.path());
  config.model_library_dir = pal.string();
  config.library_exclude = {"goetz_*", "wardrobe"};
  ASSERT_TRUE(config.validate().ok());
  {
    std::vector<std::string> warnings;
    const Status st = LoadDatasetModelLibrary(&config, &warnings);
    ASSERT_TRUE(st.ok()) << st.message() << (warnings.empty() ? "" : "; " + warnings[0]);
  }
  ASSERT_NE(config.model_library, nullptr);
  SceneExportSummary summary;
  {
    const Status st = ExportSceneSnapshots(config, 6, &summary);
    ASSERT_TRUE(st.ok()) << st.message();
  }
  const nlohmann::json meta =
      nlohmann::json::parse(ReadAll(fs::path(SnapshotDir(config, 6, 5)) / "meta.json"));
  EXPECT_EQ(meta["house_style"], "varied");
  const nlohmann::json& models = meta["model_library"]["models"];
  EXPECT_EQ(models.size(), config.model_library->models.size());
  EXPECT_EQ(models.value("ikea_folke_chair", ""), "chair");
  EXPECT_FALSE(models.contains("goetz_sofa"));
  EXPECT_FALSE(models.contains("wardrobe"));
  EXPECT_EQ(meta["model_library"]["fraction"], 0.5);
  // Without the library the settings differ.
  DatasetExportConfig plain = TinyConfig(dir.path());
  const Status s = ExportSceneSnapshots(plain, 6, &summary);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("model_library"), std::string::npos) << s.message();
  DatasetExportConfig bad = plain;
  bad.library_include = {"chair"};
  EXPECT_EQ(bad.validate().message().rfind("library_include", 0), 0u);
}

}  // namespace
}  // namespace asu::semantic
