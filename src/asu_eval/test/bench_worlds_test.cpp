// The whole-scan parts of the semantic benchmark: foreign worlds and the held-out-model split.
#include "asu_eval/bench_worlds.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "asu_sim/scene_io.h"
#include "shipped_model.h"

namespace asu::semantic {
namespace {

namespace fs = std::filesystem;
using test::LoadShippedModel;

constexpr int kFrames = 6;  // a few frames: the figures' plumbing, not the model's quality

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / (name + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

// A generated house saved as a scene file: a world the loader reads.
std::string HouseSceneFile(const fs::path& dir, std::uint32_t seed) {
  sim::Scene scene;
  EXPECT_TRUE(sim::GenerateHouse(sim::HouseConfig(), seed, &scene).ok());
  const std::string path = (dir / ("house_" + std::to_string(seed) + ".yaml")).string();
  const Status s = sim::SaveScene(scene, path);
  EXPECT_TRUE(s.ok()) << s.message();
  return path;
}

TEST(BenchWorlds, EveryWorldIsScoredUnderItsFileName) {
  const fs::path dir = TempDir("bench_worlds");
  const std::string house = HouseSceneFile(dir, 3001);
  const std::vector<BenchWorld> worlds = {
      {"/nonexistent/bookstore.world", "bookstore.world", "bookstore"},
      {house, "house_3001.yaml", ""}};
  nlohmann::json j;
  const Status s = RunBenchWorlds(worlds, kFrames, LoadShippedModel(), &j);
  ASSERT_TRUE(s.ok()) << s.message();
  // The missing bookstore is reported, its keys kept.
  EXPECT_TRUE(j.at("bookstore_voxel_accuracy").is_null());
  EXPECT_NE(j.at("bookstore_skipped").get<std::string>().find("/nonexistent/bookstore.world"),
            std::string::npos);
  EXPECT_TRUE(j.at("worlds").at("bookstore.world").contains("skipped"));
  const nlohmann::json& w = j.at("worlds").at("house_3001.yaml");
  EXPECT_GT(w.at("voxels").get<std::size_t>(), 1000u);
  const double accuracy = w.at("voxel_accuracy").get<double>();
  EXPECT_GE(accuracy, 0.0);
  EXPECT_LE(accuracy, 1.0);
  EXPECT_EQ(w.at("load_skipped").get<int>(), 0);
  EXPECT_EQ(w.at("load_warnings").get<int>(), 0);
  EXPECT_EQ(w.at("frames").get<int>(), kFrames);
  const nlohmann::json& per_class = w.at("per_class_iou");
  ASSERT_EQ(per_class.size(), static_cast<std::size_t>(kNumClasses));
  EXPECT_TRUE(per_class.at("wall").is_number());  // every house shows walls
  EXPECT_TRUE(w.at("mean_iou").is_number());
  fs::remove_all(dir);
}

TEST(BenchWorlds, AWorldThatDoesNotLoadIsAnErrorNamingIt) {
  const fs::path dir = TempDir("bench_worlds_bad");
  const std::string bad = (dir / "broken.world").string();
  std::ofstream(bad) << "<sdf version='1.6'><world name='x'>";  // truncated XML
  nlohmann::json j;
  const Status s =
      RunBenchWorlds({{bad, "broken.world", ""}}, kFrames, LoadShippedModel(), &j);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find(bad), std::string::npos) << s.message();
  // As the bookstore it is reported instead.
  const Status r =
      RunBenchWorlds({{bad, "broken.world", "bookstore"}}, kFrames, LoadShippedModel(), &j);
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_TRUE(j.at("bookstore_voxel_accuracy").is_null());
  fs::remove_all(dir);
}

TEST(BenchWorlds, SubsetCountsOnlyItsInstances) {
  DatasetExportConfig dataset;
  dataset.frames = kFrames;
  BenchScene bs;
  ASSERT_TRUE(MakeHouseBenchScene(dataset, 3002, &bs).ok());
  const auto model = LoadShippedModel();
  std::unordered_set<InstanceId> all;
  for (const sim::SceneObject& o : bs.scene.objects) all.insert(o.instance_id);
  ScanScore everything, none;
  ASSERT_TRUE(ScoreWholeScan(bs, model, all, &everything).ok());
  ASSERT_TRUE(ScoreWholeScan(bs, model, {}, &none).ok());
  EXPECT_EQ(none.subset_confusion.total(), 0u);
  EXPECT_GT(everything.subset_confusion.total(), 0u);
  EXPECT_LE(everything.subset_confusion.total(), everything.confusion.total());
  // The same scan scores the same with or without a subset.
  EXPECT_EQ(everything.confusion.total(), none.confusion.total());
  EXPECT_EQ(everything.confusion.accuracy(), none.confusion.accuracy());
  // The walls alone: fewer voxels, and only wall truth.
  std::unordered_set<InstanceId> walls;
  for (const sim::SceneObject& o : bs.scene.objects) {
    if (std::string(ClassName(o.class_id)) == "wall") walls.insert(o.instance_id);
  }
  ASSERT_FALSE(walls.empty());
  ScanScore wall_score;
  ASSERT_TRUE(ScoreWholeScan(bs, model, walls, &wall_score).ok());
  EXPECT_GT(wall_score.subset_confusion.total(), 0u);
  EXPECT_LT(wall_score.subset_confusion.total(), everything.subset_confusion.total());
  for (ClassId c = 0; c < kNumClasses; ++c) {
    if (std::string(ClassName(c)) != "wall") {
      EXPECT_EQ(wall_score.subset_confusion.truthCount(c), 0u) << ClassName(c);
    }
  }
}

TEST(BenchWorlds, MeshInstancesAreTheObjectsWithMeshParts) {
  sim::Scene scene;
  scene.objects.resize(3);
  for (int i = 0; i < 3; ++i) {
    scene.objects[i].instance_id = static_cast<InstanceId>(i + 1);
    scene.objects[i].parts.resize(2);
  }
  scene.objects[1].parts[1].shape = sim::ShapeType::kMesh;
  EXPECT_EQ(MeshInstances(scene), (std::unordered_set<InstanceId>{2}));
}

TEST(BenchWorlds, HeldoutSplitWritesItsKeys) {
  HeldoutSplit split;  // the generator's own furniture: no library objects
  split.models = {"tv"};
  nlohmann::json j;
  const Status s = RunHeldoutModels(split, {3003}, kFrames, LoadShippedModel(), &j);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_TRUE(j.at("heldout_models_voxel_accuracy").is_number());
  EXPECT_TRUE(j.at("heldout_models_mean_iou").is_number());
  EXPECT_EQ(j.at("heldout_models_per_class_iou").size(), static_cast<std::size_t>(kNumClasses));
  EXPECT_EQ(j.at("heldout_models_object_voxels").get<std::size_t>(), 0u);
  EXPECT_TRUE(j.at("heldout_models_object_voxel_accuracy").is_null());
  EXPECT_EQ(j.at("heldout_models").at("scenes").size(), 1u);
  nlohmann::json skipped;
  SkipHeldoutModels("no --model-library", &skipped);
  EXPECT_TRUE(skipped.at("heldout_models_voxel_accuracy").is_null());
  EXPECT_EQ(skipped.at("heldout_models_skipped"), "no --model-library");
}

}  // namespace
}  // namespace asu::semantic
