// The one decoder of depth images (sensor_msgs/Image) for every node: REP-118 encodings into
// metres (asu_core/depth_image.h).
#pragma once

#include <sensor_msgs/Image.h>

#include "asu_core/depth_image.h"
#include "asu_core/status.h"

namespace asu::ros_common {

// 32FC1: metres, copied as they are (NaN and +inf kept). 16UC1 and mono16 (the same bytes under
// another name, as some drivers publish them): millimetres, 0 = no return -> NaN. Row padding
// (step) and big-endian data are honoured. Errors name the encoding: any other encoding, an empty
// image, a step shorter than a row, data shorter than step x height; *image is then unchanged.
Status DepthImageFromMsg(const sensor_msgs::Image& msg, DepthImage* image);

}  // namespace asu::ros_common
