// The figures of a run, computed from its LCM log: time, distance, the referee's score against the
// ground truth (simulation only), the planner's end state and its own figures (known volume,
// remaining information), time per stage (median, p95, max), node health over the run, and each
// channel's message rate and gaps. Times: "sim" is the ROS stamp carried in the messages
// (simulated time under /use_sim_time), "log" the logger's receive clock.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "asu_telemetry/log_reader.h"
#include "asu_telemetry/stats.h"

namespace asu::telemetry {

struct ChannelFigures {
  std::string name, type;
  std::uint64_t messages = 0, undecodable = 0;
  double rate_hz = 0.0;     // (messages - 1) / span
  double max_gap_s = 0.0;   // longest interval between two messages
  double max_gap_at_s = 0;  // log time where it starts
  int gaps = 0;             // intervals longer than max(1 s, 5 x the median positive interval)
};

struct StageFigures {
  std::string name;  // planner stage, or "fusion integrate", "occupancy insert", "semantic update"
  Summary ms;
};

struct HealthFigures {
  std::string name;
  std::uint64_t reports = 0;
  HealthLevel worst = HealthLevel::kOk, last = HealthLevel::kOk;
  std::uint64_t warn_reports = 0, error_reports = 0;
  std::string last_message;
  std::vector<NamedCount> dropped, rejected;  // the last report's cumulative counts
  std::vector<std::pair<std::string, Summary>> rates_hz, latencies_ms;  // over the reports
  double max_gap_s = 0.0;  // longest log time between two reports of this status
};

struct RunFigures {
  double log_duration_s = 0.0;
  double sim_start_s = 0.0, sim_end_s = 0.0, sim_duration_s = 0.0;
  std::string distance_source;  // "ASU_POSE (tf)", or ground truth / odometry when absent
  double distance_m = 0.0;
  double ground_truth_distance_m = -1.0;  // -1: no ground truth in the log
  int pose_jumps_skipped = 0;             // steps longer than kMaxPoseStepM (a reset, a teleport)

  // The simulator's referee (ASU_REFEREE), the run's progress against the ground truth: the last
  // score of the log. Absent on a real robot.
  bool has_referee = false;
  int referee_samples = 0;
  RefereeScore referee;

  bool has_planner = false;
  std::string final_state, final_reason;
  // The planner's own figures, not a score: known voxels over the volume of its map's bounding
  // box (PlannerStatus.coverage_fraction), and the information it still expects to gain (entropy
  // of the known voxels plus a frontier term), which grows while the map grows.
  double final_known_volume_fraction = 0.0, final_remaining_information_nats = 0.0;
  int nbv_targets = 0, nbv_reached = 0;
  int nbvs_logged = 0;  // distinct NBV targets on ASU_NBV
  double last_path_length_m = 0.0;

  std::int64_t collisions = 0;
  std::vector<StageFigures> stages;
  std::vector<HealthFigures> health;
  std::vector<ChannelFigures> channels;

  // The map at the end (has_*: the channel is in the log).
  bool has_fusion = false, has_occupancy = false, has_semantic = false;
  int fusion_blocks = 0;
  std::int64_t fusion_frames = 0, fusion_dropped = 0;
  std::int64_t occupied_voxels = 0, free_voxels = 0, frontier_voxels = 0;
  double occupancy_entropy_nats = 0.0;
  std::int64_t labelled_voxels = 0;
  std::vector<int> voxels_per_class;
  double semantic_entropy_nats = 0.0;
  int objects = 0;

  std::uint64_t events = 0, undecodable = 0;
};

inline constexpr double kMaxPoseStepM = 1.0;

RunFigures AnalyzeRun(const RunLog& log);

}  // namespace asu::telemetry
