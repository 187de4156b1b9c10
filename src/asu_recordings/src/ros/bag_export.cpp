#include "asu_recordings/ros/bag_export.h"

#include <rosbag/bag.h>
#include <tf2_msgs/TFMessage.h>

#include <cstdio>
#include <iostream>

#include "asu_recordings/ros/frame_msgs.h"

namespace asu::recordings {

Status WriteRecordingBag(const PlayerConfig& config, const PreparedRecording& rec,
                         const std::string& path, PlaybackCounts* counts) {
  *counts = PlaybackCounts();
  counts->total = rec.end - rec.first;
  const std::string tmp = path + ".tmp";
  try {
    rosbag::Bag bag;
    bag.open(tmp, rosbag::bagmode::Write);
    bag.setCompression(rosbag::compression::LZ4);  // depth and colour shrink; rosbag play reads it
    for (std::size_t i = rec.first; i < rec.end; ++i) {
      RgbdFrame frame;
      ros_conv::FrameMessages m;
      Status s = rec.reader->read(i, &frame);
      if (s.ok() && !frame.has_pose) {
        ++counts->without_pose;
        continue;
      }
      if (s.ok()) s = ros_conv::MakeFrameMessages(frame, rec, config, &m);
      if (!s.ok()) {
        ++counts->unreadable;
        counts->last_error = s.message();
        std::cerr << "asu_rgbd_player: frame " << i << " skipped: " << s.message() << "\n";
        continue;
      }
      const ros::Time t = m.depth.header.stamp;
      tf2_msgs::TFMessage tf;
      tf.transforms.push_back(m.T_map_camera);
      bag.write("/tf", t, tf);
      bag.write("/camera/depth/camera_info", t, m.depth_info);
      bag.write("/camera/rgb/camera_info", t, m.rgb_info);
      bag.write("/camera/rgb/image_raw", t, m.rgb);
      bag.write("/camera/depth/image_raw", t, m.depth);
      ++counts->published;
    }
    bag.close();
  } catch (const std::exception& e) {
    std::remove(tmp.c_str());
    return Status::Error("cannot write the bag " + tmp + ": " + e.what());
  }
  if (counts->published == 0) {
    std::remove(tmp.c_str());
    return Status::Error("no frame could be written: " + counts->summary());
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    return Status::Error("cannot rename " + tmp + " to " + path);
  }
  return Status::Ok();
}

}  // namespace asu::recordings
