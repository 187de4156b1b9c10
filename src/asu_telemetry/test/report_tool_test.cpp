// asu_report on the fixture: the expected figures in report.md and report.json, and PNGs that
// exist and are not empty; a bag adds its section; bad input gives a clear error and exit 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "asu_telemetry/synthetic_run.h"
#include "test_paths.h"

namespace asu::telemetry {
namespace {

namespace fs = std::filesystem;

void ExpectPng(const fs::path& path) {
  ASSERT_TRUE(fs::exists(path)) << path;
  const std::string bytes = test::ReadFile(path);
  EXPECT_GT(bytes.size(), 5000u) << path << " looks empty";
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << path;
}

std::string Report(const std::string& args) { return std::string(ASU_REPORT_EXE) + " " + args; }

TEST(ReportTool, FixtureGivesTheExpectedFiguresAndPlots) {
  const fs::path out = test::TempDir("report");
  const test::CommandResult r =
      test::RunCommand(Report(test::FixturePath() + " --out " + out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("8.00 m"), std::string::npos) << r.output;

  const std::string md = test::ReadFile(out / "report.md");
  EXPECT_NE(md.find("| distance travelled | 8.00 m"), std::string::npos) << md;
  EXPECT_NE(md.find("| simulated time | 40.0 s"), std::string::npos);
  EXPECT_NE(md.find("| planner end state | done: remaining information 140.0 nats"),
            std::string::npos);
  // The referee's score is the progress; the planner's figures are named for what they are.
  EXPECT_NE(md.find("| observed (referee) | 75.0 % of the 4000 observable ground-truth surface "
                    "voxels |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| labelled correctly (referee) | 60.0 % of them |"), std::string::npos);
  EXPECT_NE(md.find("| voxel accuracy (referee) | 80.0 % of the observed voxels |"),
            std::string::npos);
  EXPECT_NE(md.find("| objects identified (referee) | 4 of 5 |"), std::string::npos);
  EXPECT_NE(md.find("| distance, referee | 8.00 m |"), std::string::npos);
  EXPECT_NE(md.find("| known volume (planner) | 90.0 % of the planner's bounding box |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| remaining information (planner) | 140.0 nats |"), std::string::npos);
  EXPECT_EQ(md.find("coverage"), std::string::npos) << "no figure is called coverage";
  EXPECT_NE(md.find("## What the progress figures are"), std::string::npos);
  EXPECT_NE(md.find("The run's progress is the referee's (ASU_REFEREE, 41 scores"),
            std::string::npos);
  EXPECT_NE(md.find("*Known volume*"), std::string::npos);
  EXPECT_NE(md.find("*Remaining information*"), std::string::npos);
  EXPECT_NE(md.find("| ASU_REFEREE | referee_score_t | 41 | 1.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| next best views | 5 reached of 6 chosen"), std::string::npos);
  EXPECT_NE(md.find("| vsf | 41 | 14.00 | 19.00 | 19.00 |"), std::string::npos);
  EXPECT_NE(md.find("| ASU_POSE | pose_t | 192 | 4.78 | 2.00 | 20.0 | 1 |"), std::string::npos);
  EXPECT_NE(md.find("| asu_fusion: integration | 21 | 2.0 | WARN | 2 / 0 | no_transform 3 | "
                    "bad_encoding 1 |"),
            std::string::npos);
  EXPECT_NE(md.find("| wall | 1280 | 40.0 % |"), std::string::npos);
  for (const char* png :
       {"progress.png", "planner.png", "stage_times.png", "rates.png", "map.png"}) {
    ExpectPng(out / png);
    EXPECT_NE(md.find(std::string("](") + png + ")"), std::string::npos) << png;
  }
  EXPECT_EQ(md.find("Plots incomplete"), std::string::npos) << md;

  const nlohmann::json j = nlohmann::json::parse(test::ReadFile(out / "report.json"));
  EXPECT_NEAR(j["distance_m"].get<double>(), 8.0, 1e-9);
  EXPECT_EQ(j["planner"]["final_state"], "done");
  EXPECT_DOUBLE_EQ(j["stages"]["vsf"]["p95_ms"].get<double>(), 19.0);
  EXPECT_EQ(j["channels"]["ASU_POSE"]["messages"], 192);
  EXPECT_EQ(j["health"]["asu_sim: simulator"]["rejected"]["non_finite_cmd_vel"], 2);
  EXPECT_EQ(j["map"]["labelled_voxels_per_class"]["wall"], 1280);
  EXPECT_EQ(j["report_version"], 2);
  EXPECT_EQ(j["progress_source"], "referee");
  EXPECT_EQ(j["referee"]["present"], true);
  EXPECT_EQ(j["referee"]["samples"], 41);
  EXPECT_DOUBLE_EQ(j["referee"]["final"]["observed_fraction"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(j["referee"]["final"]["correct_fraction"].get<double>(), 0.6);
  EXPECT_DOUBLE_EQ(j["referee"]["final"]["voxel_accuracy"].get<double>(), 0.8);
  EXPECT_EQ(j["referee"]["final"]["objects_identified"], 4);
  EXPECT_EQ(j["referee"]["final"]["objects_total"], 5);
  EXPECT_NEAR(j["referee"]["final"]["distance_m"].get<double>(), 8.0, 1e-9);
  EXPECT_DOUBLE_EQ(j["planner"]["final_known_volume_fraction"].get<double>(), 0.9);
  EXPECT_DOUBLE_EQ(j["planner"]["final_remaining_information_nats"].get<double>(), 140.0);
  // The version 1 names stay, with the same values, for older readers.
  EXPECT_DOUBLE_EQ(j["planner"]["final_coverage_fraction"].get<double>(), 0.9);
  EXPECT_DOUBLE_EQ(j["planner"]["final_entropy_nats"].get<double>(), 140.0);

  // series.json hands the referee's curves to the plotter, against time and distance.
  const nlohmann::json series = nlohmann::json::parse(test::ReadFile(out / "series.json"));
  ASSERT_EQ(series["referee"]["t_s"].size(), 41u);
  EXPECT_EQ(series["referee"]["distance_m"].size(), 41u);
  EXPECT_DOUBLE_EQ(series["referee"]["observed_fraction"].back().get<double>(), 0.75);
  EXPECT_EQ(series["known_volume"]["fraction"].size(), 41u);
  if (!HasFailure()) fs::remove_all(out);
}

TEST(ReportTool, WithoutRefereeThePlannerFiguresAreNamedAndNoScoreIsClaimed) {
  const fs::path out = test::TempDir("report_no_referee");
  const std::string log = (out / "run.lcmlog").string();
  SyntheticRunConfig config;
  config.referee = false;
  ASSERT_TRUE(WriteSyntheticRun(config, log).ok());
  const test::CommandResult r = test::RunCommand(Report(log + " --out " + out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string md = test::ReadFile(out / "report.md");
  EXPECT_NE(md.find("| referee | no ASU_REFEREE messages in the log: no score against the ground "
                    "truth |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("No ASU_REFEREE in the log"), std::string::npos);
  EXPECT_EQ(md.find("(referee)"), std::string::npos) << md;
  EXPECT_NE(md.find("| known volume (planner) | 90.0 % of the planner's bounding box |"),
            std::string::npos);
  EXPECT_NE(md.find("| remaining information (planner) | 140.0 nats |"), std::string::npos);
  EXPECT_EQ(md.find("coverage"), std::string::npos);
  ExpectPng(out / "progress.png");
  EXPECT_FALSE(fs::exists(out / "planner.png")) << "progress.png holds the planner's figures";
  const nlohmann::json j = nlohmann::json::parse(test::ReadFile(out / "report.json"));
  EXPECT_EQ(j["progress_source"], "planner");
  EXPECT_EQ(j["referee"]["present"], false);
  EXPECT_EQ(j["referee"]["samples"], 0);
  EXPECT_FALSE(j["referee"].contains("final"));
  EXPECT_DOUBLE_EQ(j["planner"]["final_known_volume_fraction"].get<double>(), 0.9);
  const nlohmann::json series = nlohmann::json::parse(test::ReadFile(out / "series.json"));
  EXPECT_TRUE(series["referee"]["t_s"].empty());
  if (!HasFailure()) fs::remove_all(out);
}

TEST(ReportTool, RosbagAddsTopicRatesAndGaps) {
  const fs::path out = test::TempDir("report_bag");
  const std::string bag = (out / "run.bag").string();
  // A small bag: 21 odometry messages at 10 Hz with a 1 s hole, 3 grids.
  const std::string script =
      "import rosbag, rospy\n"
      "from nav_msgs.msg import Odometry, OccupancyGrid\n"
      "with rosbag.Bag('" +
      bag +
      "', 'w') as b:\n"
      "    for i in range(31):\n"
      "        if 10 < i < 20: continue\n"
      "        m = Odometry(); m.pose.pose.position.x = 0.1 * i; m.pose.pose.orientation.w = 1\n"
      "        b.write('/ground_truth/odom', m, rospy.Time(100 + 0.1 * i))\n"
      "    for i in range(3):\n"
      "        g = OccupancyGrid(); g.info.width = g.info.height = 4; g.info.resolution = 0.5\n"
      "        g.data = [0] * 15 + [100]\n"
      "        b.write('/obstacle_map', g, rospy.Time(100 + i))\n";
  { std::ofstream(out / "make_bag.py") << script; }
  const test::CommandResult made =
      test::RunCommand("/usr/bin/python3 " + (out / "make_bag.py").string());
  ASSERT_EQ(made.exit_code, 0) << made.output;
  const test::CommandResult r =
      test::RunCommand(Report(test::FixturePath() + " --bag " + bag + " --out " + out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string md = test::ReadFile(out / "report.md");
  EXPECT_NE(md.find("## ROS bag: " + bag), std::string::npos) << md;
  EXPECT_NE(md.find("| /ground_truth/odom | nav_msgs/Odometry | 22 | "), std::string::npos) << md;
  EXPECT_NE(md.find("| 22 | 7.00 | 1.00 | 1.0 |"), std::string::npos)
      << "21 intervals in 3 s, the 1 s hole at bag time 1.0 s\n"
      << md;
  EXPECT_NE(md.find("| /obstacle_map | nav_msgs/OccupancyGrid | 3 |"), std::string::npos);
  ExpectPng(out / "bag_rates.png");
  if (!HasFailure()) fs::remove_all(out);
}

TEST(ReportTool, BadInputIsExplained) {
  const fs::path out = test::TempDir("report_bad");
  test::CommandResult r = test::RunCommand(Report("/nonexistent.lcmlog --out " + out.string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("not an LCM log"), std::string::npos) << r.output;
  r = test::RunCommand(Report(test::FixturePath()));
  EXPECT_EQ(r.exit_code, 2) << "--out is required";
  EXPECT_NE(r.output.find("usage"), std::string::npos) << r.output;
  r = test::RunCommand(
      Report(test::FixturePath() + " --bag /nonexistent.bag --out " + out.string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
  // A plotter that is missing: the report is still written, exit 1, and it says why.
  r = test::RunCommand(
      Report(test::FixturePath() + " --plotter /nonexistent.py --out " + out.string()));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(test::ReadFile(out / "report.md").find("Plots incomplete: plotter /nonexistent.py"),
            std::string::npos);
  fs::remove_all(out);
}

}  // namespace
}  // namespace asu::telemetry
