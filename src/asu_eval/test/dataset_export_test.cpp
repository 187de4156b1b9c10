#include "asu_eval/dataset_export.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "asu_eval/npy_writer.h"

namespace asu::semantic {
namespace {

namespace fs = std::filesystem;

const char* const kFiles[] = {"blocks.npy", "tsdf.npy",     "rgb.npy",
                              "target.npy", "instance.npy", "meta.json"};

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The data bytes of an .npy file (after its header).
std::string NpyData(const fs::path& path) {
  const std::string bytes = ReadAll(path);
  if (bytes.size() < 10) return "";
  const std::size_t header =
      10 + static_cast<unsigned char>(bytes[8]) + 256u * static_cast<unsigned char>(bytes[9]);
  return bytes.substr(header);
}

class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(fs::path(::testing::TempDir()) /
              ("dataset_export_test_" + std::to_string(::getpid()) + "_" + name)) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

TEST(DatasetExportTest, EncodeTsdf) {
  EXPECT_EQ(EncodeTsdf(0.0f, 0.0f, 0.15), kUnobservedTsdfCode);
  EXPECT_EQ(EncodeTsdf(0.1f, 0.0f, 0.15), kUnobservedTsdfCode);
  EXPECT_EQ(EncodeTsdf(0.0f, 1.0f, 0.15), 0);
  EXPECT_EQ(EncodeTsdf(0.15f, 2.0f, 0.15), 127);
  EXPECT_EQ(EncodeTsdf(0.3f, 2.0f, 0.15), 127);     // clamped
  EXPECT_EQ(EncodeTsdf(-0.15f, 2.0f, 0.15), -127);  // -128 stays reserved for unobserved
  EXPECT_EQ(EncodeTsdf(-1.0f, 2.0f, 0.15), -127);
  EXPECT_EQ(EncodeTsdf(0.075f, 1.0f, 0.15), 64);   // 63.5 rounds away from zero
  EXPECT_EQ(EncodeTsdf(-0.03f, 1.0f, 0.15), -25);  // -25.4
}

TEST(DatasetExportTest, FloorAreaForSeedIsDeterministicAndSpreadOverTheRange) {
  double lo = 1e9, hi = 0.0;
  for (std::uint32_t seed = 0; seed < 200; ++seed) {
    const double a = FloorAreaForSeed(seed, 60.0, 250.0);
    EXPECT_EQ(a, FloorAreaForSeed(seed, 60.0, 250.0));
    EXPECT_GE(a, 60.0);
    EXPECT_LT(a, 250.0);
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  EXPECT_LT(lo, 70.0);
  EXPECT_GT(hi, 240.0);
  EXPECT_EQ(FloorAreaForSeed(5, 100.0, 100.0), 100.0);
}

TEST(DatasetExportTest, ValidateNamesTheField) {
  DatasetExportConfig config;
  config.out_dir = "/tmp/x";
  EXPECT_TRUE(config.validate().ok());
  auto field_of = [](const DatasetExportConfig& c) {
    const Status s = c.validate();
    return s.ok() ? std::string("ok") : s.message().substr(0, s.message().find(':'));
  };
  DatasetExportConfig c = config;
  c.snapshot_frames = {300, 150};
  EXPECT_EQ(field_of(c), "snapshot_frames");
  c = config;
  c.snapshot_frames = {150, 901};
  EXPECT_EQ(field_of(c), "snapshot_frames");
  c = config;
  c.split = "../escape";
  EXPECT_EQ(field_of(c), "split");
  c = config;
  c.area_max_m2 = 50.0;
  EXPECT_EQ(field_of(c), "area_max_m2");
  c = config;
  c.step_m = 0.0;
  EXPECT_EQ(field_of(c), "step_m");
  c = config;
  c.out_dir.clear();
  EXPECT_EQ(field_of(c), "out_dir");
  c = config;
  c.noise.kinect_v1.speckle_dropout = -0.1;
  EXPECT_EQ(field_of(c), "noise");
  c = config;
  c.pose_error.correlation_frames = 0.0;
  EXPECT_EQ(field_of(c), "pose_error");
}

TEST(DatasetExportTest, SnapshotArraysOfAHandMadeVolume) {
  TempDir dir("arrays");
  fusion::TsdfVolume volume{fusion::TsdfConfig()};
  const double trunc = volume.config().truncation_distance_m;
  // Two blocks allocated in reverse order: the file lists them sorted (x, then y, then z).
  fusion::TsdfBlock* b1 = volume.allocateBlock(BlockIndex(1, -1, 0));
  fusion::TsdfBlock* b0 = volume.allocateBlock(BlockIndex(0, 5, -2));
  b0->tsdf_m[3] = 0.01f;
  b0->weight[3] = 2.0f;
  b0->rgb[9] = 10;
  b0->rgb[10] = 20;
  b0->rgb[11] = 30;
  b0->rgb[12] = 99;  // voxel 4: colour but no weight -> written as 0
  b1->tsdf_m[511] = -0.5f;
  b1->weight[511] = 1.0f;
  sim::GroundTruthGrid gt;
  gt.voxels.push_back({BlockIndex(0, 5, -2) * 8 + VoxelIndex(3, 0, 0), 7, 42});
  const GroundTruthLookup lookup(gt);
  SnapshotStats stats;
  ASSERT_TRUE(WriteSnapshotArrays(volume, lookup, dir.path().string(), &stats).ok());
  EXPECT_EQ(stats.num_blocks, 2u);
  EXPECT_EQ(stats.observed_voxels, 2u);
  EXPECT_EQ(stats.surface_voxels, 1u);
  EXPECT_EQ(stats.target_voxels, 1u);
  EXPECT_EQ(stats.target_voxels_per_class[7], 1u);

  const std::string blocks = NpyData(dir.path() / "blocks.npy");
  const std::vector<std::int32_t> want_blocks{0, 5, -2, 1, -1, 0};
  EXPECT_EQ(blocks, std::string(reinterpret_cast<const char*>(want_blocks.data()), 24));
  EXPECT_EQ(ReadAll(dir.path() / "blocks.npy").substr(0, 128), NpyHeader(NpyDtype::kInt32, {2, 3}));

  const std::string tsdf = NpyData(dir.path() / "tsdf.npy");
  ASSERT_EQ(tsdf.size(), 1024u);
  for (int i = 0; i < 1024; ++i) {
    const std::int8_t want = i == 3 ? EncodeTsdf(0.01f, 2.0f, trunc) : (i == 1023 ? -127 : -128);
    ASSERT_EQ(static_cast<std::int8_t>(tsdf[i]), want) << i;
  }
  const std::string rgb = NpyData(dir.path() / "rgb.npy");
  ASSERT_EQ(rgb.size(), 3u * 1024u);
  for (int i = 0; i < 3 * 1024; ++i) {
    const int want = i == 9 ? 10 : (i == 10 ? 20 : (i == 11 ? 30 : 0));
    ASSERT_EQ(static_cast<unsigned char>(rgb[i]), want) << i;
  }
  const std::string target = NpyData(dir.path() / "target.npy");
  const std::string instance = NpyData(dir.path() / "instance.npy");
  ASSERT_EQ(target.size(), 1024u);
  ASSERT_EQ(instance.size(), 2048u);
  for (int i = 0; i < 1024; ++i) {
    ASSERT_EQ(static_cast<unsigned char>(target[i]), i == 3 ? 7 : 255) << i;
    const int inst = static_cast<unsigned char>(instance[2 * i]) +
                     256 * static_cast<unsigned char>(instance[2 * i + 1]);
    ASSERT_EQ(inst, i == 3 ? 42 : 0) << i;
  }
}

TEST(DatasetExportTest, NonFiniteVoxelIsAnErrorNamingTheBlock) {
  TempDir dir("nonfinite");
  fusion::TsdfVolume volume{fusion::TsdfConfig()};
  fusion::TsdfBlock* b = volume.allocateBlock(BlockIndex(2, 3, 4));
  b->tsdf_m[5] = std::numeric_limits<float>::quiet_NaN();
  b->weight[5] = 1.0f;
  SnapshotStats stats;
  const Status s = WriteSnapshotArrays(volume, GroundTruthLookup(sim::GroundTruthGrid()),
                                       dir.path().string(), &stats);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("(2, 3, 4)"), std::string::npos) << s.message();
}

DatasetExportConfig TinyConfig(const fs::path& out) {
  DatasetExportConfig config;
  config.out_dir = out.string();
  config.split = "unit";
  config.frames = 30;
  config.snapshot_frames = {15, 30};
  config.area_min_m2 = 60.0;
  config.area_max_m2 = 90.0;
  return config;
}

TEST(DatasetExportTest, SameSeedGivesByteIdenticalSnapshotsAndResumes) {
  TempDir dir_a("run_a"), dir_b("run_b");
  const std::uint32_t seed = 11;
  SceneExportSummary a, b;
  {
    const Status st = ExportSceneSnapshots(TinyConfig(dir_a.path()), seed, &a);
    ASSERT_TRUE(st.ok()) << st.message();
  }
  {
    const Status st = ExportSceneSnapshots(TinyConfig(dir_b.path()), seed, &b);
    ASSERT_TRUE(st.ok()) << st.message();
  }
  EXPECT_EQ(a.snapshots_written, 2);
  EXPECT_EQ(a.frames_integrated, 30);
  EXPECT_GT(a.last.num_blocks, 50u);
  EXPECT_GT(a.last.target_voxels, 1000u);
  // Nearly every observed surface voxel finds ground truth within one voxel.
  EXPECT_GT(a.last.target_voxels, a.last.surface_voxels * 9 / 10);
  for (int frames : {15, 30}) {
    const fs::path pa = SnapshotDir(TinyConfig(dir_a.path()), seed, frames);
    const fs::path pb = SnapshotDir(TinyConfig(dir_b.path()), seed, frames);
    for (const char* file : kFiles) {
      const std::string bytes = ReadAll(pa / file);
      EXPECT_FALSE(bytes.empty()) << pa / file;
      EXPECT_TRUE(bytes == ReadAll(pb / file)) << file << " differs at " << frames << " frames";
    }
    const nlohmann::json meta = nlohmann::json::parse(ReadAll(pa / "meta.json"));
    EXPECT_EQ(meta["format"], kDatasetFormat);
    EXPECT_EQ(meta["seed"], seed);
    EXPECT_EQ(meta["split"], "unit");
    EXPECT_EQ(meta["frames"], frames);
    EXPECT_EQ(meta["block_size_voxels"], 8);
    EXPECT_EQ(meta["voxel_size_m"], 0.05);
    EXPECT_GE(meta["floor_area_m2"].get<double>(), 55.0);
    EXPECT_EQ(meta["target_voxels"].size(), static_cast<std::size_t>(kNumClasses - 1));
    std::size_t sum = 0;
    for (const auto& item : meta["target_voxels"].items()) sum += item.value().get<std::size_t>();
    EXPECT_EQ(sum, meta["num_target_voxels"].get<std::size_t>());
    EXPECT_GT(meta["target_voxels"]["wall"].get<std::size_t>(), 0u);
    // The file sizes follow from num_blocks.
    const std::size_t k = meta["num_blocks"];
    EXPECT_EQ(NpyData(pa / "tsdf.npy").size(), k * 512);
    EXPECT_EQ(NpyData(pa / "rgb.npy").size(), k * 512 * 3);
    EXPECT_EQ(NpyData(pa / "instance.npy").size(), k * 512 * 2);
  }
  // No temporary folder is left behind.
  for (const auto& entry : fs::directory_iterator(dir_a.path() / "unit")) {
    EXPECT_NE(entry.path().filename().string()[0], '.') << entry.path();
  }

  // A second run skips both snapshots and leaves them as they are.
  const fs::path f30 = SnapshotDir(TinyConfig(dir_a.path()), seed, 30);
  const std::string tsdf_before = ReadAll(f30 / "tsdf.npy");
  SceneExportSummary again;
  {
    const Status st = ExportSceneSnapshots(TinyConfig(dir_a.path()), seed, &again);
    ASSERT_TRUE(st.ok()) << st.message();
  }
  EXPECT_EQ(again.snapshots_written, 0);
  EXPECT_EQ(again.snapshots_skipped, 2);
  EXPECT_EQ(again.frames_integrated, 0);
  EXPECT_EQ(again.last.num_blocks, a.last.num_blocks);
  EXPECT_EQ(ReadAll(f30 / "tsdf.npy"), tsdf_before);

  // A folder without meta.json (an interrupted writer) is rewritten; the survey stops at the
  // last missing snapshot.
  const fs::path f15 = SnapshotDir(TinyConfig(dir_a.path()), seed, 15);
  fs::remove(f15 / "meta.json");
  fs::remove(f15 / "rgb.npy");
  SceneExportSummary resumed;
  {
    const Status st = ExportSceneSnapshots(TinyConfig(dir_a.path()), seed, &resumed);
    ASSERT_TRUE(st.ok()) << st.message();
  }
  EXPECT_EQ(resumed.snapshots_written, 1);
  EXPECT_EQ(resumed.snapshots_skipped, 1);
  EXPECT_EQ(resumed.frames_integrated, 15);
  for (const char* file : kFiles) {
    EXPECT_TRUE(ReadAll(f15 / file) ==
                ReadAll(fs::path(SnapshotDir(TinyConfig(dir_b.path()), seed, 15)) / file))
        << file;
  }

  // Snapshots made with other settings are not silently reused.
  DatasetExportConfig other = TinyConfig(dir_a.path());
  other.step_m = 0.2;
  SceneExportSummary refused;
  const Status s = ExportSceneSnapshots(other, seed, &refused);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("seed 11"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("step_m"), std::string::npos) << s.message();
}

TEST(DatasetExportTest, DifferentSeedsGiveDifferentData) {
  TempDir dir("seeds");
  DatasetExportConfig config = TinyConfig(dir.path());
  config.frames = 10;
  config.snapshot_frames = {10};
  SceneExportSummary a, b;
  {
    const Status st = ExportSceneSnapshots(config, 3, &a);
    ASSERT_TRUE(st.ok()) << st.message();
  }
  {
    const Status st = ExportSceneSnapshots(config, 4, &b);
    ASSERT_TRUE(st.ok()) << st.message();
  }
  EXPECT_NE(ReadAll(fs::path(SnapshotDir(config, 3, 10)) / "tsdf.npy"),
            ReadAll(fs::path(SnapshotDir(config, 4, 10)) / "tsdf.npy"));
}

TEST(DatasetExportTest, SurveyStartMovesIntoTheLargestFreeRegion) {
  // With the survey's own 0.35 m margin, seed 11's small house has its start pose too close to
  // furniture: the survey starts at the nearest cell of the largest free region instead.
  TempDir dir("start");
  DatasetExportConfig config = TinyConfig(dir.path());
  config.frames = 5;
  config.snapshot_frames = {5};
  config.survey_clearance_m = 0.35;
  config.house_style = sim::HouseStyle::kClassic;  // the house described above
  SceneExportSummary summary;
  const Status st = ExportSceneSnapshots(config, 11, &summary);
  ASSERT_TRUE(st.ok()) << st.message();
  EXPECT_GT(summary.start_moved_m, 0.0);
  EXPECT_LT(summary.start_moved_m, 5.0);
  const nlohmann::json meta =
      nlohmann::json::parse(ReadAll(fs::path(SnapshotDir(config, 11, 5)) / "meta.json"));
  EXPECT_EQ(meta["survey_start_moved_m"].get<double>(), summary.start_moved_m);
  EXPECT_EQ(meta["survey_clearance_m"].get<double>(), 0.35);
}

}  // namespace
}  // namespace asu::semantic
