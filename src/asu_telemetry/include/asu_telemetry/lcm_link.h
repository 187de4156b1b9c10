// The LCM connection of a publisher, which may be down: LCM refuses to start a udpm:// URL when the
// host has no multicast route, and a file:// URL when the file cannot be opened. connect() may be
// called again later (the bridge retries periodically); publishing while down fails, counted by
// the caller, and never throws.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace lcm {
class LCM;
}

namespace asu::telemetry {

class LcmLink {
 public:
  explicit LcmLink(std::string url);
  ~LcmLink();
  LcmLink(const LcmLink&) = delete;
  LcmLink& operator=(const LcmLink&) = delete;

  // Starts LCM when it is not up; true when it is up afterwards. On failure error() says why
  // and what to check; liblcm's own advice is printed on the first attempt only.
  bool connect();
  bool up() const { return lcm_ != nullptr; }
  int attempts() const { return attempts_; }
  const std::string& url() const { return url_; }
  const std::string& error() const { return error_; }

  bool publish(const std::string& channel, const std::vector<std::uint8_t>& bytes);
  // Closes LCM (a file:// log is flushed and closed).
  void close();

 private:
  std::string url_;
  std::unique_ptr<lcm::LCM> lcm_;
  int attempts_ = 0;
  std::string error_;
};

// What a failed start of url most likely means, for the user.
std::string ExplainLcmStartFailure(const std::string& url);

}  // namespace asu::telemetry
