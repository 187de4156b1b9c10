// Free functions converting simulator core types to ROS messages (camera_info and transforms:
// asu_ros_common/ros/conversions.h).
#pragma once

#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Image.h>

#include "asu_core/transform.h"
#include "asu_sim/renderer.h"

namespace asu::sim::ros_conv {

// rgb8, 32FC1 (metres, NaN invalid, REP-118), 16UC1 class ids, 16UC1 instance ids.
void ToRgbImage(const RenderedFrame& frame, sensor_msgs::Image* msg);
void ToDepthImage(const RenderedFrame& frame, sensor_msgs::Image* msg);
void ToClassImage(const RenderedFrame& frame, sensor_msgs::Image* msg);
void ToInstanceImage(const RenderedFrame& frame, sensor_msgs::Image* msg);

// Pose in the header's frame, twist in child_frame (base_link): v forward, w about z.
void ToOdometry(const Pose2d& pose, double linear_mps, double angular_radps, nav_msgs::Odometry* msg);

}  // namespace asu::sim::ros_conv
