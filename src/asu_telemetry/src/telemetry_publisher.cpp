#include "asu_telemetry/telemetry_publisher.h"

#include <cmath>
#include <limits>

namespace asu::telemetry {

Status PublisherConfig::validate() const {
  if (Status s = channels.validate(); !s.ok()) return s;
  if (!std::isfinite(retry_period_s) || retry_period_s < 0.1) {
    return Status::Error("lcm_retry_period_s must be >= 0.1 s");
  }
  return Status::Ok();
}

TelemetryPublisher::TelemetryPublisher(PublisherConfig config, std::unique_ptr<LcmLink> link)
    : config_(std::move(config)),
      link_(std::move(link)),
      sender_([this](const std::string& channel, const std::vector<std::uint8_t>& bytes) {
        return link_->publish(channel, bytes);
      }) {}

bool TelemetryPublisher::start(double now_s) {
  next_retry_s_ = now_s + config_.retry_period_s;
  return link_->connect();
}

LinkEvent TelemetryPublisher::tick(double now_s) {
  LinkEvent event = LinkEvent::kNone;
  if (!link_->up() && now_s >= next_retry_s_) {
    next_retry_s_ = now_s + config_.retry_period_s;
    event = link_->connect() ? LinkEvent::kConnected : LinkEvent::kStillDown;
  }
  sender_.flush(now_s);
  return event;
}

void TelemetryPublisher::publish(Channel channel, const Record& record, std::int64_t utime,
                                 double now_s, const std::string& subkey) {
  const double rate_hz = config_.channels.maxRateHz(channel);
  if (rate_hz <= 0.0) return;
  const std::string name = config_.channels.name(channel);
  sender_.offer(subkey.empty() ? name : name + "|" + subkey, rate_hz, name, Encode(record, utime),
                now_s);
}

void TelemetryPublisher::shutdown() {
  sender_.flush(std::numeric_limits<double>::max());
  link_->close();
}

}  // namespace asu::telemetry
