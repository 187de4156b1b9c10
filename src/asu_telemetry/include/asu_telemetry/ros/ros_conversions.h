// ROS messages <-> telemetry structs, as free functions. FromRos checks what a publisher could get
// wrong (non-finite poses, a zero quaternion, parallel arrays of different lengths, a grid whose
// data does not match its size, an unknown diagnostic level) and returns a Status naming it, with
// out untouched. ToRos is the inverse for the fields telemetry carries (round-trip tests, tools).
#pragma once

#include <asu_msgs/CollisionEvent.h>
#include <asu_msgs/ExplorationScore.h>
#include <asu_msgs/FusionStatus.h>
#include <asu_msgs/OccupancyStatus.h>
#include <asu_msgs/PlannerStatus.h>
#include <asu_msgs/SemanticObjects.h>
#include <asu_msgs/SemanticStatus.h>
#include <diagnostic_msgs/DiagnosticStatus.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>

#include "asu_core/status.h"
#include "asu_telemetry/telemetry_types.h"

namespace asu::telemetry::ros_conv {

// Heading of a quaternion (rotation about z of its projection); an error for a non-finite or
// zero quaternion. Any non-zero scale is accepted.
Status YawFromQuaternion(const geometry_msgs::Quaternion& q, double* yaw_rad);

// odom or ground_truth/odom; pan_rad from tf (NaN when unknown).
Status FromRos(const nav_msgs::Odometry& msg, PoseSource source, double pan_rad, RobotPose* out);
// T_map_base: tf map -> base_link; pan_rad: yaw of base_link -> camera_pan_link, NaN if unknown.
Status FromRos(const geometry_msgs::TransformStamped& T_map_base, double pan_rad, RobotPose* out);
Status FromRos(const asu_msgs::CollisionEvent& msg, Collision* out);
Status FromRos(const asu_msgs::PlannerStatus& msg, PlannerStatus* out);
Status FromRos(const geometry_msgs::PoseStamped& msg, NbvTarget* out);
// Keeps at most max_poses (>= 2) poses, evenly spaced, the first and the last among them.
Status FromRos(const nav_msgs::Path& msg, int max_poses, PlanSummary* out);
Status FromRos(const diagnostic_msgs::DiagnosticStatus& msg, double stamp_s, NodeHealth* out);
Status FromRos(const asu_msgs::FusionStatus& msg, FusionStats* out);
Status FromRos(const asu_msgs::OccupancyStatus& msg, OccupancyStats* out);
Status FromRos(const asu_msgs::SemanticStatus& msg, SemanticStats* out);
Status FromRos(const asu_msgs::SemanticObjects& msg, ObjectList* out);
Status FromRos(const nav_msgs::OccupancyGrid& msg, Grid2d* out);
// The referee's score; refuses non-finite fractions, distance or time and counts that are not
// nested (more observed than ground-truth voxels, ...).
Status FromRos(const asu_msgs::ExplorationScore& msg, RefereeScore* out);

void ToRos(const RobotPose& in, nav_msgs::Odometry* out);
void ToRos(const Collision& in, asu_msgs::CollisionEvent* out);
void ToRos(const PlannerStatus& in, asu_msgs::PlannerStatus* out);
void ToRos(const NbvTarget& in, geometry_msgs::PoseStamped* out);
void ToRos(const PlanSummary& in, nav_msgs::Path* out);  // the poses carried
void ToRos(const NodeHealth& in, diagnostic_msgs::DiagnosticStatus* out);
void ToRos(const FusionStats& in, asu_msgs::FusionStatus* out);
void ToRos(const OccupancyStats& in, asu_msgs::OccupancyStatus* out);
void ToRos(const SemanticStats& in, asu_msgs::SemanticStatus* out);  // the fields carried
void ToRos(const ObjectList& in, asu_msgs::SemanticObjects* out);
void ToRos(const Grid2d& in, nav_msgs::OccupancyGrid* out);
void ToRos(const RefereeScore& in, asu_msgs::ExplorationScore* out);

}  // namespace asu::telemetry::ros_conv
