// The incremental semantic map against a full recompute, batch sizes, NaN blocks, on scans of
// generated houses (hence in asu_eval: the simulator renders them).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "asu_sim/survey_trajectory.h"
#include "asu_fusion/tsdf_integrator.h"
#include "asu_semantic/semantic_input.h"
#include "asu_semantic/semantic_map.h"
#include "asu_sim/house_generator.h"
#include "asu_sim/renderer.h"
#include "shipped_model.h"

namespace asu::semantic {
namespace {


// Batches of 16: the maps below split their blocks into several forward calls.
std::shared_ptr<SemanticModel> LoadShipped(int batch = 16) {
  return test::LoadShippedModel(batch);
}

// A small generated house scanned along a short survey; frames are integrated on demand.
struct Scan {
  sim::Scene scene;
  std::vector<sim::SurveyPose> poses;
  std::unique_ptr<sim::Renderer> renderer;
  fusion::TsdfVolume volume{fusion::TsdfConfig()};
  fusion::TsdfIntegrator integrator;
  sim::RenderedFrame frame;

  // Houses whose start pose has no room for the survey's clearance are skipped (next seed).
  explicit Scan(std::uint32_t seed, int frames) {
    for (std::uint32_t attempt = 0; attempt < 20; ++attempt, ++seed) {
      sim::HouseConfig house;
      house.target_floor_area_m2 = 70.0;
      if (!sim::GenerateHouse(house, seed, &scene).ok()) continue;
      sim::SurveyConfig survey;
      survey.num_frames = frames;
      survey.seed = seed;
      poses.clear();
      if (sim::MakeSurveyTrajectory(scene, sim::RobotConfig(), survey, &poses).ok() &&
          static_cast<int>(poses.size()) >= frames)
        break;
    }
    if (static_cast<int>(poses.size()) < frames) {
      ADD_FAILURE() << "no surveyable house near seed " << seed;
      std::abort();
    }
    sim::RenderConfig render;
    render.noise.seed = seed;
    renderer = std::make_unique<sim::Renderer>(scene, render);
  }
  std::vector<BlockIndex> integrate(int i) {
    renderer->render(poses[i].T_map_optical, &frame);
    const DepthImageView depth{frame.width_px, frame.height_px, frame.depth_m.data()};
    const fusion::ColorImageView color{frame.width_px, frame.height_px, frame.rgb.data()};
    fusion::IntegrationResult result;
    EXPECT_TRUE(integrator
                    .integrate(depth, &color, renderer->config().camera, poses[i].T_map_optical,
                               &volume, &result)
                    .ok());
    return result.changed_blocks;
  }
};

// Largest difference of the current distributions; the block sets must be identical.
double MaxDiff(const SemanticMap& a, const SemanticMap& b) {
  EXPECT_EQ(a.blockIndices(), b.blockIndices());
  double diff = 0.0;
  for (const auto& kv : a.blocks()) {
    const SemanticBlock* other = b.findBlock(kv.first);
    if (!other) return INFINITY;
    EXPECT_EQ(kv.second.voxels, other->voxels);
    if (kv.second.prob.size() != other->prob.size()) return INFINITY;
    for (std::size_t i = 0; i < kv.second.prob.size(); ++i)
      diff = std::max(diff, static_cast<double>(std::fabs(kv.second.prob[i] - other->prob[i])));
  }
  return diff;
}

// Loading and refusing model files: asu_semantic's semantic_model_test.cpp (no simulator).

TEST(SemanticModel, BatchSizeDoesNotChangeTheOutput) {
  Scan scan(11, 6);
  for (int i = 0; i < 6; ++i) scan.integrate(i);
  std::vector<BlockIndex> blocks = scan.volume.blockIndices();
  blocks.resize(std::min<std::size_t>(blocks.size(), 40));
  std::vector<float> cubes(blocks.size() * kInputFloats);
  for (std::size_t i = 0; i < blocks.size(); ++i)
    EncodeBlockInput(scan.volume, blocks[i], cubes.data() + i * kInputFloats);
  std::vector<float> a, b;
  ASSERT_TRUE(LoadShipped(40)->infer(cubes.data(), static_cast<int>(blocks.size()), &a).ok());
  ASSERT_TRUE(LoadShipped(7)->infer(cubes.data(), static_cast<int>(blocks.size()), &b).ok());
  ASSERT_EQ(a.size(), b.size());
  double diff = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) diff = std::max(diff, double(std::fabs(a[i] - b[i])));
  EXPECT_LE(diff, 1e-4);
}

TEST(SemanticMap, IncrementalEqualsFullOnRandomUpdateSequences) {
  auto model = LoadShipped();
  for (std::uint32_t seed : {3u, 8u}) {
    Scan scan(seed, 24);
    SemanticMap incremental(model, SemanticMapConfig());
    std::mt19937 rng(seed);
    std::vector<int> order(24);
    for (int i = 0; i < 24; ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    std::size_t reused = 0;
    for (int step = 0; step < 4; ++step) {
      // A random batch of frames (1 to 4), then sometimes a random edit of voxels.
      std::vector<BlockIndex> changed;
      const int n = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < n; ++k) {
        std::vector<BlockIndex> c = scan.integrate(order[(step * 4 + k) % 24]);
        changed.insert(changed.end(), c.begin(), c.end());
      }
      if (step % 2 == 1) {
        std::vector<BlockIndex> all = scan.volume.blockIndices();
        for (int k = 0; k < 5; ++k) {
          const BlockIndex b = all[rng() % all.size()];
          fusion::TsdfBlock* block = scan.volume.findBlock(b);
          const int v = static_cast<int>(rng() % 512);
          block->tsdf_m[v] = 0.0f;
          block->weight[v] = 3.0f;
          changed.push_back(b);
        }
      }
      incremental.markChanged(changed);
      SemanticUpdateStats stats;
      ASSERT_TRUE(incremental.update(scan.volume, &stats).ok());
      reused += stats.blocks_reused;
      SemanticMap full(model, SemanticMapConfig());
      full.markAll(scan.volume);
      ASSERT_TRUE(full.update(scan.volume, nullptr).ok());
      EXPECT_LE(MaxDiff(incremental, full), 1e-5) << "seed " << seed << " step " << step;
      EXPECT_EQ(incremental.numSurfaceVoxels(), full.numSurfaceVoxels());
      EXPECT_NEAR(incremental.totalEntropyNats(), full.totalEntropyNats(),
                  1e-6 * (1.0 + full.totalEntropyNats()));
    }
    EXPECT_GT(reused, 0u) << "the updates never reused a block: the test shows nothing";
  }
}

TEST(SemanticMap, KeepsThePreviousDistribution) {
  auto model = LoadShipped();
  Scan scan(5, 4);
  SemanticMap map(model, SemanticMapConfig());
  map.markChanged(scan.integrate(0));
  ASSERT_TRUE(map.update(scan.volume, nullptr).ok());
  const std::vector<BlockIndex> first = map.blockIndices();
  ASSERT_FALSE(first.empty());
  for (const auto& kv : map.blocks())
    for (std::uint8_t h : kv.second.has_prev) EXPECT_EQ(h, 0);
  std::map<BlockIndex, SemanticBlock, fusion::BlockIndexLess> before;
  for (const auto& kv : map.blocks()) before[kv.first] = kv.second;
  map.markChanged(scan.integrate(1));
  ASSERT_TRUE(map.update(scan.volume, nullptr).ok());
  int with_prev = 0;
  for (const auto& kv : map.blocks()) {
    auto it = before.find(kv.first);
    for (std::size_t i = 0; i < kv.second.voxels.size(); ++i) {
      if (!kv.second.has_prev[i]) continue;
      ++with_prev;
      ASSERT_NE(it, before.end());
      const auto& old = it->second;
      auto pos = std::find(old.voxels.begin(), old.voxels.end(), kv.second.voxels[i]);
      ASSERT_NE(pos, old.voxels.end());
      const std::size_t j = pos - old.voxels.begin();
      for (int k = 0; k < kNumClasses; ++k)
        EXPECT_EQ(kv.second.prevProbOf(i)[k], old.probOf(j)[k]);
    }
  }
  EXPECT_GT(with_prev, 0);
}

TEST(SemanticMap, SkipsAndCountsBlocksWithNaN) {
  auto model = LoadShipped();
  Scan scan(5, 3);
  SemanticMap map(model, SemanticMapConfig());
  std::vector<BlockIndex> changed = scan.integrate(0);
  map.markChanged(changed);
  ASSERT_TRUE(map.update(scan.volume, nullptr).ok());
  const std::size_t blocks = map.blocks().size();
  ASSERT_GT(blocks, 0u);
  // Poison one labelled block: it is skipped and keeps its labels.
  const BlockIndex victim = map.blockIndices().front();
  const SemanticBlock kept = *map.findBlock(victim);
  scan.volume.findBlock(victim)->tsdf_m[7] = NAN;
  map.markChanged({victim});
  SemanticUpdateStats stats;
  ASSERT_TRUE(map.update(scan.volume, &stats).ok());
  EXPECT_EQ(stats.nan_blocks_skipped, 1u);
  EXPECT_GT(stats.nonfinite_voxels, 0u);  // its neighbours read it as unobserved
  ASSERT_NE(map.findBlock(victim), nullptr);
  EXPECT_EQ(map.findBlock(victim)->prob, kept.prob);
  EXPECT_EQ(map.blocks().size(), blocks);
}

TEST(SemanticMap, RemovesBlocksThatLoseTheirSurface) {
  auto model = LoadShipped();
  Scan scan(5, 2);
  SemanticMap map(model, SemanticMapConfig());
  map.markChanged(scan.integrate(0));
  ASSERT_TRUE(map.update(scan.volume, nullptr).ok());
  const BlockIndex gone = map.blockIndices().back();
  ASSERT_TRUE(scan.volume.removeBlock(gone));
  map.markChanged({gone});
  SemanticUpdateStats stats;
  std::vector<BlockIndex> updated;
  ASSERT_TRUE(map.update(scan.volume, &stats, &updated).ok());
  EXPECT_EQ(map.findBlock(gone), nullptr);
  EXPECT_GE(stats.blocks_removed, 1u);
  EXPECT_NE(std::find(updated.begin(), updated.end(), gone), updated.end());
}

TEST(SemanticMap, LimitsTheWorkPerUpdate) {
  auto model = LoadShipped();
  Scan scan(5, 2);
  SemanticMapConfig config;
  config.max_blocks_per_update = 5;
  SemanticMap map(model, config);
  map.markChanged(scan.integrate(0));
  SemanticUpdateStats stats;
  ASSERT_TRUE(map.update(scan.volume, &stats).ok());
  EXPECT_EQ(stats.blocks_recomputed, 5u);
  EXPECT_GT(stats.blocks_pending, 0u);
  while (map.numDirty() > 0) ASSERT_TRUE(map.update(scan.volume, &stats).ok());
  SemanticMap full(model, SemanticMapConfig());
  full.markAll(scan.volume);
  ASSERT_TRUE(full.update(scan.volume, nullptr).ok());
  EXPECT_LE(MaxDiff(map, full), 1e-5);
}

}  // namespace
}  // namespace asu::semantic
