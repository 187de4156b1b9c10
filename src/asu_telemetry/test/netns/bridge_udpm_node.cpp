// rostest node of bridge_udpm.test (inside a private network namespace with a multicast route):
// the bridge's messages arrive over udpm and decode to what was published; a fast source is
// limited to its channel's rate and its latest message still arrives.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "bridge_test_support.h"

namespace asu::telemetry::rostest {
namespace {

constexpr const char* kUrl = "udpm://239.255.76.67:7667?ttl=0";

TEST(BridgeUdpm, MirrorsOverUdpmWithRateLimits) {
  const char* netns = std::getenv("ASU_TELEMETRY_IN_NETNS");
  ASSERT_TRUE(netns && std::string(netns) == "route")
      << "run me through test/netns/run_in_netns.sh";
  UdpmCollector lcm(kUrl);
  ASSERT_TRUE(lcm.good());
  ros::NodeHandle nh;
  InputPublisher pub(nh);
  ASSERT_TRUE(WaitUntil([&] { return pub.connected(); }, 20.0));
  for (int i = 1; i <= 5; ++i) {
    pub.publishGood(i);
    ros::WallDuration(0.1).sleep();
  }
  ASSERT_TRUE(WaitUntil(
      [&] {
        return lcm.count("ASU_POSE") > 0 && lcm.count("ASU_ODOM") > 0 &&
               lcm.count("ASU_PLANNER") > 0 && lcm.count("ASU_HEALTH") > 0 &&
               lcm.count("ASU_GRID") > 0;
      },
      10.0));
  const RobotPose pose = std::get<RobotPose>(lcm.on("ASU_POSE").back().record);
  EXPECT_NEAR(pose.y_m, 2.0, 1e-9);
  EXPECT_NEAR(pose.pan_rad, -0.25, 1e-9);
  bool fake = false;
  for (const DecodedMessage& m : lcm.on("ASU_HEALTH")) {
    const NodeHealth& h = std::get<NodeHealth>(m.record);
    fake |= h.name == "fake_node: input" && h.rates_hz.size() == 1;
  }
  EXPECT_TRUE(fake);
  EXPECT_EQ(std::get<Grid2d>(lcm.on("ASU_GRID").back().record).cells.size(), 8000u);

  // 100 Hz for 2 s into ASU_PLANNER, limited to 5 Hz: about 10 messages, the last one included.
  ros::WallDuration(0.5).sleep();  // the rate-limit slot of the last planner message opens
  const size_t before = lcm.count("ASU_PLANNER");
  for (int k = 0; k < 200; ++k) {
    pub.publishPlanner(k);
    ros::WallDuration(0.01).sleep();
  }
  ASSERT_TRUE(WaitUntil(
      [&] {
        const auto all = lcm.on("ASU_PLANNER");
        return std::get<PlannerStatus>(all.back().record).total_entropy_nats == 199.0;
      },
      3.0))
      << "the latest message must get through the rate limit";
  const size_t sent = lcm.count("ASU_PLANNER") - before;
  EXPECT_GE(sent, 7u);
  EXPECT_LE(sent, 13u);
}

}  // namespace
}  // namespace asu::telemetry::rostest

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "bridge_udpm_test");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
