#include "asu_telemetry/lcm_link.h"

#include <fcntl.h>
#include <unistd.h>
#include <lcm/lcm-cpp.hpp>

#include <cstdio>
#include <optional>

namespace asu::telemetry {

LcmLink::LcmLink(std::string url) : url_(std::move(url)) {}

LcmLink::~LcmLink() = default;

namespace {

// liblcm prints its own nine-line advice to stderr on every failed start. The first one is
// useful next to ours; on retries every few seconds it would flood the node's log, so stderr is
// pointed at /dev/null for the few microseconds of the attempt.
class SilencedStderr {
 public:
  SilencedStderr() {
    std::fflush(stderr);
    saved_ = ::dup(STDERR_FILENO);
    const int null_fd = ::open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null_fd >= 0) ::dup2(null_fd, STDERR_FILENO);
    if (null_fd >= 0) ::close(null_fd);
  }
  ~SilencedStderr() {
    std::fflush(stderr);
    if (saved_ >= 0) {
      ::dup2(saved_, STDERR_FILENO);
      ::close(saved_);
    }
  }

 private:
  int saved_ = -1;
};

}  // namespace

bool LcmLink::connect() {
  if (lcm_) return true;
  ++attempts_;
  std::optional<SilencedStderr> quiet;
  if (attempts_ > 1) quiet.emplace();
  auto lcm = std::make_unique<lcm::LCM>(url_);
  quiet.reset();
  if (!lcm->good()) {
    error_ = ExplainLcmStartFailure(url_);
    return false;
  }
  lcm_ = std::move(lcm);
  error_.clear();
  return true;
}

bool LcmLink::publish(const std::string& channel, const std::vector<std::uint8_t>& bytes) {
  if (!lcm_) return false;
  return lcm_->publish(channel, bytes.data(), static_cast<unsigned int>(bytes.size())) == 0;
}

void LcmLink::close() { lcm_.reset(); }

std::string ExplainLcmStartFailure(const std::string& url) {
  const std::string what = "LCM could not start on '" + url + "'";
  if (url.empty() || url.rfind("udpm://", 0) == 0) {
    return what +
           ": UDP multicast needs a multicast route (check `ip route get 239.255.76.67`; on a "
           "machine without a network: `ip link set lo multicast on; ip route add 239.0.0.0/8 dev "
           "lo`, or use a file:// URL)";
  }
  if (url.rfind("file://", 0) == 0) {
    return what + ": the log file cannot be opened (does its folder exist and is it writable?)";
  }
  return what + ": unknown provider or malformed URL (udpm://, file://, memq://, tcpq://)";
}

}  // namespace asu::telemetry
