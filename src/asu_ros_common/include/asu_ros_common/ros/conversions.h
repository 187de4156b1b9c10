// Conversions every node adapter needs: pinhole intrinsics <-> sensor_msgs/CameraInfo and rigid
// transforms <-> geometry_msgs/Transform. Free functions with round-trip tests.
#pragma once

#include <geometry_msgs/Transform.h>
#include <sensor_msgs/CameraInfo.h>

#include "asu_core/pinhole_camera.h"
#include "asu_core/status.h"
#include "asu_core/transform.h"

namespace asu::ros_common {

// plumb_bob with zero distortion; K and P from the pinhole model.
void ToCameraInfo(const PinholeCamera& camera, sensor_msgs::CameraInfo* msg);
// Intrinsics from K and the image size. Rectified images are expected: a non-zero distortion
// coefficient is an error that names the drivers' rectified topics, as are invalid intrinsics;
// *camera is then unchanged.
Status CameraFromCameraInfo(const sensor_msgs::CameraInfo& msg, PinholeCamera* camera);

geometry_msgs::Transform ToTransformMsg(const Isometry3d& T);
Isometry3d IsometryFromTransformMsg(const geometry_msgs::Transform& msg);

}  // namespace asu::ros_common
