// The image path of the semantic benchmark: its options, and on a small house (a whole scan with
// the fixture image model) the 3-D figures unchanged by it and weight 0 equal to them exactly;
// the world entries' keys.
#include "asu_eval/bench_image_fusion.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "asu_eval/bench_figures.h"
#include "asu_eval/bench_options.h"
#include "asu_eval/bench_scan.h"
#include "asu_eval/bench_worlds.h"
#include "asu_sim/scene_io.h"
#include "shipped_model.h"

namespace asu::semantic {
namespace {

namespace fs = std::filesystem;
const std::string kFixture = std::string(ASU_SEMANTIC_TEST_DIR) + "/fixtures/image_17_classes.onnx";
constexpr int kFrames = 12;  // images at frames 0, 5, 10

Status Parse(std::vector<const char*> args, BenchOptions* o) {
  args.insert(args.begin(), "asu_semantic_bench");
  return ParseBenchOptions(static_cast<int>(args.size()), args.data(), o);
}

TEST(BenchImageFusion, Options) {
  BenchOptions o;
  ASSERT_TRUE(Parse({}, &o).ok());
  EXPECT_TRUE(o.image_model_path.empty());
  EXPECT_EQ(o.image_every, 5);
  EXPECT_EQ(o.image_weights, (std::vector<double>{0.0, 0.5, 1.0, 2.0}));
  ASSERT_TRUE(Parse({"--image-model", kFixture.c_str(), "--image-every", "3", "--image-weights",
                     "0,0.25,1e0", "--image-pooling", "max"},
                    &o)
                  .ok());
  EXPECT_EQ(o.image_model_path, kFixture);
  EXPECT_EQ(o.image_every, 3);
  EXPECT_EQ(o.image_weights, (std::vector<double>{0.0, 0.25, 1.0}));
  EXPECT_TRUE(o.image_pooling_max);
  struct Bad {
    std::vector<const char*> args;
    const char* named;
  };
  const std::vector<Bad> bad = {
      {{"--image-model", "/nonexistent/m.onnx"}, "/nonexistent/m.onnx"},
      {{"--image-model", kFixture.c_str(), "--image-every", "0"}, "--image-every"},
      {{"--image-model", kFixture.c_str(), "--image-weights", "0,x"}, "--image-weights"},
      {{"--image-model", kFixture.c_str(), "--image-weights", "0,-1"}, "--image-weights"},
      {{"--image-model", kFixture.c_str(), "--image-weights", "0,,1"}, "--image-weights"},
      {{"--image-model", kFixture.c_str(), "--image-pooling", "median"}, "--image-pooling"},
      {{"--image-weights", "0,1"}, "needs --image-model"},
      {{"--image-every", "2"}, "needs --image-model"},
  };
  for (const Bad& b : bad) {
    BenchOptions p;
    const Status s = Parse(b.args, &p);
    ASSERT_FALSE(s.ok()) << b.named;
    EXPECT_NE(s.message().find(b.named), std::string::npos) << s.message();
  }
}

ImageFusionSetup FixtureSetup() {
  ImageFusionSetup setup;
  ImageModelConfig config;
  config.path = kFixture;
  std::unique_ptr<ImageModel> model;
  const Status s = ImageModel::Load(config, &model);
  EXPECT_TRUE(s.ok()) << s.message();
  setup.model = std::move(model);
  setup.model_path = kFixture;
  setup.weights = {0.0, 1.0, 8.0};
  return setup;
}

bool SameCounts(const ConfusionMatrix& a, const ConfusionMatrix& b) {
  for (ClassId t = 0; t < kNumClasses; ++t)
    for (ClassId p = 0; p < kNumClasses; ++p)
      if (a.count(t, p) != b.count(t, p)) return false;
  return true;
}

TEST(BenchImageFusion, WeightZeroIsTheThreeDMapAndTheMapIsUnchanged) {
  DatasetExportConfig dataset;
  dataset.frames = kFrames;
  BenchScene bs;
  ASSERT_TRUE(MakeHouseBenchScene(dataset, 1000, &bs).ok());
  const auto model = test::LoadShippedModel();
  ScanScore plain, with_image;
  ASSERT_TRUE(ScoreWholeScan(bs, model, {}, &plain).ok());
  const ImageFusionSetup setup = FixtureSetup();
  ImageFusionFigures f;
  const Status s = ScoreWholeScan(bs, model, {}, &with_image, &setup, &f);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_GT(plain.confusion.total(), 1000u);
  EXPECT_TRUE(SameCounts(plain.confusion, with_image.confusion));
  ASSERT_EQ(f.combined.size(), 3u);
  EXPECT_TRUE(SameCounts(f.combined[0], plain.confusion));
  EXPECT_EQ(f.target_voxels, plain.confusion.total());
  // The random fixture's evidence at weight 8 changes labels.
  EXPECT_FALSE(SameCounts(f.combined[2], plain.confusion));
  EXPECT_EQ(f.image_ms.size(), 3u);
  EXPECT_EQ(f.pooling_ms.size(), 3u);
  EXPECT_GT(f.covered_own, f.target_voxels / 4);
  EXPECT_EQ(f.image_only.total(), f.covered_own + f.covered_neighbour);
  EXPECT_EQ(f.three_d_on_covered.total(), f.image_only.total());
  EXPECT_GT(f.max_memory_bytes, 0u);
  const nlohmann::json w = f.weightsJson();
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[0].at("weight").get<double>(), 0.0);
  EXPECT_EQ(w[0].at("voxel_accuracy").get<double>(), plain.confusion.accuracy());
  EXPECT_EQ(w[0].at("mean_iou").get<double>(), plain.confusion.meanIou());
  EXPECT_EQ(w[0].at("per_class_iou"), ClassIouJson(plain.confusion));
  const nlohmann::json st = f.statsJson(setup);
  EXPECT_EQ(st.at("images").get<std::size_t>(), 3u);
  EXPECT_EQ(st.at("pooling").get<std::string>(), "mean");
  // Merging two scenes adds their counts.
  ImageFusionFigures twice;
  twice.merge(f);
  twice.merge(f);
  EXPECT_EQ(twice.combined[1].total(), 2 * f.combined[1].total());
  EXPECT_EQ(twice.image_ms.size(), 6u);
}

// With the renderer's class images as the 2-D output, the pooled labels must be right on almost
// every covered voxel: the back-projection puts each cell's evidence where its surface is.
TEST(BenchImageFusion, GroundTruthImagesLandOnTheirVoxels) {
  BenchOptions o;
  ASSERT_TRUE(Parse({"--image-model", kImageOracle}, &o).ok());
  DatasetExportConfig dataset;
  dataset.frames = kFrames;
  BenchScene bs;
  ASSERT_TRUE(MakeHouseBenchScene(dataset, 1000, &bs).ok());
  ImageFusionSetup setup;
  setup.oracle = true;
  setup.model_path = kImageOracle;
  setup.weights = {0.0, 1.0};
  ScanScore score;
  ImageFusionFigures f;
  const Status s = ScoreWholeScan(bs, test::LoadShippedModel(), {}, &score, &setup, &f);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_GT(f.image_only.total(), 1000u);
  EXPECT_GT(f.image_only.accuracy(), 0.9);
  EXPECT_GE(f.combined[1].accuracy(), f.combined[0].accuracy());
}

TEST(BenchImageFusion, WorldEntriesCarryTheFiguresBesideTheThreeDOnes) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("bench_image_fusion_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  sim::Scene scene;
  ASSERT_TRUE(sim::GenerateHouse(sim::HouseConfig(), 1001, &scene).ok());
  const std::string house = (dir / "house_1001.yaml").string();
  ASSERT_TRUE(sim::SaveScene(scene, house).ok());
  const ImageFusionSetup setup = FixtureSetup();
  nlohmann::json plain, with_image;
  const auto model = test::LoadShippedModel();
  ASSERT_TRUE(RunBenchWorlds({{house, "house_1001.yaml", ""}}, kFrames, model, &plain).ok());
  const Status s =
      RunBenchWorlds({{house, "house_1001.yaml", ""}}, kFrames, model, &with_image, {}, &setup);
  ASSERT_TRUE(s.ok()) << s.message();
  const nlohmann::json& a = plain.at("worlds").at("house_1001.yaml");
  const nlohmann::json& b = with_image.at("worlds").at("house_1001.yaml");
  EXPECT_FALSE(a.contains("image_fusion"));
  EXPECT_EQ(a.at("voxel_accuracy"), b.at("voxel_accuracy"));
  EXPECT_EQ(a.at("per_class_iou"), b.at("per_class_iou"));
  ASSERT_EQ(b.at("image_fusion").size(), 3u);
  EXPECT_EQ(b.at("image_fusion")[0].at("voxel_accuracy"), a.at("voxel_accuracy"));
  EXPECT_EQ(b.at("image_fusion")[0].at("mean_iou"), a.at("mean_iou"));
  EXPECT_TRUE(b.at("image_fusion_stats").at("ms_per_image_median").is_number());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace asu::semantic
