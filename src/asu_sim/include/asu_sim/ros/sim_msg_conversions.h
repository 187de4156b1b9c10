// Free functions converting simulator core types to ROS messages (and back where meaningful).
#pragma once

#include <geometry_msgs/Transform.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include "asu_core/pinhole_camera.h"
#include "asu_core/transform.h"
#include "asu_sim/renderer.h"

namespace asu::sim::ros_conv {

// rgb8, 32FC1 (metres, NaN invalid, REP-118), 16UC1 class ids, 16UC1 instance ids.
void ToRgbImage(const RenderedFrame& frame, sensor_msgs::Image* msg);
void ToDepthImage(const RenderedFrame& frame, sensor_msgs::Image* msg);
void ToClassImage(const RenderedFrame& frame, sensor_msgs::Image* msg);
void ToInstanceImage(const RenderedFrame& frame, sensor_msgs::Image* msg);

// plumb_bob with zero distortion; K, P from the pinhole model.
void ToCameraInfo(const PinholeCamera& camera, sensor_msgs::CameraInfo* msg);
PinholeCamera FromCameraInfo(const sensor_msgs::CameraInfo& msg);

geometry_msgs::Transform ToTransformMsg(const Isometry3d& T);
Isometry3d FromTransformMsg(const geometry_msgs::Transform& msg);

// Pose in the header's frame, twist in child_frame (base_link): v forward, w about z.
void ToOdometry(const Pose2d& pose, double linear_mps, double angular_radps, nav_msgs::Odometry* msg);

}  // namespace asu::sim::ros_conv
