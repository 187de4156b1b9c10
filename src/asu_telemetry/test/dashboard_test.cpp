// The monitor's state and screen, fed with the fixture's messages; the asu_monitor program reads
// the fixture through LCM's file:// provider (no network) and prints one snapshot with --once.
#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>

#include "asu_telemetry/dashboard.h"
#include "asu_telemetry/message_codec.h"
#include "test_paths.h"
#include "test_records.h"

namespace asu::telemetry {
namespace {

// The fixture's messages, received at their log times (s).
TelemetryState StateFromFixture(double* end_s) {
  TelemetryState state;
  lcm::LogFile f(test::FixturePath(), "r");
  std::int64_t start = -1;
  while (const lcm::LogEvent* e = f.readNextEvent()) {
    if (start < 0) start = e->timestamp;
    *end_s = static_cast<double>(e->timestamp - start) / 1e6;
    EXPECT_TRUE(state.ingest(e->channel, e->data, e->datalen, *end_s).ok());
  }
  return state;
}

TEST(TelemetryState, KeepsTheLatestOfEachKindAndChannelRates) {
  double end_s = 0.0;
  const TelemetryState s = StateFromFixture(&end_s);
  EXPECT_EQ(s.messages, 647u);
  ASSERT_TRUE(s.pose && s.odom && s.ground_truth && s.planner && s.grid && s.collision &&
              s.referee);
  EXPECT_DOUBLE_EQ(s.referee->value.observed_fraction, 0.75);
  EXPECT_EQ(s.planner->value.state, "done");
  EXPECT_EQ(s.health.size(), 3u);
  EXPECT_NEAR(s.channels.at("ASU_POSE").rateHz(end_s), 5.0, 0.21);
  EXPECT_NEAR(s.channels.at("ASU_PLANNER").rateHz(end_s), 1.0, 0.21);
  EXPECT_DOUBLE_EQ(s.channels.at("ASU_POSE").rateHz(end_s + 60.0), 0.0) << "a silent channel";
}

TEST(TelemetryState, UndecodableMessagesAreCountedNotKept) {
  TelemetryState s;
  const std::uint8_t junk[10] = {0};
  EXPECT_FALSE(s.ingest("ASU_POSE", junk, sizeof(junk), 1.0).ok());
  EXPECT_EQ(s.undecodable, 1u);
  EXPECT_FALSE(s.pose.has_value());
  const std::string text = RenderDashboard(s, 1.0, DashboardOptions());
  EXPECT_NE(text.find("1 undecodable"), std::string::npos) << text;
}

TEST(Dashboard, SemanticLineShowsTheChangeGate) {
  TelemetryState s;
  const SemanticStats stats = test::Semantic();  // 25 changes gated by the last update, 700 in all
  s.semantic = Latest<SemanticStats>{stats, 1.0};
  const std::string text = RenderDashboard(s, 1.5, DashboardOptions());
  EXPECT_NE(text.find("1000 labelled voxels"), std::string::npos) << text;
  EXPECT_NE(text.find("700 changes gated"), std::string::npos) << "the run's total, not the last "
                                                                  "update's 25\n"
                                                               << text;
}

TEST(Dashboard, ShowsPosePlannerMapAndHealth) {
  double end_s = 0.0;
  const TelemetryState s = StateFromFixture(&end_s);
  DashboardOptions o;
  o.url = "file://fixture";
  o.width = 0;
  const std::string text = RenderDashboard(s, end_s + 0.5, o);
  EXPECT_NE(text.find("ASU monitor  file://fixture  647 messages on 14 channels"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("x    1.00 m  y    1.00 m"), std::string::npos) << text;
  EXPECT_NE(text.find("done"), std::string::npos);
  EXPECT_NE(text.find("remaining information 140.0 nats  known volume 90.0 %  NBV 5 reached / 6 "
                      "chosen"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("coverage"), std::string::npos) << "the planner's figure is known volume";
  EXPECT_NE(text.find("referee   observed 75.0 %  labelled right 60.0 %  (accuracy 80.0 % of the "
                      "observed)  objects 4 / 5  distance 8.00 m"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("vsf 10.0 ms"), std::string::npos) << text;
  EXPECT_NE(text.find("2000 / 100000 blocks"), std::string::npos) << text;
  EXPECT_NE(text.find("top: wall 40% floor 30%"), std::string::npos) << text;
  EXPECT_NE(text.find("collisions 1 (last: bookshelf_4"), std::string::npos) << text;
  EXPECT_NE(text.find("asu_fusion: integration"), std::string::npos);
  EXPECT_NE(text.find("frames 30.0 integrated 29.5"), std::string::npos) << text;
  EXPECT_EQ(text.find('\x1b'), std::string::npos) << "no ANSI without colour";
  EXPECT_EQ(text.find("STALE"), std::string::npos);
}

TEST(Dashboard, MarksStaleDataColoursAndCutsLines) {
  double end_s = 0.0;
  const TelemetryState s = StateFromFixture(&end_s);
  DashboardOptions o;
  o.color = true;
  o.width = 50;
  const std::string text = RenderDashboard(s, end_s + 30.0, o);
  EXPECT_NE(text.find("STALE"), std::string::npos) << text;
  EXPECT_NE(text.find("\x1b[33m"), std::string::npos);
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    int visible = 0;
    for (size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '\x1b') {
        i = line.find('m', i);
        continue;
      }
      ++visible;
    }
    EXPECT_LE(visible, 50) << line;
  }
}

TEST(Dashboard, EmptyStateSaysWhatIsMissing) {
  const std::string text = RenderDashboard(TelemetryState(), 0.0, DashboardOptions());
  EXPECT_NE(text.find("no data (ASU_PLANNER: is the planner running?)"), std::string::npos) << text;
  EXPECT_NE(text.find("none received"), std::string::npos);
  EXPECT_EQ(text.find("referee"), std::string::npos) << "no referee line without a referee";
}

TEST(MonitorTool, OnceReadsTheFixtureThroughLcm) {
  const test::CommandResult r =
      test::RunCommand(std::string(ASU_MONITOR_EXE) + " --once --wait 2 --url 'file://" +
                       test::FixturePath() + "?speed=0'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("done"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("asu_occupancy: insertion"), std::string::npos) << r.output;
}

TEST(MonitorTool, NothingReceivedExitsOne) {
  const test::CommandResult r =
      test::RunCommand(std::string(ASU_MONITOR_EXE) + " --once --wait 0.3 --url memq://");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("no ASU_* messages on memq:// within 0.3 s"), std::string::npos)
      << r.output;
  EXPECT_EQ(test::RunCommand(std::string(ASU_MONITOR_EXE) + " --bogus").exit_code, 2);
}

}  // namespace
}  // namespace asu::telemetry
