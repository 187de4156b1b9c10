// The LCM channels of ASU: one per mirrored ROS source, named <prefix><SUFFIX> (ASU_POSE, ...),
// each with a rate limit in messages per wall second (0 switches the channel off).
#pragma once

#include <array>
#include <string>

#include "asu_core/status.h"

namespace asu::telemetry {

enum class Channel {
  kPose,         // tf map -> base_link (+ camera pan)
  kOdom,         // odom
  kGroundTruth,  // ground_truth/odom
  kCollision,    // collisions
  kPlanner,      // planner/status
  kNbv,          // planner/nbv
  kPath,         // planner/path
  kHealth,       // /diagnostics, limited per status name
  kFusion,       // fusion_status
  kOccupancy,    // occupancy_status
  kSemantic,     // semantic/status
  kObjects,      // semantic/objects
  kGrid,         // obstacle_map
  kReferee,      // referee/score (simulation only)
};
constexpr int kNumChannels = 14;

constexpr std::array<Channel, kNumChannels> kAllChannels = {
    Channel::kPose,    Channel::kOdom,      Channel::kGroundTruth, Channel::kCollision,
    Channel::kPlanner, Channel::kNbv,       Channel::kPath,        Channel::kHealth,
    Channel::kFusion,  Channel::kOccupancy, Channel::kSemantic,    Channel::kObjects,
    Channel::kGrid,    Channel::kReferee};

// "POSE", "GROUND_TRUTH", ...: appended to the prefix to name the LCM channel.
const char* ChannelSuffix(Channel c);
// "pose", "ground_truth", ...: the channel's key in the ~max_rate_hz parameter.
std::string ChannelKey(Channel c);
bool ChannelFromKey(const std::string& key, Channel* c);
double DefaultMaxRateHz(Channel c);

struct ChannelConfig {
  std::string prefix = "ASU_";
  std::array<double, kNumChannels> max_rate_hz{};  // per Channel; 0 = channel off

  ChannelConfig();  // the defaults of DefaultMaxRateHz
  std::string name(Channel c) const { return prefix + ChannelSuffix(c); }
  double maxRateHz(Channel c) const { return max_rate_hz[static_cast<int>(c)]; }
  double& maxRateHz(Channel c) { return max_rate_hz[static_cast<int>(c)]; }
  // Names what is wrong: an empty prefix or one LCM would reject, a negative or non-finite rate.
  Status validate() const;
};

}  // namespace asu::telemetry
