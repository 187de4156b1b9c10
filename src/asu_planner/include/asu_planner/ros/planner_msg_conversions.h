// Free functions between the planner core's types and ROS messages.
#pragma once

#include <asu_msgs/PlannerStatus.h>
#include <asu_msgs/SemanticBlock.h>
#include <asu_msgs/ViewScoringField.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Path.h>

#include <string>

#include "asu_core/status.h"
#include "asu_planner/exploration_planner.h"

namespace asu::planner::ros_conv {

// A view target: position at the VSF cell centre (z 0), orientation = the camera azimuth (yaw).
void ToPoseMsg(const ViewCandidate& view, geometry_msgs::Pose* pose);
// The plan's poses; each pose's yaw is the planned camera azimuth (map frame), z 0; header
// left to the caller (it is copied into every pose).
void ToPathMsg(const LatticePlan& plan, const std_msgs::Header& header, nav_msgs::Path* msg);
// Inverse of ToPathMsg (times are not carried: 0); a non-finite pose is an error.
Status FromPathMsg(const nav_msgs::Path& msg, LatticePlan* plan);

void ToStatusMsg(const PlannerStatusReport& report, asu_msgs::PlannerStatus* msg);

// The field at the robot's position (scores with the movement term from `travel`).
void ToVsfMsg(const ExplorationPlanner& planner, asu_msgs::ViewScoringField* msg);

// Checks a SemanticBlock message (array lengths, voxel indices in the block, finite
// probabilities) and makes a view of it; the view points into msg.
Status ToSemanticBlockView(const asu_msgs::SemanticBlock& msg, int block_size_voxels,
                           int num_classes, SemanticBlockView* view);

double YawOfQuaternion(double x, double y, double z, double w);

}  // namespace asu::planner::ros_conv
