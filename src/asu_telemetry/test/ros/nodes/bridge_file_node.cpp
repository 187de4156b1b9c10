// rostest node of bridge_file.test: the bridge mirrors every input to a file:// LCM log, rejects
// and counts malformed input without stopping, and its log decodes to what was published.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "asu_telemetry/log_reader.h"
#include "bridge_test_support.h"

namespace asu::telemetry::rostest {
namespace {

constexpr const char* kBridgeStatus = "asu_lcm_bridge: lcm bridge";

long Count(const DiagnosticsWatcher& w, const std::string& key) {
  const std::string v = w.value(kBridgeStatus, key);
  return v.empty() ? -1 : std::stol(v);
}

template <typename T>
const T* LastOf(const std::vector<Logged<T>>& v) {
  return v.empty() ? nullptr : &v.back().value;
}

TEST(BridgeFile, MirrorsEveryChannelAndSurvivesMalformedInput) {
  ros::NodeHandle nh;
  std::string log_path;
  ASSERT_TRUE(ros::NodeHandle("~").getParam("log", log_path));
  InputPublisher pub(nh);
  DiagnosticsWatcher watcher(nh);
  ASSERT_TRUE(WaitUntil([&] { return pub.connected(); }, 20.0)) << "the bridge did not subscribe";
  ASSERT_TRUE(WaitUntil([&] { return watcher.has(kBridgeStatus); }, 10.0));
  EXPECT_EQ(watcher.value(kBridgeStatus, "lcm"), "up");

  for (int i = 1; i <= 10; ++i) {
    pub.publishGood(i);
    ros::WallDuration(0.1).sleep();
  }
  pub.publishMalformed(20);
  ros::WallDuration(0.2).sleep();
  for (int i = 11; i <= 15; ++i) {
    pub.publishGood(i);
    ros::WallDuration(0.1).sleep();
  }
  // The bridge counted every kind of malformed input and is still reporting.
  const bool counted = WaitUntil(
      [&] {
        return Count(watcher, "rejected/non_finite_pose") >= 2 &&
               Count(watcher, "rejected/non_finite_nbv") >= 1 &&
               Count(watcher, "rejected/non_finite_path") >= 1 &&
               Count(watcher, "rejected/planner_stage_mismatch") >= 1 &&
               Count(watcher, "rejected/bad_diagnostic_status") >= 2 &&
               Count(watcher, "rejected/bad_grid") >= 1 &&
               Count(watcher, "rejected/bad_referee_score") >= 2 &&
               Count(watcher, "empty_diagnostic_arrays") >= 1;
      },
      10.0);
  for (const auto& kv : watcher.get(kBridgeStatus).values) {
    RecordProperty(kv.key, kv.value);
  }
  ASSERT_TRUE(counted) << "bridge status: " << watcher.get(kBridgeStatus).message;
  // The status covering the malformed burst warns; the next one (no new rejections in its
  // period, diagnostics every 1 s) is OK again.
  EXPECT_TRUE(WaitUntil(
      [&] { return watcher.get(kBridgeStatus).level == diagnostic_msgs::DiagnosticStatus::OK; },
      5.0))
      << "no new rejections in the last period: " << watcher.get(kBridgeStatus).message;

  ros::WallDuration(0.5).sleep();  // the last messages leave their rate-limit slots
  ASSERT_TRUE(ShutdownNode("/asu_lcm_bridge", 15.0)) << "the bridge did not stop";
  ASSERT_TRUE(WaitUntilFileClosed(log_path, 15.0)) << "the bridge did not close " << log_path;

  RunLog log;
  const Status s = ReadLcmLog(log_path, &log);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(log.undecodable, 0u);
  for (const char* channel :
       {"ASU_POSE", "ASU_ODOM", "ASU_GROUND_TRUTH", "ASU_PLANNER", "ASU_NBV", "ASU_PATH",
        "ASU_HEALTH", "ASU_FUSION", "ASU_OCCUPANCY", "ASU_SEMANTIC", "ASU_OBJECTS", "ASU_GRID",
        "ASU_COLLISION", "ASU_REFEREE"}) {
    EXPECT_EQ(log.channels.count(channel), 1u) << channel;
  }
  // No malformed value got through.
  for (const auto* poses : {&log.poses, &log.odoms, &log.ground_truth}) {
    for (const auto& p : *poses) {
      EXPECT_TRUE(std::isfinite(p.value.x_m) && std::isfinite(p.value.y_m)) << p.value.frame_id;
    }
  }
  for (const auto& n : log.nbvs) EXPECT_TRUE(std::isfinite(n.value.y_m));
  // The newest message of every source is in the log (rate limits keep the latest).
  const RobotPose* pose = LastOf(log.poses);
  ASSERT_NE(pose, nullptr);
  EXPECT_NEAR(pose->x_m, 1.5, 1e-9);
  EXPECT_NEAR(pose->y_m, 2.0, 1e-9);
  EXPECT_NEAR(pose->yaw_rad, 0.5, 1e-9);
  EXPECT_NEAR(pose->pan_rad, -0.25, 1e-9);
  EXPECT_EQ(pose->frame_id, "map");
  ASSERT_NE(LastOf(log.odoms), nullptr);
  EXPECT_NEAR(LastOf(log.odoms)->x_m, 1.5, 1e-9);
  EXPECT_EQ(LastOf(log.odoms)->frame_id, "odom");
  EXPECT_NEAR(LastOf(log.odoms)->pan_rad, -0.25, 1e-9);
  EXPECT_NEAR(LastOf(log.ground_truth)->linear_mps, 0.2, 1e-9);
  const PlannerStatus* planner = LastOf(log.planner);
  ASSERT_NE(planner, nullptr);
  EXPECT_DOUBLE_EQ(planner->total_entropy_nats, 985.0);
  ASSERT_EQ(planner->stages.size(), 4u);
  EXPECT_EQ(planner->stages[3].name, "astar");
  ASSERT_TRUE(log.last_path.has_value());
  EXPECT_EQ(log.last_path->value.total_poses, 501);
  EXPECT_NEAR(log.last_path->value.length_m, 5.0, 1e-9);
  EXPECT_EQ(log.last_path->value.poses.size(), 51u);
  ASSERT_TRUE(log.last_grid.has_value());
  EXPECT_EQ(log.last_grid->value.width, 100);
  EXPECT_EQ(log.last_grid->value.cells[0], 100);
  EXPECT_EQ(log.last_grid->value.cells[100], 0);
  ASSERT_TRUE(log.last_objects.has_value());
  EXPECT_EQ(log.last_objects->value.objects.at(0).class_name, "table");
  ASSERT_FALSE(log.collisions.empty());
  EXPECT_EQ(log.collisions.back().value.total_collisions, 15);
  EXPECT_EQ(LastOf(log.fusion)->frames_integrated, 150);
  ASSERT_EQ(LastOf(log.semantic)->voxels_per_class.size(), 17u);
  const RefereeScore* score = LastOf(log.referee);
  ASSERT_NE(score, nullptr);
  EXPECT_EQ(score->observed_voxels, 150);
  EXPECT_DOUBLE_EQ(score->observed_fraction, 0.15);
  EXPECT_EQ(score->objects_identified, 3);
  EXPECT_NEAR(score->distance_m, 1.5, 1e-9);
  for (const auto& r : log.referee) {
    EXPECT_TRUE(std::isfinite(r.value.voxel_accuracy) && r.value.observed_voxels <= 1000)
        << "a malformed score got through";
  }

  // Health: the fake node's status in the key convention, and the bridge's own status.
  const NodeHealth* fake = nullptr;
  const NodeHealth* bridge = nullptr;
  for (const auto& h : log.health) {
    if (h.value.name == "fake_node: input") fake = &h.value;
    if (h.value.name == kBridgeStatus) bridge = &h.value;
  }
  ASSERT_NE(fake, nullptr);
  ASSERT_EQ(fake->rates_hz.size(), 1u);
  EXPECT_DOUBLE_EQ(fake->rates_hz[0].value, 30.0);
  ASSERT_EQ(fake->dropped.size(), 1u);
  EXPECT_EQ(fake->dropped[0].count, 15);
  ASSERT_EQ(fake->values.size(), 1u);
  EXPECT_EQ(fake->values[0].first, "blocks");
  ASSERT_NE(bridge, nullptr) << "the bridge mirrors its own /diagnostics";
  for (const auto& h : log.health) {
    EXPECT_NE(h.value.name, "weird") << "a status with an unknown level is not mirrored";
  }
  if (!HasFailure()) std::remove(log_path.c_str());
}

}  // namespace
}  // namespace asu::telemetry::rostest

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "bridge_file_test");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
