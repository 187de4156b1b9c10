// A deterministic synthetic run written as an LCM log, with figures that can be worked out by hand
// (test/fixtures/README.md lists them): the robot drives a 2 m square at 0.2 m/s (8 m in 40 s) with
// a 2 s hole in ASU_POSE, the planner's entropy falls and its coverage grows linearly, stage times
// cycle through known values, the mapping nodes report health with a few drops and rejections,
// one collision, and (unless switched off) the simulator's referee scores at 1 Hz. The test fixture
// and the report benchmark (longer runs) are made with it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "asu_core/status.h"

namespace asu::telemetry {

struct SyntheticRunConfig {
  double duration_s = 40.0;                     // the square is driven once every 40 s
  std::int64_t start_utime = 1700000000000000;  // microseconds since the epoch
  std::string channel_prefix = "ASU_";
  double pose_rate_hz = 5.0;
  double odom_rate_hz = 2.0;                              // ASU_ODOM and ASU_GROUND_TRUTH
  double pose_gap_start_s = 20.0, pose_gap_end_s = 22.0;  // no ASU_POSE strictly inside
  bool referee = true;  // ASU_REFEREE; false: a run without the simulator's referee (a robot)
};

struct SyntheticEvent {
  std::int64_t utime = 0;
  std::string channel;
  std::vector<std::uint8_t> data;
};

// Every event of the run, in time order (ties in a fixed channel order).
std::vector<SyntheticEvent> MakeSyntheticRun(const SyntheticRunConfig& config);
Status WriteSyntheticRun(const SyntheticRunConfig& config, const std::string& path);

}  // namespace asu::telemetry
