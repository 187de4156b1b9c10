// The planner's rviz markers (planner/markers), in the map frame: namespaces "nbv" (an arrow at
// the target along the camera azimuth), "path" (the robot path as a line strip), "camera" (short
// arrows along the path showing the planned camera azimuth), "vsf" (one flat cube per safe view
// position, coloured by its best score, blue = low to red = the NBV's), "blacklist" (spheres).
// Each publication first deletes all markers of the previous one (DELETEALL).
#pragma once

#include <std_msgs/Header.h>
#include <visualization_msgs/MarkerArray.h>

#include "asu_planner/exploration_planner.h"

namespace asu::planner::ros_conv {

void ToMarkers(const ExplorationPlanner& planner, const std_msgs::Header& header,
               visualization_msgs::MarkerArray* markers);

}  // namespace asu::planner::ros_conv
