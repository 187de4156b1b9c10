#include "asu_telemetry/rate_limiter.h"

#include <cassert>

namespace asu::telemetry {

namespace {
// Timers fire a little early; a message 1 us before its slot is not held back a whole period.
constexpr double kSlackS = 1e-6;
}  // namespace

RateLimiter::RateLimiter(double max_rate_hz) : min_interval_s_(1.0 / max_rate_hz) {
  assert(max_rate_hz > 0.0);
}

bool RateLimiter::wouldAllow(double now_s) const {
  // A clock that went backwards (a test, a reset) opens the slot rather than blocking for ever.
  return !last_s_ || now_s < *last_s_ || now_s - *last_s_ + kSlackS >= min_interval_s_;
}

bool RateLimiter::tryAcquire(double now_s) {
  if (!wouldAllow(now_s)) return false;
  last_s_ = now_s;
  return true;
}

void ThrottledSender::offer(const std::string& key, double max_rate_hz, const std::string& channel,
                            std::vector<std::uint8_t> bytes, double now_s) {
  ++counters_[channel].offered;
  auto it = slots_.find(key);
  if (it == slots_.end()) it = slots_.emplace(key, Slot{RateLimiter(max_rate_hz), {}}).first;
  Slot& slot = it->second;
  if (slot.pending) {
    // An older message still waits: the new one takes its place (and its turn).
    ++counters_[slot.pending->channel].replaced;
    slot.pending = Pending{channel, std::move(bytes)};
    return;
  }
  if (slot.limiter.tryAcquire(now_s)) {
    send(channel, bytes);
  } else {
    slot.pending = Pending{channel, std::move(bytes)};
  }
}

void ThrottledSender::flush(double now_s) {
  for (auto& [key, slot] : slots_) {
    if (slot.pending && slot.limiter.tryAcquire(now_s)) {
      Pending p = std::move(*slot.pending);
      slot.pending.reset();
      send(p.channel, p.bytes);
    }
  }
}

size_t ThrottledSender::pendingCount() const {
  size_t n = 0;
  for (const auto& [key, slot] : slots_) n += slot.pending ? 1 : 0;
  return n;
}

void ThrottledSender::send(const std::string& channel, const std::vector<std::uint8_t>& bytes) {
  ChannelCounters& c = counters_[channel];
  if (send_(channel, bytes)) {
    ++c.sent;
  } else {
    ++c.failed;
  }
}

}  // namespace asu::telemetry
