// Command line of asu_semantic_bench.
#include "asu_eval/bench_options.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace asu::semantic {
namespace {

Status Parse(std::vector<const char*> args, BenchOptions* o) {
  args.insert(args.begin(), "asu_semantic_bench");
  return ParseBenchOptions(static_cast<int>(args.size()), args.data(), o);
}

TEST(BenchOptions, SeedLists) {
  std::vector<std::uint32_t> seeds;
  ASSERT_TRUE(ParseSeedList("3000-3002,7", &seeds));
  EXPECT_EQ(seeds, (std::vector<std::uint32_t>{3000, 3001, 3002, 7}));
  ASSERT_TRUE(ParseSeedList("5", &seeds));
  EXPECT_EQ(seeds, std::vector<std::uint32_t>{5});
  for (const char* bad : {"", "3-1", "a", "1,", "1--2", "-3", "99999999999"}) {
    EXPECT_FALSE(ParseSeedList(bad, &seeds)) << bad;
  }
  EXPECT_EQ(seeds, std::vector<std::uint32_t>{5});  // untouched by failures
}

TEST(BenchOptions, ParsesAndNamesTheBadOption) {
  BenchOptions o;
  ASSERT_TRUE(Parse({"--seeds", "3000", "--frames", "300", "--update-every", "5", "--json",
                     "/tmp/x.json", "--bookstore", "none", "--window-pairs", "0"},
                    &o)
                  .ok());
  EXPECT_EQ(o.seeds, std::vector<std::uint32_t>{3000});
  EXPECT_EQ(o.frames, 300);
  EXPECT_EQ(o.update_every, 5);
  EXPECT_EQ(o.window_pairs, 0);
  EXPECT_EQ(o.json_path, "/tmp/x.json");
  EXPECT_EQ(o.bookstore_path, "none");
  Status s = Parse({"--frames", "0"}, &o);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("--frames"), std::string::npos) << s.message();
  s = Parse({"--update-every"}, &o);
  EXPECT_NE(s.message().find("--update-every: needs a value"), std::string::npos) << s.message();
  s = Parse({"--colour", "red"}, &o);
  EXPECT_NE(s.message().find("--colour"), std::string::npos) << s.message();
  s = Parse({"--seeds", "x"}, &o);
  EXPECT_NE(s.message().find("--seeds"), std::string::npos) << s.message();
}

std::string TempFile(const std::string& dir_name, const std::string& file_name) {
  const std::string dir =
      ::testing::TempDir() + "/" + dir_name + "_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + file_name;
  std::ofstream(path) << "x";
  return path;
}

TEST(BenchOptions, SensorDefaultsToTheGaussianNoiseAndTakesKinectV1) {
  BenchOptions o;
  ASSERT_TRUE(Parse({}, &o).ok());
  EXPECT_EQ(o.sensor.model, sim::DepthNoiseModel::kGaussian);
  ASSERT_TRUE(Parse({"--sensor", "kinect_v1"}, &o).ok());
  EXPECT_EQ(o.sensor.model, sim::DepthNoiseModel::kKinectV1);
  const Status bad = Parse({"--sensor", "kinect2"}, &o);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("--sensor"), std::string::npos) << bad.message();
}

TEST(BenchOptions, WorldsRepeatAndMissingFilesAreNamed) {
  const std::string a = TempFile("worlds_a", "shop.world");
  const std::string b = TempFile("worlds_b", "flat.yaml");
  const std::string a_again = TempFile("worlds_b", "shop.world");  // same name, other file
  BenchOptions o;
  ASSERT_TRUE(Parse({"--world", a.c_str(), "--world-frames", "40", "--world", b.c_str()}, &o).ok());
  ASSERT_EQ(o.worlds.size(), 2u);
  EXPECT_EQ(o.worlds[0].path, a);
  EXPECT_EQ(o.worlds[0].key, "shop.world");
  EXPECT_EQ(o.worlds[1].key, "flat.yaml");
  EXPECT_TRUE(o.worlds[1].alias.empty());
  EXPECT_EQ(o.world_frames, 40);
  BenchOptions old;
  ASSERT_TRUE(Parse({"--bookstore-frames", "30"}, &old).ok());
  EXPECT_EQ(old.world_frames, 30);

  BenchOptions m;
  Status s = Parse({"--world", a.c_str(), "--world", "/nonexistent/mall.world"}, &m);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("--world /nonexistent/mall.world"), std::string::npos) << s.message();
  const std::string model = TempFile("worlds_a", "net.onnx");
  s = Parse({"--world", model.c_str()}, &m);
  EXPECT_NE(s.message().find(model), std::string::npos) << s.message();
  BenchOptions twice;
  s = Parse({"--world", a.c_str(), "--world", a_again.c_str()}, &twice);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find(a_again), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("shop.world"), std::string::npos) << s.message();
}

TEST(BenchOptions, TheBookstoreComesFirstAndOnce) {
  const std::string store = TempFile("worlds_store", "bookstore.world");
  const std::string other = TempFile("worlds_store", "flat.yaml");
  BenchOptions o;
  o.bookstore_path = store;
  ASSERT_TRUE(Parse({"--world", other.c_str(), "--world", store.c_str()}, &o).ok());
  std::vector<BenchWorld> worlds;
  ASSERT_TRUE(BenchWorlds(o, &worlds).ok());
  ASSERT_EQ(worlds.size(), 2u);  // the bookstore given again as --world is the same entry
  EXPECT_EQ(worlds[0].key, "bookstore.world");
  EXPECT_EQ(worlds[0].alias, "bookstore");
  EXPECT_EQ(worlds[1].key, "flat.yaml");
  // A missing default bookstore is still listed (the run reports it skipped); none drops it.
  o.worlds.pop_back();
  o.bookstore_path = "/nonexistent/bookstore.world";
  ASSERT_TRUE(BenchWorlds(o, &worlds).ok());
  ASSERT_EQ(worlds.size(), 2u);
  EXPECT_EQ(worlds[0].path, "/nonexistent/bookstore.world");
  EXPECT_EQ(worlds[0].alias, "bookstore");
  o.bookstore_path = "/elsewhere/flat.yaml";  // another file of the same name as a --world
  EXPECT_FALSE(BenchWorlds(o, &worlds).ok());
  o.bookstore_path = "none";
  ASSERT_TRUE(BenchWorlds(o, &worlds).ok());
  EXPECT_EQ(worlds.size(), 1u);
  EXPECT_EQ(worlds[0].key, "flat.yaml");
}

TEST(BenchOptions, HeldoutModelsNeedTheLibrary) {
  const std::string library = ::testing::TempDir() + "/library_" + std::to_string(::getpid());
  std::filesystem::create_directories(library);
  BenchOptions o;
  ASSERT_TRUE(Parse({"--model-library", library.c_str(), "--heldout-models", "sofa,tv"}, &o).ok());
  EXPECT_EQ(o.model_library_dir, library);
  EXPECT_EQ(o.heldout_models, (std::vector<std::string>{"sofa", "tv"}));
  BenchOptions p;
  Status s = Parse({"--heldout-models", "sofa"}, &p);
  EXPECT_NE(s.message().find("--model-library"), std::string::npos) << s.message();
  BenchOptions q;
  s = Parse({"--model-library", library.c_str()}, &q);
  EXPECT_NE(s.message().find("--heldout-models"), std::string::npos) << s.message();
  s = Parse({"--model-library", "/nonexistent/models", "--heldout-models", "tv"}, &p);
  EXPECT_NE(s.message().find("/nonexistent/models"), std::string::npos) << s.message();
  s = Parse({"--model-library", library.c_str(), "--heldout-models", "sofa,,tv"}, &p);
  EXPECT_NE(s.message().find("--heldout-models"), std::string::npos) << s.message();
}

TEST(BenchOptions, TestSeedsOfTheShippedSplits) {
  std::vector<std::uint32_t> seeds;
  const std::string shipped = std::string(ASU_SEMANTIC_MODEL_DIR) + "/../training/splits.json";
  ASSERT_TRUE(ReadTestSeeds(shipped, &seeds).ok());
  ASSERT_FALSE(seeds.empty());
  EXPECT_GE(seeds.front(), 3000u);  // disjoint from training (1000s) and validation (2000s)
  const std::string bad = ::testing::TempDir() + "/splits_" + std::to_string(::getpid()) + ".json";
  std::ofstream(bad) << "{\"test\": {\"seeds\": 3000}}";
  const Status s = ReadTestSeeds(bad, &seeds);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find(bad), std::string::npos) << s.message();
  EXPECT_FALSE(ReadTestSeeds("/nonexistent/splits.json", &seeds).ok());
}

}  // namespace
}  // namespace asu::semantic
