// Reads an LCM log (.lcmlog, as lcm-logger writes it) into the records of a run, decoded by type
// fingerprint, each with its log time (seconds since the first event). Messages that are not ASU
// types or do not decode are counted per channel, never fatal.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "asu_core/status.h"
#include "asu_telemetry/telemetry_types.h"

namespace asu::telemetry {

template <typename T>
struct Logged {
  double log_s = 0.0;  // log time since the first event (the logger's receive clock)
  T value;
};

struct ChannelLog {
  std::string type;           // LCM type name, "?" when nothing decoded
  std::vector<double> log_s;  // every event of the channel, decoded or not
  std::uint64_t undecodable = 0;
};

struct PathLength {
  double log_s = 0.0, stamp_s = 0.0, length_m = 0.0;
  int total_poses = 0;
};

struct RunLog {
  std::string path;
  std::int64_t start_utime = 0;  // timestamp of the first event (microseconds since the epoch)
  double end_log_s = 0.0;        // time of the last event
  std::uint64_t events = 0, undecodable = 0;
  std::vector<std::string> errors;  // the first few decode errors

  std::vector<Logged<RobotPose>> poses, odoms, ground_truth;
  std::vector<Logged<PlannerStatus>> planner;
  std::vector<Logged<NbvTarget>> nbvs;
  std::vector<PathLength> path_lengths;
  std::optional<Logged<PlanSummary>> last_path;
  std::vector<Logged<NodeHealth>> health;
  std::vector<Logged<FusionStats>> fusion;
  std::vector<Logged<OccupancyStats>> occupancy;
  std::vector<Logged<SemanticStats>> semantic;
  std::optional<Logged<ObjectList>> last_objects;
  std::optional<Logged<Grid2d>> last_grid;
  std::vector<Logged<Collision>> collisions;
  std::vector<Logged<RefereeScore>> referee;  // empty unless the simulator's referee ran
  std::map<std::string, ChannelLog> channels;
};

// An error only when the file cannot be opened or is not an LCM log at all.
Status ReadLcmLog(const std::string& path, RunLog* log);

}  // namespace asu::telemetry
