// Rate limiting per key: at most max_rate_hz, the newest message wins, the last one always goes
// out within one period; channels off at 0; a down link loses messages but counts them.
#include <gtest/gtest.h>

#include "asu_telemetry/rate_limiter.h"
#include "asu_telemetry/telemetry_publisher.h"
#include "test_records.h"

namespace asu::telemetry {
namespace {

struct Sink {
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> sent;
  bool up = true;
  ThrottledSender::SendFn fn() {
    return [this](const std::string& c, const std::vector<std::uint8_t>& b) {
      if (up) sent.emplace_back(c, b);
      return up;
    };
  }
};

TEST(RateLimiter, AllowsOneMessagePerPeriod) {
  RateLimiter r(10.0);
  EXPECT_TRUE(r.tryAcquire(0.0));
  EXPECT_FALSE(r.tryAcquire(0.05));
  EXPECT_FALSE(r.tryAcquire(0.0999));
  EXPECT_TRUE(r.tryAcquire(0.1));
  EXPECT_TRUE(r.tryAcquire(0.25));
  EXPECT_TRUE(r.tryAcquire(0.1)) << "a clock that went back opens the slot";
}

TEST(ThrottledSender, FastSourceIsLimitedAndTheLatestWins) {
  Sink sink;
  ThrottledSender s(sink.fn());
  // 100 Hz for 1 s into a 5 Hz channel.
  for (int i = 0; i <= 100; ++i) {
    const double t = i * 0.01;
    s.offer("ASU_PLANNER", 5.0, "ASU_PLANNER", {static_cast<std::uint8_t>(i)}, t);
    s.flush(t);
  }
  s.flush(1.2);
  ASSERT_GE(sink.sent.size(), 5u);
  ASSERT_LE(sink.sent.size(), 7u);
  EXPECT_EQ(sink.sent.front().second[0], 0) << "the first goes out at once";
  EXPECT_EQ(sink.sent.back().second[0], 100) << "the last one is never lost";
  const ChannelCounters& c = s.counters().at("ASU_PLANNER");
  EXPECT_EQ(c.offered, 101u);
  EXPECT_EQ(c.sent, sink.sent.size());
  EXPECT_EQ(c.sent + c.replaced, c.offered);
  EXPECT_EQ(s.pendingCount(), 0u);
}

TEST(ThrottledSender, KeysAreLimitedIndependently) {
  Sink sink;
  ThrottledSender s(sink.fn());
  s.offer("ASU_HEALTH|a", 1.0, "ASU_HEALTH", {1}, 0.0);
  s.offer("ASU_HEALTH|b", 1.0, "ASU_HEALTH", {2}, 0.0);
  s.offer("ASU_HEALTH|a", 1.0, "ASU_HEALTH", {3}, 0.1);
  EXPECT_EQ(sink.sent.size(), 2u);
  EXPECT_EQ(s.pendingCount(), 1u);
  s.flush(0.5);
  EXPECT_EQ(sink.sent.size(), 2u);
  s.flush(1.0);
  ASSERT_EQ(sink.sent.size(), 3u);
  EXPECT_EQ(sink.sent[2].second[0], 3);
}

TEST(ThrottledSender, DownLinkCountsFailures) {
  Sink sink;
  sink.up = false;
  ThrottledSender s(sink.fn());
  s.offer("ASU_POSE", 10.0, "ASU_POSE", {1}, 0.0);
  s.offer("ASU_POSE", 10.0, "ASU_POSE", {2}, 1.0);
  EXPECT_EQ(s.counters().at("ASU_POSE").failed, 2u);
  EXPECT_EQ(s.counters().at("ASU_POSE").sent, 0u);
}

TEST(TelemetryPublisher, ChannelOffAndPrefixAndRetry) {
  PublisherConfig config;
  config.channels.prefix = "ROBOT2_";
  config.channels.maxRateHz(Channel::kOdom) = 0.0;
  config.retry_period_s = 1.0;
  ASSERT_TRUE(config.validate().ok());
  // A provider LCM does not know: LCM never starts, and the publisher keeps retrying.
  TelemetryPublisher pub(config, std::make_unique<LcmLink>("nosuch://x"));
  EXPECT_FALSE(pub.start(0.0));
  EXPECT_NE(pub.link().error().find("unknown provider"), std::string::npos) << pub.link().error();
  pub.publish(Channel::kPose, test::Pose(), 1, 0.0);
  pub.publish(Channel::kOdom, test::Pose(), 1, 0.0);
  EXPECT_EQ(pub.counters().count("ROBOT2_ODOM"), 0u) << "a channel at 0 Hz is off";
  EXPECT_EQ(pub.counters().at("ROBOT2_POSE").failed, 1u);
  EXPECT_EQ(pub.tick(0.5), LinkEvent::kNone) << "not yet time to retry";
  EXPECT_EQ(pub.tick(1.0), LinkEvent::kStillDown);
  EXPECT_EQ(pub.link().attempts(), 2);
}

TEST(TelemetryPublisher, MemqLinkSends) {
  TelemetryPublisher pub(PublisherConfig(), std::make_unique<LcmLink>("memq://"));
  ASSERT_TRUE(pub.start(0.0));
  pub.publish(Channel::kHealth, test::Health(), 1, 0.0, "a");
  pub.publish(Channel::kHealth, test::Health(), 1, 0.0, "b");
  EXPECT_EQ(pub.counters().at("ASU_HEALTH").sent, 2u);
}

TEST(ChannelConfig, ValidateNamesTheProblem) {
  ChannelConfig c;
  EXPECT_TRUE(c.validate().ok());
  c.maxRateHz(Channel::kGrid) = -1.0;
  Status s = c.validate();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("max_rate_hz/grid"), std::string::npos) << s.message();
  c = ChannelConfig();
  c.prefix = "ASU *";
  EXPECT_FALSE(c.validate().ok());
  Channel ch;
  EXPECT_TRUE(ChannelFromKey("ground_truth", &ch));
  EXPECT_EQ(ch, Channel::kGroundTruth);
  EXPECT_FALSE(ChannelFromKey("GROUND_TRUTH", &ch));
  EXPECT_EQ(c.name(Channel::kHealth), "ASU *HEALTH");
}

}  // namespace
}  // namespace asu::telemetry
