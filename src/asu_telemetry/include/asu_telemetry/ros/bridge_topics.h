// The ROS topics the bridge mirrors, declared once (relative names, remappable; /diagnostics is
// global by ROS convention).
#pragma once

namespace asu::telemetry::topics {

inline constexpr const char* kOdom = "odom";                         // ASU_ODOM
inline constexpr const char* kGroundTruth = "ground_truth/odom";     // ASU_GROUND_TRUTH
inline constexpr const char* kCollisions = "collisions";             // ASU_COLLISION
inline constexpr const char* kPlannerStatus = "planner/status";      // ASU_PLANNER
inline constexpr const char* kPlannerNbv = "planner/nbv";            // ASU_NBV
inline constexpr const char* kPlannerPath = "planner/path";          // ASU_PATH
inline constexpr const char* kDiagnostics = "/diagnostics";          // ASU_HEALTH
inline constexpr const char* kFusionStatus = "fusion_status";        // ASU_FUSION
inline constexpr const char* kOccupancyStatus = "occupancy_status";  // ASU_OCCUPANCY
inline constexpr const char* kSemanticStatus = "semantic/status";    // ASU_SEMANTIC
inline constexpr const char* kSemanticObjects = "semantic/objects";  // ASU_OBJECTS
inline constexpr const char* kObstacleMap = "obstacle_map";          // ASU_GRID
// Published by the simulator's referee only; without one nothing arrives and nothing is written.
inline constexpr const char* kRefereeScore = "referee/score";  // ASU_REFEREE

}  // namespace asu::telemetry::topics
