#include "asu_telemetry/channels.h"

#include <cctype>
#include <cmath>

namespace asu::telemetry {

const char* ChannelSuffix(Channel c) {
  switch (c) {
    case Channel::kPose:
      return "POSE";
    case Channel::kOdom:
      return "ODOM";
    case Channel::kGroundTruth:
      return "GROUND_TRUTH";
    case Channel::kCollision:
      return "COLLISION";
    case Channel::kPlanner:
      return "PLANNER";
    case Channel::kNbv:
      return "NBV";
    case Channel::kPath:
      return "PATH";
    case Channel::kHealth:
      return "HEALTH";
    case Channel::kFusion:
      return "FUSION";
    case Channel::kOccupancy:
      return "OCCUPANCY";
    case Channel::kSemantic:
      return "SEMANTIC";
    case Channel::kObjects:
      return "OBJECTS";
    case Channel::kGrid:
      return "GRID";
    case Channel::kReferee:
      return "REFEREE";
  }
  return "UNKNOWN";
}

std::string ChannelKey(Channel c) {
  std::string key = ChannelSuffix(c);
  for (char& ch : key) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return key;
}

bool ChannelFromKey(const std::string& key, Channel* c) {
  for (Channel candidate : kAllChannels) {
    if (ChannelKey(candidate) == key) {
      *c = candidate;
      return true;
    }
  }
  return false;
}

double DefaultMaxRateHz(Channel c) {
  switch (c) {
    case Channel::kPose:
    case Channel::kOdom:
    case Channel::kGroundTruth:
      return 10.0;
    case Channel::kCollision:
      return 20.0;
    case Channel::kPlanner:
    case Channel::kNbv:
      return 5.0;
    case Channel::kPath:
    case Channel::kReferee:  // the referee scores at 1 Hz: every score passes
    case Channel::kHealth:
    case Channel::kFusion:
    case Channel::kOccupancy:
    case Channel::kSemantic:
      return 2.0;
    case Channel::kObjects:
      return 0.5;
    case Channel::kGrid:
      return 0.2;
  }
  return 1.0;
}

ChannelConfig::ChannelConfig() {
  for (Channel c : kAllChannels) maxRateHz(c) = DefaultMaxRateHz(c);
}

Status ChannelConfig::validate() const {
  if (prefix.empty()) return Status::Error("channel_prefix must not be empty");
  for (char ch : prefix) {
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-' && ch != '.') {
      return Status::Error("channel_prefix '" + prefix +
                           "' may only hold letters, digits, '_', '-' and '.'");
    }
  }
  for (Channel c : kAllChannels) {
    const double r = maxRateHz(c);
    if (!std::isfinite(r) || r < 0.0) {
      return Status::Error("max_rate_hz/" + ChannelKey(c) +
                           " must be a finite rate >= 0 (0 switches the channel off)");
    }
  }
  return Status::Ok();
}

}  // namespace asu::telemetry
