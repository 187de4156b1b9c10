// A recorded frame as the messages a camera driver would publish (REP-118 depth, rgb8 colour,
// camera_info for both, the camera pose in the map). The decoders of these messages live with
// their consumers (asu_fusion, asu_occupancy); these are the encoders.
#pragma once

#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <string>

#include "asu_core/status.h"
#include "asu_recordings/player_config.h"

namespace asu::recordings::ros_conv {

// CV_32FC1 metres (NaN = none) as "32FC1" (copied) or "16UC1" (millimetres rounded, 0 = none
// or out of the 16-bit range).
Status ToDepthImageMsg(const cv::Mat& depth_m, const std::string& encoding,
                       sensor_msgs::Image* msg);
// CV_8UC3 R G B as "rgb8".
Status ToRgbImageMsg(const cv::Mat& rgb, sensor_msgs::Image* msg);

struct FrameMessages {
  sensor_msgs::Image depth, rgb;
  sensor_msgs::CameraInfo depth_info, rgb_info;
  geometry_msgs::TransformStamped T_map_camera;  // map_frame -> camera_frame
};

// Every header: the frame's stamp; images and infos in camera_frame. The frame must have a pose.
Status MakeFrameMessages(const RgbdFrame& frame, const PreparedRecording& recording,
                         const PlayerConfig& config, FrameMessages* msgs);

}  // namespace asu::recordings::ros_conv
