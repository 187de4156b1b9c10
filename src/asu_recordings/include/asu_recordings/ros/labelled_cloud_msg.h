// The decoder of asu_semantic's `semantic/cloud` (sensor_msgs/PointCloud2 with float32 x y z,
// float32 rgb holding 0x00RRGGBB, uint32 label, float32 confidence; see
// src/asu_semantic/README.md) into labelled points. Fields are found by name, so a publisher that
// adds or reorders fields is still read; a missing field or a short buffer is an error.
#pragma once

#include <sensor_msgs/PointCloud2.h>

#include <vector>

#include "asu_core/status.h"
#include "asu_recordings/labelled_surface.h"

namespace asu::recordings::ros_conv {

Status FromSemanticCloudMsg(const sensor_msgs::PointCloud2& msg,
                            std::vector<LabelledPoint>* points);

}  // namespace asu::recordings::ros_conv
