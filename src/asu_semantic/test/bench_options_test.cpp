// Command line of asu_semantic_bench.
#include "asu_semantic/eval/bench_options.h"

#include <gtest/gtest.h>
#include <unistd.h>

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
