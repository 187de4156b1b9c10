// rostest node of bridge_no_route.test (inside a private network namespace without a multicast
// route): LCM cannot start; the bridge says so on /diagnostics, keeps taking ROS input, retries,
// and mirrors once the test adds the route, inside the namespace only.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "bridge_test_support.h"

namespace asu::telemetry::rostest {
namespace {

constexpr const char* kBridgeStatus = "asu_lcm_bridge: lcm bridge";

TEST(BridgeNoRoute, KeepsRunningRetriesAndRecovers) {
  const char* netns = std::getenv("ASU_TELEMETRY_IN_NETNS");
  // The route is added below: never outside the private namespace.
  ASSERT_TRUE(netns && std::string(netns) == "no-route")
      << "run me through test/netns/run_in_netns.sh no-route";
  ros::NodeHandle nh;
  DiagnosticsWatcher watcher(nh);
  InputPublisher pub(nh);
  ASSERT_TRUE(WaitUntil([&] { return watcher.has(kBridgeStatus); }, 20.0));
  diagnostic_msgs::DiagnosticStatus status = watcher.get(kBridgeStatus);
  EXPECT_EQ(status.level, diagnostic_msgs::DiagnosticStatus::ERROR);
  EXPECT_NE(status.message.find("LCM down, retrying every 1.0 s"), std::string::npos)
      << status.message;
  EXPECT_NE(status.message.find("multicast route"), std::string::npos) << status.message;
  EXPECT_EQ(watcher.value(kBridgeStatus, "lcm"), "down");

  // The ROS side works: inputs are taken and malformed ones counted.
  ASSERT_TRUE(WaitUntil([&] { return pub.connected(); }, 20.0));
  for (int i = 1; i <= 5; ++i) {
    pub.publishGood(i);
    ros::WallDuration(0.1).sleep();
  }
  pub.publishMalformed(10);
  ASSERT_TRUE(
      WaitUntil([&] { return watcher.value(kBridgeStatus, "rejected/bad_grid") == "1"; }, 5.0));
  EXPECT_NE(watcher.value(kBridgeStatus, "dropped/lcm_send_failed"), "0");
  const int attempts_before = std::stoi(watcher.value(kBridgeStatus, "lcm_attempts"));
  ASSERT_TRUE(WaitUntil(
      [&] { return std::stoi(watcher.value(kBridgeStatus, "lcm_attempts")) > attempts_before; },
      5.0))
      << "the bridge retries";

  ASSERT_EQ(std::system("ip link set lo multicast on && ip route add 239.0.0.0/8 dev lo"), 0);
  UdpmCollector lcm("udpm://239.255.76.67:7667?ttl=0");
  ASSERT_TRUE(lcm.good());
  ASSERT_TRUE(WaitUntil([&] { return watcher.value(kBridgeStatus, "lcm") == "up"; }, 5.0))
      << watcher.get(kBridgeStatus).message;
  for (int i = 11; i <= 15 && lcm.count("ASU_PLANNER") == 0; ++i) {
    pub.publishGood(i);
    ros::WallDuration(0.2).sleep();
  }
  ASSERT_TRUE(
      WaitUntil([&] { return lcm.count("ASU_PLANNER") > 0 && lcm.count("ASU_POSE") > 0; }, 5.0));
}

}  // namespace
}  // namespace asu::telemetry::rostest

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "bridge_no_route_test");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
