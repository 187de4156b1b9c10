// The committed fixture (test/fixtures/synthetic_run.lcmlog) is exactly the synthetic run, and its
// analysis gives the figures worked out by hand in test/fixtures/README.md.
#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>

#include <cmath>

#include "asu_telemetry/log_reader.h"
#include "asu_telemetry/run_analysis.h"
#include "asu_telemetry/stats.h"
#include "asu_telemetry/synthetic_run.h"
#include "test_paths.h"

namespace asu::telemetry {
namespace {

const HealthFigures* FindHealth(const RunFigures& f, const std::string& name) {
  for (const HealthFigures& h : f.health) {
    if (h.name == name) return &h;
  }
  return nullptr;
}

const StageFigures* FindStage(const RunFigures& f, const std::string& name) {
  for (const StageFigures& s : f.stages) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

const ChannelFigures* FindChannel(const RunFigures& f, const std::string& name) {
  for (const ChannelFigures& c : f.channels) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

std::int64_t CountOf(const std::vector<NamedCount>& counts, const std::string& name) {
  for (const NamedCount& c : counts) {
    if (c.name == name) return c.count;
  }
  return -1;
}

class FixtureTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    log_ = new RunLog;
    const Status s = ReadLcmLog(test::FixturePath(), log_);
    ASSERT_TRUE(s.ok()) << s.message();
    figures_ = new RunFigures(AnalyzeRun(*log_));
  }
  static void TearDownTestSuite() {
    delete figures_;
    delete log_;
  }
  static RunLog* log_;
  static RunFigures* figures_;
};
RunLog* FixtureTest::log_ = nullptr;
RunFigures* FixtureTest::figures_ = nullptr;

TEST(SyntheticRun, CommittedFixtureIsTheSyntheticRun) {
  const auto dir = test::TempDir("fixture");
  const std::string fresh = (dir / "fresh.lcmlog").string();
  ASSERT_TRUE(WriteSyntheticRun(SyntheticRunConfig(), fresh).ok());
  const std::string committed = test::ReadFile(test::FixturePath());
  ASSERT_FALSE(committed.empty()) << "missing " << test::FixturePath();
  EXPECT_TRUE(committed == test::ReadFile(fresh))
      << "the fixture is out of date; regenerate it with: asu_synthetic_run --out "
      << test::FixturePath();
  EXPECT_LT(committed.size(), 200u * 1024u) << "the fixture should stay small";
  std::filesystem::remove_all(dir);
}

TEST(SyntheticRun, IsDeterministic) {
  const auto a = MakeSyntheticRun(SyntheticRunConfig());
  const auto b = MakeSyntheticRun(SyntheticRunConfig());
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].utime, b[i].utime);
    ASSERT_EQ(a[i].channel, b[i].channel);
    ASSERT_EQ(a[i].data, b[i].data);
  }
}

TEST_F(FixtureTest, MessageCountsPerChannel) {
  EXPECT_EQ(log_->events, 647u);
  EXPECT_EQ(log_->undecodable, 0u);
  EXPECT_EQ(log_->poses.size(), 192u);  // 201 ticks at 5 Hz minus 9 inside the 2 s hole
  EXPECT_EQ(log_->ground_truth.size(), 81u);
  EXPECT_EQ(log_->odoms.size(), 81u);
  EXPECT_EQ(log_->planner.size(), 41u);
  EXPECT_EQ(log_->health.size(), 63u);
  EXPECT_EQ(log_->nbvs.size(), 6u);
  EXPECT_EQ(log_->path_lengths.size(), 6u);
  EXPECT_EQ(log_->semantic.size(), 39u);
  EXPECT_EQ(log_->referee.size(), 41u);
  ASSERT_TRUE(log_->last_grid.has_value());
  EXPECT_EQ(log_->last_grid->value.cells.size(), 10000u);
}

TEST_F(FixtureTest, TimeAndDistance) {
  const RunFigures& f = *figures_;
  EXPECT_DOUBLE_EQ(f.log_duration_s, 40.0);
  EXPECT_DOUBLE_EQ(f.sim_start_s, 100.0);
  EXPECT_DOUBLE_EQ(f.sim_duration_s, 40.0);
  // A 2 m square driven once; the hole is on a straight side, so nothing is cut short.
  EXPECT_NEAR(f.distance_m, 8.0, 1e-9);
  EXPECT_NEAR(f.ground_truth_distance_m, 8.0, 1e-9);
  EXPECT_EQ(f.pose_jumps_skipped, 0);
}

TEST_F(FixtureTest, PlannerEndStateAndCounters) {
  const RunFigures& f = *figures_;
  ASSERT_TRUE(f.has_planner);
  EXPECT_EQ(f.final_state, "done");
  EXPECT_NE(f.final_reason.find("below the threshold"), std::string::npos);
  EXPECT_DOUBLE_EQ(f.final_known_volume_fraction, 0.9);
  EXPECT_DOUBLE_EQ(f.final_remaining_information_nats, 140.0);
  EXPECT_EQ(f.nbv_targets, 6);
  EXPECT_EQ(f.nbv_reached, 5);
  EXPECT_EQ(f.nbvs_logged, 6);
  EXPECT_NEAR(f.last_path_length_m, std::hypot(2.0, 2.0), 1e-9);
  EXPECT_EQ(f.collisions, 1);
}

TEST_F(FixtureTest, RefereeScoreAtTheEnd) {
  const RunFigures& f = *figures_;
  ASSERT_TRUE(f.has_referee);
  EXPECT_EQ(f.referee_samples, 41);
  EXPECT_DOUBLE_EQ(f.referee.stamp_s, 140.0);
  EXPECT_EQ(f.referee.gt_voxels, 4000);
  EXPECT_EQ(f.referee.observed_voxels, 3000);
  EXPECT_DOUBLE_EQ(f.referee.observed_fraction, 0.75);
  EXPECT_DOUBLE_EQ(f.referee.correct_fraction, 0.6);
  EXPECT_DOUBLE_EQ(f.referee.voxel_accuracy, 0.8);
  EXPECT_EQ(f.referee.objects_identified, 4);
  EXPECT_EQ(f.referee.objects_total, 5);
  EXPECT_NEAR(f.referee.distance_m, 8.0, 1e-9);
  EXPECT_EQ(f.referee.collisions, 1);
  // The planner's own figure stays what it is, apart from the referee's.
  EXPECT_DOUBLE_EQ(f.final_known_volume_fraction, 0.9);
}

TEST(SyntheticRun, WithoutRefereeHasNoScore) {
  const auto dir = test::TempDir("no_referee");
  const std::string path = (dir / "run.lcmlog").string();
  SyntheticRunConfig config;
  config.referee = false;
  ASSERT_TRUE(WriteSyntheticRun(config, path).ok());
  RunLog log;
  ASSERT_TRUE(ReadLcmLog(path, &log).ok());
  EXPECT_EQ(log.events, 606u);
  EXPECT_EQ(log.channels.count("ASU_REFEREE"), 0u);
  const RunFigures f = AnalyzeRun(log);
  EXPECT_FALSE(f.has_referee);
  EXPECT_EQ(f.referee_samples, 0);
  EXPECT_TRUE(f.has_planner);
  EXPECT_DOUBLE_EQ(f.final_known_volume_fraction, 0.9);
  EXPECT_DOUBLE_EQ(f.sim_duration_s, 40.0);
  std::filesystem::remove_all(dir);
}

TEST_F(FixtureTest, TimePerStage) {
  const StageFigures* vsf = FindStage(*figures_, "vsf");
  ASSERT_NE(vsf, nullptr);
  EXPECT_EQ(vsf->ms.count, 41u);
  EXPECT_DOUBLE_EQ(vsf->ms.median, 14.0);
  EXPECT_DOUBLE_EQ(vsf->ms.p95, 19.0);
  EXPECT_DOUBLE_EQ(vsf->ms.max, 19.0);
  const StageFigures* entropy = FindStage(*figures_, "entropy");
  ASSERT_NE(entropy, nullptr);
  EXPECT_DOUBLE_EQ(entropy->ms.median, 4.0);
  EXPECT_DOUBLE_EQ(entropy->ms.p95, 6.0);
  const StageFigures* astar = FindStage(*figures_, "astar");
  ASSERT_NE(astar, nullptr);
  EXPECT_DOUBLE_EQ(astar->ms.median, 5.5);
  EXPECT_DOUBLE_EQ(astar->ms.p95, 6.5);
  const StageFigures* fusion = FindStage(*figures_, "fusion integrate");
  ASSERT_NE(fusion, nullptr);
  EXPECT_DOUBLE_EQ(fusion->ms.median, 3.0);
  EXPECT_DOUBLE_EQ(fusion->ms.p95, 3.5);
  const StageFigures* occupancy = FindStage(*figures_, "occupancy insert");
  ASSERT_NE(occupancy, nullptr);
  EXPECT_DOUBLE_EQ(occupancy->ms.median, 13.0);
  EXPECT_DOUBLE_EQ(occupancy->ms.max, 14.0);
  // Planner stages first, in the order the planner reports them.
  ASSERT_GE(figures_->stages.size(), 4u);
  EXPECT_EQ(figures_->stages[0].name, "entropy");
  EXPECT_EQ(figures_->stages[3].name, "astar");
}

TEST_F(FixtureTest, ChannelRatesAndGaps) {
  const ChannelFigures* pose = FindChannel(*figures_, "ASU_POSE");
  ASSERT_NE(pose, nullptr);
  EXPECT_EQ(pose->type, "pose_t");
  EXPECT_EQ(pose->messages, 192u);
  EXPECT_NEAR(pose->rate_hz, 191.0 / 40.0, 1e-9);
  EXPECT_NEAR(pose->max_gap_s, 2.0, 1e-9);
  EXPECT_NEAR(pose->max_gap_at_s, 20.0, 1e-9);
  EXPECT_EQ(pose->gaps, 1);
  const ChannelFigures* health = FindChannel(*figures_, "ASU_HEALTH");
  ASSERT_NE(health, nullptr);
  EXPECT_EQ(health->gaps, 0) << "three statuses at one instant are no gap";
  const ChannelFigures* grid = FindChannel(*figures_, "ASU_GRID");
  ASSERT_NE(grid, nullptr);
  EXPECT_NEAR(grid->rate_hz, 0.1, 1e-9);
  EXPECT_EQ(figures_->channels.size(), 14u);
  const ChannelFigures* referee = FindChannel(*figures_, "ASU_REFEREE");
  ASSERT_NE(referee, nullptr);
  EXPECT_EQ(referee->type, "referee_score_t");
  EXPECT_NEAR(referee->rate_hz, 1.0, 1e-9);
}

TEST_F(FixtureTest, NodeHealthOverTheRun) {
  const HealthFigures* fusion = FindHealth(*figures_, "asu_fusion: integration");
  ASSERT_NE(fusion, nullptr);
  EXPECT_EQ(fusion->reports, 21u);
  EXPECT_EQ(fusion->worst, HealthLevel::kWarn);
  EXPECT_EQ(fusion->last, HealthLevel::kOk);
  EXPECT_EQ(fusion->warn_reports, 2u);
  EXPECT_EQ(CountOf(fusion->rejected, "bad_encoding"), 1);
  EXPECT_EQ(CountOf(fusion->dropped, "no_transform"), 3);
  EXPECT_NEAR(fusion->max_gap_s, 2.0, 1e-9);
  const HealthFigures* sim = FindHealth(*figures_, "asu_sim: simulator");
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(CountOf(sim->rejected, "non_finite_cmd_vel"), 2);
  EXPECT_EQ(sim->warn_reports, 1u);
  const HealthFigures* occupancy = FindHealth(*figures_, "asu_occupancy: insertion");
  ASSERT_NE(occupancy, nullptr);
  EXPECT_EQ(occupancy->worst, HealthLevel::kOk);
  ASSERT_FALSE(occupancy->latencies_ms.empty());
}

TEST_F(FixtureTest, MapAtTheEnd) {
  const RunFigures& f = *figures_;
  EXPECT_EQ(f.fusion_blocks, 2000);
  EXPECT_EQ(f.fusion_frames, 1200);
  EXPECT_EQ(f.fusion_dropped, 4);
  EXPECT_EQ(f.occupied_voxels, 4000);
  EXPECT_EQ(f.free_voxels, 80000);
  EXPECT_EQ(f.frontier_voxels, 100);
  EXPECT_DOUBLE_EQ(f.occupancy_entropy_nats, 100.0);
  EXPECT_EQ(f.labelled_voxels, 3200);
  ASSERT_EQ(f.voxels_per_class.size(), 17u);
  EXPECT_EQ(f.voxels_per_class[1], 1280);
  EXPECT_DOUBLE_EQ(f.semantic_entropy_nats, 60.0);
  EXPECT_EQ(f.objects, 2);
}

TEST(Stats, QuantilesInterpolateLikeNumpy) {
  // numpy.percentile([1, 2, 3, 4], [50, 95]) == [2.5, 3.85]
  const Summary s = Summarize({4.0, 1.0, 3.0, 2.0, std::nan("")});
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_NEAR(s.p95, 3.85, 1e-12);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_EQ(Summarize({}).count, 0u);
}

TEST(LogReader, ForeignFilesAndUndecodableEventsAreReported) {
  const auto dir = test::TempDir("reader");
  const std::string text = (dir / "notes.txt").string();
  { std::ofstream(text) << "not an LCM log"; }
  RunLog log;
  Status s = ReadLcmLog(text, &log);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("not an LCM log"), std::string::npos) << s.message();
  EXPECT_FALSE(ReadLcmLog((dir / "missing.lcmlog").string(), &log).ok());
  // A log with one foreign event among ASU ones.
  const std::string mixed = (dir / "mixed.lcmlog").string();
  {
    lcm::LogFile f(mixed, "w");
    std::uint8_t junk[12] = {9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9};
    lcm::LogEvent e;
    e.timestamp = 1000;
    e.channel = "OTHER";
    e.datalen = sizeof(junk);
    e.data = junk;
    f.writeEvent(&e);
  }
  s = ReadLcmLog(mixed, &log);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(log.events, 1u);
  EXPECT_EQ(log.undecodable, 1u);
  EXPECT_EQ(log.channels.at("OTHER").type, "?");
  EXPECT_EQ(log.errors.size(), 1u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace asu::telemetry
