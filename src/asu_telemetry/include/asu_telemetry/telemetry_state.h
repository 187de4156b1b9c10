// What a live viewer knows from the LCM channels: the latest record of each kind, every node's
// latest health, and per-channel message counts and receive rates. Fed one raw LCM message at a
// time with the receive time (wall seconds); no LCM or terminal code here.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>

#include "asu_core/status.h"
#include "asu_telemetry/message_codec.h"

namespace asu::telemetry {

template <typename T>
struct Latest {
  T value;
  double received_s = 0.0;
};

struct ChannelActivity {
  std::string type;  // LCM type name of the last message
  std::uint64_t count = 0;
  double first_s = 0.0, last_s = 0.0;
  std::deque<double> recent_s;  // receive times within the rate window
  // Messages per second over the last kRateWindowS (or since the first message, at least 1 s).
  double rateHz(double now_s) const;
};

class TelemetryState {
 public:
  static constexpr double kRateWindowS = 5.0;

  // Decodes and keeps one message; an error (not an ASU type, corrupt) is counted and returned.
  Status ingest(const std::string& channel, const void* data, int size, double now_s);

  std::optional<Latest<RobotPose>> pose, odom, ground_truth;
  std::optional<Latest<PlannerStatus>> planner;
  std::optional<Latest<NbvTarget>> nbv;
  std::optional<Latest<PlanSummary>> path;
  std::optional<Latest<FusionStats>> fusion;
  std::optional<Latest<OccupancyStats>> occupancy;
  std::optional<Latest<SemanticStats>> semantic;
  std::optional<Latest<ObjectList>> objects;
  std::optional<Latest<Grid2d>> grid;
  std::optional<Latest<Collision>> collision;
  std::optional<Latest<RefereeScore>> referee;       // simulation only
  std::map<std::string, Latest<NodeHealth>> health;  // by status name
  std::map<std::string, ChannelActivity> channels;
  std::uint64_t messages = 0, undecodable = 0;
  std::string last_error;

 private:
  void keep(const Record& record, double now_s);
};

}  // namespace asu::telemetry
