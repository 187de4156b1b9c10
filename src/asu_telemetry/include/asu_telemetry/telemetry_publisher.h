// The ROS-free half of the bridge: encodes telemetry records, limits each channel's rate and sends
// them over an LcmLink that may be down, retrying it every retry_period_s. Time is the caller's:
// now_s is a monotonic wall clock (rate limits, retries), utime the wall clock put in messages.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "asu_telemetry/channels.h"
#include "asu_telemetry/lcm_link.h"
#include "asu_telemetry/message_codec.h"
#include "asu_telemetry/rate_limiter.h"

namespace asu::telemetry {

struct PublisherConfig {
  ChannelConfig channels;
  double retry_period_s = 5.0;  // reconnect attempts while LCM is down
  Status validate() const;
};

enum class LinkEvent { kNone, kConnected, kStillDown };

class TelemetryPublisher {
 public:
  TelemetryPublisher(PublisherConfig config, std::unique_ptr<LcmLink> link);

  // Tries LCM once; the caller reports link().error() when it fails.
  bool start(double now_s);
  // Flushes pending messages whose slot opened; retries LCM when due (kConnected, kStillDown).
  LinkEvent tick(double now_s);

  // Sends (or keeps pending) a record on channel; nothing when the channel is off. subkey splits a
  // channel's rate limit (ASU_HEALTH: one limit per diagnostic status name).
  void publish(Channel channel, const Record& record, std::int64_t utime, double now_s,
               const std::string& subkey = "");

  const LcmLink& link() const { return *link_; }
  const PublisherConfig& config() const { return config_; }
  const std::map<std::string, ChannelCounters>& counters() const { return sender_.counters(); }
  // Flushes pending messages regardless of their slots and closes LCM (file:// logs get closed).
  void shutdown();

 private:
  PublisherConfig config_;
  std::unique_ptr<LcmLink> link_;
  ThrottledSender sender_;
  double next_retry_s_ = 0.0;
};

}  // namespace asu::telemetry
