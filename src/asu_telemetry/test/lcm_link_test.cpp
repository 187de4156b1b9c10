// The publisher over LCM's file:// provider (no network): what goes in decodes back from the log;
// a log that cannot be written is explained.
#include <gtest/gtest.h>

#include "asu_telemetry/log_reader.h"
#include "asu_telemetry/telemetry_publisher.h"
#include "test_paths.h"
#include "test_records.h"

namespace asu::telemetry {
namespace {

TEST(LcmLink, FileProviderWritesADecodableLog) {
  const auto dir = test::TempDir("link");
  const std::string path = (dir / "out.lcmlog").string();
  PublisherConfig config;
  config.channels.maxRateHz(Channel::kPose) = 2.0;
  {
    TelemetryPublisher pub(config, std::make_unique<LcmLink>("file://" + path + "?mode=w"));
    ASSERT_TRUE(pub.start(0.0)) << pub.link().error();
    for (int i = 0; i < 10; ++i) {  // 10 poses in 1 s into a 2 Hz channel
      RobotPose p = test::Pose();
      p.source = PoseSource::kTf;
      p.x_m = i;
      pub.publish(Channel::kPose, p, 1000 + i, 0.1 * i);
      pub.tick(0.1 * i);
    }
    pub.publish(Channel::kPlanner, test::Planner(), 2000, 1.0);
    pub.publish(Channel::kGrid, test::Grid(20, 10), 2001, 1.0);
    pub.shutdown();  // flushes the pending pose and closes the file
  }
  RunLog log;
  ASSERT_TRUE(ReadLcmLog(path, &log).ok());
  ASSERT_EQ(log.poses.size(), 3u) << "t = 0, 0.5 and the last one at shutdown";
  EXPECT_DOUBLE_EQ(log.poses[0].value.x_m, 0.0);
  EXPECT_DOUBLE_EQ(log.poses[1].value.x_m, 5.0);
  EXPECT_DOUBLE_EQ(log.poses[2].value.x_m, 9.0);
  ASSERT_EQ(log.planner.size(), 1u);
  EXPECT_EQ(log.planner[0].value.stages.size(), 3u);
  ASSERT_TRUE(log.last_grid.has_value());
  EXPECT_EQ(log.last_grid->value.cells, test::Grid(20, 10).cells);
  EXPECT_EQ(log.channels.count("ASU_PLANNER"), 1u);
  std::filesystem::remove_all(dir);
}

TEST(LcmLink, UnwritableLogIsExplained) {
  LcmLink link("file:///nonexistent/folder/x.lcmlog?mode=w");
  EXPECT_FALSE(link.connect());
  EXPECT_FALSE(link.up());
  EXPECT_NE(link.error().find("cannot be opened"), std::string::npos) << link.error();
  EXPECT_FALSE(link.publish("ASU_POSE", {1, 2, 3}));
}

TEST(LcmLink, MissingRouteExplanationNamesTheFix) {
  const std::string e = ExplainLcmStartFailure("udpm://239.255.76.67:7667?ttl=0");
  EXPECT_NE(e.find("multicast route"), std::string::npos);
  EXPECT_NE(e.find("ip route add 239.0.0.0/8 dev lo"), std::string::npos);
}

}  // namespace
}  // namespace asu::telemetry
