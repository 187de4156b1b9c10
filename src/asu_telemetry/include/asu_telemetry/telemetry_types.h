// The telemetry vocabulary of ASU, free of ROS and of LCM: what the bridge sends, what the monitor
// shows and what the report analyses. One struct per LCM type (lcmtypes/*.lcm); the conversions
// are in lcm_conversions.h (LCM) and ros/ros_conversions.h (ROS). Units and frames in the names.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace asu::telemetry {

constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

enum class PoseSource : std::int8_t { kTf = 0, kOdom = 1, kGroundTruth = 2 };

struct RobotPose {
  double stamp_s = 0.0;  // ROS stamp of the source (simulated time under /use_sim_time)
  PoseSource source = PoseSource::kTf;
  std::string frame_id = "map";
  std::string child_frame_id = "base_link";
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  double yaw_rad = 0.0;
  double pan_rad = kUnknown;  // camera pan relative to base_link
  double linear_mps = kUnknown, angular_radps = kUnknown;
};

struct Collision {
  double stamp_s = 0.0;
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;  // contact point, map frame
  int instance_id = 0;
  int class_id = 0;
  std::string object_name;
  std::int64_t total_collisions = 0;
};

struct StageTime {
  std::string name;
  double ms = 0.0;
};

struct PlannerStatus {
  double stamp_s = 0.0;
  std::string state;
  std::string reason;
  double total_entropy_nats = 0.0;
  double coverage_fraction = 0.0;
  std::vector<StageTime> stages;
  int nbv_targets = 0;
  int nbv_reached = 0;
};

struct NbvTarget {
  double stamp_s = 0.0;
  std::string frame_id = "map";
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  double yaw_rad = 0.0;  // camera azimuth
};

struct PathPoint {
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
};

struct PlanSummary {
  double stamp_s = 0.0;
  std::string frame_id = "map";
  int total_poses = 0;           // poses of the full plan
  double length_m = 0.0;         // xy length of the full plan
  std::vector<PathPoint> poses;  // subsampled
};

enum class HealthLevel : std::int8_t { kOk = 0, kWarn = 1, kError = 2, kStale = 3 };

struct NamedValue {
  std::string name;
  double value = 0.0;
};

struct NamedCount {
  std::string name;
  std::int64_t count = 0;
};

struct NodeHealth {
  double stamp_s = 0.0;
  std::string name;  // "<node>: <task>"
  std::string hardware_id;
  HealthLevel level = HealthLevel::kOk;
  std::string message;
  std::vector<NamedValue> rates_hz;
  std::vector<NamedValue> latencies_ms;
  std::vector<NamedCount> dropped;
  std::vector<NamedCount> rejected;
  std::vector<std::pair<std::string, std::string>> values;  // everything else
};

struct FusionStats {
  double stamp_s = 0.0;
  std::int64_t frames_integrated = 0, frames_dropped = 0, pixels_skipped_last = 0;
  int num_blocks = 0, max_blocks = 0, changed_blocks_last = 0;
  double integrate_ms_last = 0.0;
  std::string last_error;
};

struct OccupancyStats {
  double stamp_s = 0.0;
  std::int64_t frames_inserted = 0, frames_dropped = 0;
  std::int64_t num_occupied = 0, num_free = 0, num_frontier = 0;
  double total_entropy_nats = 0.0, mean_entropy_nats = 0.0;
  double insert_ms_last = 0.0;
  std::string last_error;
};

struct SemanticStats {
  double stamp_s = 0.0;
  std::int64_t update_count = 0, tsdf_messages = 0, rejected_messages = 0, rejected_blocks = 0;
  int blocks_total = 0, blocks_recomputed = 0, blocks_pending = 0;
  int changes_gated = 0;                 // last update: block changes below the relabel gate
  std::int64_t changes_gated_total = 0;  // the same, summed over all updates
  std::int64_t surface_voxels = 0;
  std::vector<int> voxels_per_class;  // class catalog order
  double total_entropy_nats = 0.0;
  double latency_ms = 0.0, network_ms = 0.0, total_ms = 0.0;
  int num_objects = 0;
};

struct SceneObject {
  int id = 0;
  int class_id = 0;
  std::string class_name;
  float confidence = 0.0f;
  int num_voxels = 0;
  double box_min_m[3] = {0, 0, 0};
  double box_max_m[3] = {0, 0, 0};
  double centroid_m[3] = {0, 0, 0};
};

struct ObjectList {
  double stamp_s = 0.0;
  std::string frame_id = "map";
  std::vector<SceneObject> objects;
};

// The simulator's referee (asu_msgs/ExplorationScore): the semantic map judged against the ground
// truth, the run's progress as the scene sees it. Only in simulation.
struct RefereeScore {
  double stamp_s = 0.0;
  std::int64_t gt_voxels = 0;        // ground-truth surface voxels with a class (observable ones)
  std::int64_t observed_voxels = 0;  // of those, with a labelled surface voxel at or next to them
  std::int64_t correct_voxels = 0;   // of those, labelled with the ground-truth class
  double observed_fraction = 0.0;    // observed_voxels / gt_voxels
  double correct_fraction = 0.0;     // correct_voxels / gt_voxels
  double voxel_accuracy = 0.0;       // correct_voxels / observed_voxels
  std::int64_t labelled_voxels = 0;  // surface voxels in the semantic map
  int objects_total = 0, objects_identified = 0;
  double distance_m = 0.0;  // driven, ground-truth odometry
  double time_s = 0.0;      // simulated time since the referee started
  int collisions = 0;
};

// A 2-D occupancy grid as nav_msgs/OccupancyGrid holds it: row-major from the origin cell, x
// fastest; -1 unknown, 0..100 occupied probability in percent.
struct Grid2d {
  double stamp_s = 0.0;
  std::string frame_id = "map";
  double resolution_m = 0.05;
  double origin_x_m = 0.0, origin_y_m = 0.0, origin_yaw_rad = 0.0;
  int width = 0, height = 0;
  std::vector<std::int8_t> cells;  // width * height
};

}  // namespace asu::telemetry
