// UDP multicast (udpm://) tests, run inside a private network namespace by
// test/netns/run_in_netns.sh (the host's network is never touched); skipped with a message when
// unshare -n is not permitted. The Netns* tests start the inner ones: this binary again with a
// filter (the ROS-free publisher over udpm, and udpm without a route), and the bridge rostests of
// test/netns/ (the bridge node over udpm; the bridge without a multicast route, then with one).
#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "asu_telemetry/message_codec.h"
#include "asu_telemetry/telemetry_publisher.h"
#include "test_paths.h"
#include "test_records.h"

namespace asu::telemetry {
namespace {

constexpr int kNotPermitted = 77;

std::string InNetns() {
  const char* v = std::getenv("ASU_TELEMETRY_IN_NETNS");
  return v ? v : "";
}

test::CommandResult RunInNetns(const std::string& mode, const std::string& command) {
  return test::RunCommand(std::string(ASU_TELEMETRY_NETNS_SCRIPT) + " " + mode + " " + command);
}

std::string Self() { return std::filesystem::read_symlink("/proc/self/exe").string(); }

#define SKIP_IF_NOT_PERMITTED(result)                                                  \
  if ((result).exit_code == kNotPermitted) {                                           \
    GTEST_SKIP() << "unshare -n is not permitted on this machine (needs root or user " \
                    "namespaces): udpm tests skipped. "                                \
                 << (result).output;                                                   \
  }

// Inner tests: only meaningful inside the namespace.

struct Collector {
  std::vector<DecodedMessage> messages;
  std::vector<std::string> channels;
  void onMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    DecodedMessage m;
    if (Decode(rbuf->data, static_cast<int>(rbuf->data_size), &m).ok()) {
      messages.push_back(m);
      channels.push_back(channel);
    }
  }
};

TEST(InNetnsWithRoute, PublisherReachesAReceiverOverUdpm) {
  if (InNetns() != "route") GTEST_SKIP() << "runs inside run_in_netns.sh route";
  lcm::LCM receiver("udpm://239.255.76.67:7667?ttl=0");
  ASSERT_TRUE(receiver.good());
  Collector c;
  receiver.subscribe("ASU_.*", &Collector::onMessage, &c);
  TelemetryPublisher pub(PublisherConfig(),
                         std::make_unique<LcmLink>("udpm://239.255.76.67:7667?ttl=0"));
  ASSERT_TRUE(pub.start(0.0)) << pub.link().error();
  pub.publish(Channel::kPose, test::Pose(), 1, 0.0);
  pub.publish(Channel::kPlanner, test::Planner(), 2, 0.0);
  pub.publish(Channel::kHealth, test::Health(), 3, 0.0, "fusion");
  pub.publish(Channel::kGrid, test::Grid(200, 150), 4, 0.0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (c.messages.size() < 4 && std::chrono::steady_clock::now() < deadline) {
    receiver.handleTimeout(100);
  }
  ASSERT_EQ(c.messages.size(), 4u);
  EXPECT_EQ(c.channels[0], "ASU_POSE");
  EXPECT_DOUBLE_EQ(std::get<RobotPose>(c.messages[0].record).x_m, test::Pose().x_m);
  EXPECT_EQ(std::get<PlannerStatus>(c.messages[1].record).stages.size(), 3u);
  EXPECT_EQ(std::get<NodeHealth>(c.messages[2].record).rejected[0].name, "bad_encoding");
  EXPECT_EQ(std::get<Grid2d>(c.messages[3].record).cells, test::Grid(200, 150).cells);
}

TEST(InNetnsWithoutRoute, LcmCannotStartAndSaysWhy) {
  if (InNetns() != "no-route") GTEST_SKIP() << "runs inside run_in_netns.sh no-route";
  TelemetryPublisher pub(PublisherConfig(),
                         std::make_unique<LcmLink>("udpm://239.255.76.67:7667?ttl=0"));
  EXPECT_FALSE(pub.start(0.0));
  EXPECT_NE(pub.link().error().find("multicast route"), std::string::npos) << pub.link().error();
  pub.publish(Channel::kPose, test::Pose(), 1, 0.0);  // must not crash
  EXPECT_EQ(pub.counters().at("ASU_POSE").failed, 1u);
  EXPECT_EQ(pub.tick(10.0), LinkEvent::kStillDown);
}

// Outer tests: start the inner ones in a namespace.

TEST(Netns, CorePublisherOverUdpm) {
  const auto r = RunInNetns("route", Self() + " --gtest_filter=InNetnsWithRoute.*");
  SKIP_IF_NOT_PERMITTED(r);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("[  PASSED  ] 1 test"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("SKIPPED"), std::string::npos) << r.output;
}

TEST(Netns, CorePublisherWithoutRoute) {
  const auto r = RunInNetns("no-route", Self() + " --gtest_filter=InNetnsWithoutRoute.*");
  SKIP_IF_NOT_PERMITTED(r);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("[  PASSED  ] 1 test"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("SKIPPED"), std::string::npos) << r.output;
}

// The bridge node, with a master of its own inside the namespace (rostest).
void RunBridgeRostest(const std::string& mode, const std::string& test_file) {
  if (std::system("command -v rostest > /dev/null") != 0) {
    GTEST_SKIP() << "rostest not found (source the workspace's setup.bash)";
  }
  const auto r = RunInNetns(mode, "rostest asu_telemetry " + test_file);
  SKIP_IF_NOT_PERMITTED(r);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("RESULT: SUCCESS"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" * TESTS: 1\n"), std::string::npos) << r.output;
}

TEST(Netns, BridgeNodeOverUdpm) { RunBridgeRostest("route", "bridge_udpm.test"); }

TEST(Netns, BridgeNodeWithoutRouteKeepsRunningAndRecovers) {
  RunBridgeRostest("no-route", "bridge_no_route.test");
}

}  // namespace
}  // namespace asu::telemetry
