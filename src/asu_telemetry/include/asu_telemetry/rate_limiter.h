// Rate limiting per key (an LCM channel, or a channel and a diagnostic status name) in wall time
// given by the caller, so it is deterministic under test. A message offered too early is not lost
// but kept as the key's pending message and sent as soon as the key's slot opens (flush); a newer
// message offered meanwhile replaces it. The last state of every source thus always goes out,
// at most one period late, and a fast source costs no more than max_rate_hz.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace asu::telemetry {

class RateLimiter {
 public:
  explicit RateLimiter(double max_rate_hz);  // > 0
  // Whether a message may go out at now_s; if so, takes the slot.
  bool tryAcquire(double now_s);
  bool wouldAllow(double now_s) const;

 private:
  double min_interval_s_;
  std::optional<double> last_s_;
};

struct ChannelCounters {
  std::uint64_t offered = 0;   // messages handed to the sender
  std::uint64_t sent = 0;      // published successfully
  std::uint64_t replaced = 0;  // superseded by a newer one before their slot opened
  std::uint64_t failed = 0;    // publishing failed (LCM down or a send error)
};

class ThrottledSender {
 public:
  // Publishes bytes on channel; false when the transport could not.
  using SendFn = std::function<bool(const std::string& channel, const std::vector<std::uint8_t>&)>;

  explicit ThrottledSender(SendFn send) : send_(std::move(send)) {}

  // Sends at once when key's slot is open, else keeps the message pending. max_rate_hz > 0; the
  // rate of a key is fixed by its first offer.
  void offer(const std::string& key, double max_rate_hz, const std::string& channel,
             std::vector<std::uint8_t> bytes, double now_s);
  // Sends the pending messages whose slot has opened, in key order.
  void flush(double now_s);
  size_t pendingCount() const;

  // Per channel name.
  const std::map<std::string, ChannelCounters>& counters() const { return counters_; }

 private:
  struct Pending {
    std::string channel;
    std::vector<std::uint8_t> bytes;
  };
  struct Slot {
    RateLimiter limiter;
    std::optional<Pending> pending;
  };
  void send(const std::string& channel, const std::vector<std::uint8_t>& bytes);

  SendFn send_;
  std::map<std::string, Slot> slots_;
  std::map<std::string, ChannelCounters> counters_;
};

}  // namespace asu::telemetry
