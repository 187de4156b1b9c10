#include "asu_recordings/ros/frame_msgs.h"

#include <cmath>
#include <cstring>

#include "asu_ros_common/ros/conversions.h"

namespace asu::recordings::ros_conv {

Status ToDepthImageMsg(const cv::Mat& depth_m, const std::string& encoding,
                       sensor_msgs::Image* msg) {
  if (depth_m.type() != CV_32FC1) return Status::Error("depth image must be CV_32FC1");
  msg->height = depth_m.rows;
  msg->width = depth_m.cols;
  msg->is_bigendian = 0;
  if (encoding == "32FC1") {
    msg->encoding = "32FC1";
    msg->step = depth_m.cols * 4;
    msg->data.resize(static_cast<std::size_t>(msg->step) * depth_m.rows);
    for (int r = 0; r < depth_m.rows; ++r) {
      std::memcpy(&msg->data[r * msg->step], depth_m.ptr<float>(r), msg->step);
    }
  } else if (encoding == "16UC1") {
    msg->encoding = "16UC1";
    msg->step = depth_m.cols * 2;
    msg->data.resize(static_cast<std::size_t>(msg->step) * depth_m.rows);
    for (int r = 0; r < depth_m.rows; ++r) {
      const float* in = depth_m.ptr<float>(r);
      for (int c = 0; c < depth_m.cols; ++c) {
        const double mm = std::round(static_cast<double>(in[c]) * 1000.0);
        const std::uint16_t v =
            (std::isfinite(mm) && mm > 0.0 && mm <= 65535.0) ? static_cast<std::uint16_t>(mm) : 0;
        std::memcpy(&msg->data[r * msg->step + 2 * c], &v, 2);
      }
    }
  } else {
    return Status::Error("depth encoding must be 32FC1 or 16UC1, not " + encoding);
  }
  return Status::Ok();
}

Status ToRgbImageMsg(const cv::Mat& rgb, sensor_msgs::Image* msg) {
  if (rgb.type() != CV_8UC3) return Status::Error("colour image must be CV_8UC3");
  msg->height = rgb.rows;
  msg->width = rgb.cols;
  msg->encoding = "rgb8";
  msg->is_bigendian = 0;
  msg->step = rgb.cols * 3;
  msg->data.resize(static_cast<std::size_t>(msg->step) * rgb.rows);
  for (int r = 0; r < rgb.rows; ++r) std::memcpy(&msg->data[r * msg->step], rgb.ptr(r), msg->step);
  return Status::Ok();
}

Status MakeFrameMessages(const RgbdFrame& frame, const PreparedRecording& recording,
                         const PlayerConfig& config, FrameMessages* msgs) {
  if (!frame.has_pose) return Status::Error("frame has no pose");
  if (frame.depth_m.cols != recording.camera.width_px ||
      frame.depth_m.rows != recording.camera.height_px) {
    return Status::Error("depth image " + frame.depth_path + " is " +
                         std::to_string(frame.depth_m.cols) + "x" +
                         std::to_string(frame.depth_m.rows) + ", the recording's first frame " +
                         std::to_string(recording.camera.width_px) + "x" +
                         std::to_string(recording.camera.height_px));
  }
  FrameMessages m;
  if (Status s = ToDepthImageMsg(frame.depth_m, config.depth_encoding, &m.depth); !s.ok()) return s;
  if (Status s = ToRgbImageMsg(frame.rgb, &m.rgb); !s.ok()) return s;
  ros_common::ToCameraInfo(recording.camera, &m.depth_info);
  const ros::Time stamp(frame.stamp_s);
  for (std_msgs::Header* h : {&m.depth.header, &m.rgb.header, &m.depth_info.header}) {
    h->stamp = stamp;
    h->frame_id = config.camera_frame;
  }
  m.rgb_info = m.depth_info;
  m.T_map_camera.header.stamp = stamp;
  m.T_map_camera.header.frame_id = config.map_frame;
  m.T_map_camera.child_frame_id = config.camera_frame;
  m.T_map_camera.transform =
      ros_common::ToTransformMsg(recording.T_map_world * frame.T_world_camera);
  *msgs = std::move(m);
  return Status::Ok();
}

}  // namespace asu::recordings::ros_conv
