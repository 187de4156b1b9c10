// Conversions between the telemetry structs and the LCM types generated from lcmtypes/*.lcm.
// ToLcm fills every field, array counts included (an LCM count that disagrees with its vector
// would make encode() read past the vector). FromLcm checks what the wire could get wrong (a run
// length that does not add up, an unknown level) and returns a Status naming it.
#pragma once

#include <cstdint>

#include "asu_core/status.h"
#include "asu_lcm/collision_t.hpp"
#include "asu_lcm/fusion_status_t.hpp"
#include "asu_lcm/grid_t.hpp"
#include "asu_lcm/health_t.hpp"
#include "asu_lcm/nbv_t.hpp"
#include "asu_lcm/objects_t.hpp"
#include "asu_lcm/occupancy_status_t.hpp"
#include "asu_lcm/path_t.hpp"
#include "asu_lcm/planner_status_t.hpp"
#include "asu_lcm/pose_t.hpp"
#include "asu_lcm/referee_score_t.hpp"
#include "asu_lcm/semantic_status_t.hpp"
#include "asu_telemetry/telemetry_types.h"

namespace asu::telemetry {

// utime: wall time of sending, microseconds since the epoch.
void ToLcm(const RobotPose& in, std::int64_t utime, asu_lcm::pose_t* out);
void ToLcm(const Collision& in, std::int64_t utime, asu_lcm::collision_t* out);
void ToLcm(const PlannerStatus& in, std::int64_t utime, asu_lcm::planner_status_t* out);
void ToLcm(const NbvTarget& in, std::int64_t utime, asu_lcm::nbv_t* out);
void ToLcm(const PlanSummary& in, std::int64_t utime, asu_lcm::path_t* out);
void ToLcm(const NodeHealth& in, std::int64_t utime, asu_lcm::health_t* out);
void ToLcm(const FusionStats& in, std::int64_t utime, asu_lcm::fusion_status_t* out);
void ToLcm(const OccupancyStats& in, std::int64_t utime, asu_lcm::occupancy_status_t* out);
void ToLcm(const SemanticStats& in, std::int64_t utime, asu_lcm::semantic_status_t* out);
void ToLcm(const ObjectList& in, std::int64_t utime, asu_lcm::objects_t* out);
// cells must hold width * height values.
void ToLcm(const Grid2d& in, std::int64_t utime, asu_lcm::grid_t* out);
void ToLcm(const RefereeScore& in, std::int64_t utime, asu_lcm::referee_score_t* out);

Status FromLcm(const asu_lcm::pose_t& in, RobotPose* out);
Status FromLcm(const asu_lcm::collision_t& in, Collision* out);
Status FromLcm(const asu_lcm::planner_status_t& in, PlannerStatus* out);
Status FromLcm(const asu_lcm::nbv_t& in, NbvTarget* out);
Status FromLcm(const asu_lcm::path_t& in, PlanSummary* out);
Status FromLcm(const asu_lcm::health_t& in, NodeHealth* out);
Status FromLcm(const asu_lcm::fusion_status_t& in, FusionStats* out);
Status FromLcm(const asu_lcm::occupancy_status_t& in, OccupancyStats* out);
Status FromLcm(const asu_lcm::semantic_status_t& in, SemanticStats* out);
Status FromLcm(const asu_lcm::objects_t& in, ObjectList* out);
Status FromLcm(const asu_lcm::grid_t& in, Grid2d* out);
// Refuses negative counts and more observed than ground-truth or correct than observed voxels.
Status FromLcm(const asu_lcm::referee_score_t& in, RefereeScore* out);

}  // namespace asu::telemetry
