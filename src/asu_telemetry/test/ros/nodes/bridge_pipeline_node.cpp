// rostest node of bridge_pipeline.test: asu_sim, asu_fusion and asu_occupancy report their health
// on /diagnostics in the ASU key convention, and the bridge mirrors it with the pose and the map.
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "asu_telemetry/log_reader.h"
#include "bridge_test_support.h"

namespace asu::telemetry::rostest {
namespace {

constexpr const char* kSim = "asu_sim: simulator";
constexpr const char* kFusion = "asu_fusion: integration";
constexpr const char* kOccupancy = "asu_occupancy: insertion";

double Number(const DiagnosticsWatcher& w, const std::string& name, const std::string& key) {
  const std::string v = w.value(name, key);
  return v.empty() ? -1.0 : std::stod(v);
}

TEST(BridgePipeline, NodesReportHealthAndTheBridgeMirrorsIt) {
  ros::NodeHandle nh;
  std::string log_path;
  ASSERT_TRUE(ros::NodeHandle("~").getParam("log", log_path));
  DiagnosticsWatcher watcher(nh);
  // Frames flow through fusion and occupancy: their input rates are up.
  const bool flowing = WaitUntil(
      [&] {
        return Number(watcher, kFusion, "rate_hz/frames") > 5.0 &&
               Number(watcher, kOccupancy, "rate_hz/frames") > 5.0 && watcher.has(kSim);
      },
      90.0);
  ASSERT_TRUE(flowing) << "fusion: " << watcher.get(kFusion).message
                       << "; occupancy: " << watcher.get(kOccupancy).message;
  for (const char* key :
       {"rate_hz/integrated", "latency_ms/frame_age", "latency_ms/integrate",
        "rejected/bad_encoding", "rejected/size_mismatch", "dropped/no_transform", "blocks"}) {
    EXPECT_NE(watcher.value(kFusion, key), "") << kFusion << " lacks " << key;
  }
  for (const char* key : {"rate_hz/inserted", "latency_ms/insert", "rejected/bad_image",
                          "dropped/stale_frame", "dropped/no_transform"}) {
    EXPECT_NE(watcher.value(kOccupancy, key), "") << kOccupancy << " lacks " << key;
  }
  EXPECT_GT(Number(watcher, kFusion, "latency_ms/integrate"), 0.0);
  EXPECT_GT(Number(watcher, kSim, "real_time_factor"), 0.1);

  // Non-finite commands: the simulator counts them per reason and warns.
  ros::Publisher cmd = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  ASSERT_TRUE(WaitUntil([&] { return cmd.getNumSubscribers() > 0; }, 10.0));
  geometry_msgs::Twist bad;
  bad.linear.x = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 3; ++i) {
    cmd.publish(bad);
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_TRUE(
      WaitUntil([&] { return Number(watcher, kSim, "rejected/non_finite_cmd_vel") >= 3; }, 10.0))
      << watcher.get(kSim).message;
  EXPECT_GE(Number(watcher, kSim, "rate_hz/cmd_vel"), 0.0);

  ros::WallDuration(1.0).sleep();
  ASSERT_TRUE(ShutdownNode("/asu_lcm_bridge", 15.0));
  ASSERT_TRUE(WaitUntilFileClosed(log_path, 15.0)) << "the bridge did not close " << log_path;
  RunLog log;
  const Status s = ReadLcmLog(log_path, &log);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_FALSE(log.poses.empty()) << "ASU_POSE from tf map -> base_link";
  EXPECT_TRUE(std::isfinite(log.poses.back().value.pan_rad))
      << "pan from base_link -> camera_pan_link";
  EXPECT_GT(log.poses.back().value.stamp_s, 0.0) << "simulated time";
  EXPECT_FALSE(log.ground_truth.empty());
  EXPECT_FALSE(log.odoms.empty());
  EXPECT_FALSE(log.fusion.empty());
  EXPECT_FALSE(log.occupancy.empty());
  EXPECT_TRUE(log.last_grid.has_value());
  EXPECT_TRUE(log.referee.empty()) << "no referee runs here: nothing on ASU_REFEREE";
  EXPECT_EQ(log.channels.count("ASU_REFEREE"), 0u);
  bool fusion_health = false, sim_rejected = false;
  for (const auto& h : log.health) {
    if (h.value.name == kFusion) {
      for (const NamedValue& r : h.value.rates_hz)
        fusion_health |= r.name == "frames" && r.value > 0;
    }
    if (h.value.name == kSim) {
      for (const NamedCount& c : h.value.rejected) {
        sim_rejected |= c.name == "non_finite_cmd_vel" && c.count >= 3;
      }
    }
  }
  EXPECT_TRUE(fusion_health) << "ASU_HEALTH carries fusion's input rate";
  EXPECT_TRUE(sim_rejected) << "ASU_HEALTH carries the simulator's rejected commands";
  if (!HasFailure()) std::remove(log_path.c_str());
}

}  // namespace
}  // namespace asu::telemetry::rostest

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "bridge_pipeline_test");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
