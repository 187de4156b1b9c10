#include "asu_recordings/ros/rgbd_player.h"

#include <rosgraph_msgs/Clock.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>

namespace asu::recordings {

RgbdPlayer::RgbdPlayer(ros::NodeHandle nh, PlayerConfig config, PreparedRecording recording)
    : nh_(nh), config_(std::move(config)), rec_(std::move(recording)) {
  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  tf_pub_ = nh_.advertise<tf2_msgs::TFMessage>("/tf", 100);
  depth_pub_ = nh_.advertise<sensor_msgs::Image>("camera/depth/image_raw", 5);
  rgb_pub_ = nh_.advertise<sensor_msgs::Image>("camera/rgb/image_raw", 5);
  depth_info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("camera/depth/camera_info", 5);
  rgb_info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("camera/rgb/camera_info", 5);
  status_pub_ = nh_.advertise<std_msgs::String>("player/status", 1, /*latch=*/true);
}

void RgbdPlayer::publishStatus(const std::string& text) {
  std_msgs::String msg;
  msg.data = text;
  status_pub_.publish(msg);
}

void RgbdPlayer::waitForSubscribers() {
  if (config_.min_subscribers <= 0) return;
  const ros::WallTime deadline =
      ros::WallTime::now() + ros::WallDuration(config_.wait_for_subscribers_s);
  while (ros::ok() && static_cast<int>(depth_pub_.getNumSubscribers()) < config_.min_subscribers) {
    if (ros::WallTime::now() > deadline) {
      ROS_WARN("asu_rgbd_player: %u of %d subscribers of %s after %.0f s: playing anyway",
               depth_pub_.getNumSubscribers(), config_.min_subscribers,
               depth_pub_.getTopic().c_str(), config_.wait_for_subscribers_s);
      return;
    }
    ros::WallDuration(0.05).sleep();
  }
}

void RgbdPlayer::publishClock(double t_s) {
  rosgraph_msgs::Clock msg;
  msg.clock = ros::Time(t_s);
  clock_pub_.publish(msg);
}

void RgbdPlayer::advanceClockTo(double t_s) {
  while (ros::ok() && clock_s_ < t_s) {
    clock_s_ = std::min(clock_s_ + config_.clock_step_s, t_s);
    const ros::WallTime due =
        wall_start_ + ros::WallDuration((clock_s_ - sim_start_s_) / config_.rate);
    const ros::WallDuration wait = due - ros::WallTime::now();
    if (wait > ros::WallDuration(0)) wait.sleep();
    publishClock(clock_s_);
  }
}

void RgbdPlayer::publishFrame(const ros_conv::FrameMessages& m) {
  tf2_msgs::TFMessage tf;
  tf.transforms.push_back(m.T_map_camera);
  tf_pub_.publish(tf);
  depth_info_pub_.publish(m.depth_info);
  rgb_info_pub_.publish(m.rgb_info);
  rgb_pub_.publish(m.rgb);
  depth_pub_.publish(m.depth);
}

PlaybackCounts RgbdPlayer::run() {
  PlaybackCounts counts;
  counts.total = rec_.end - rec_.first;
  waitForSubscribers();
  sim_start_s_ = clock_s_ = rec_.reader->stampS(rec_.first) - config_.lead_in_s;
  wall_start_ = ros::WallTime::now();
  publishClock(clock_s_);
  publishStatus("playing 0/" + std::to_string(counts.total));
  ros::WallTime last_status = wall_start_;
  for (std::size_t i = rec_.first; i < rec_.end && ros::ok(); ++i) {
    RgbdFrame frame;
    ros_conv::FrameMessages msgs;
    Status s = rec_.reader->read(i, &frame);
    if (s.ok() && !frame.has_pose) {
      ++counts.without_pose;
      ROS_WARN_THROTTLE(5.0, "asu_rgbd_player: frame %zu (%s) has no pose: skipped (%zu so far)", i,
                        frame.depth_path.c_str(), counts.without_pose);
      continue;
    }
    if (s.ok()) s = ros_conv::MakeFrameMessages(frame, rec_, config_, &msgs);
    if (!s.ok()) {
      ++counts.unreadable;
      counts.last_error = s.message();
      ROS_ERROR_THROTTLE(2.0, "asu_rgbd_player: frame %zu skipped (%zu so far): %s", i,
                         counts.unreadable, s.message().c_str());
      continue;
    }
    advanceClockTo(frame.stamp_s);
    publishFrame(msgs);
    ++counts.published;
    if (ros::WallTime::now() - last_status > ros::WallDuration(1.0)) {
      last_status = ros::WallTime::now();
      publishStatus("playing " + std::to_string(i + 1 - rec_.first) + "/" +
                    std::to_string(counts.total) + ": " + counts.summary());
    }
  }
  // One clock step past the last frame, so that consumers see its stamp as the past.
  advanceClockTo(clock_s_ + config_.clock_step_s);
  publishStatus("finished: " + counts.summary());
  ROS_INFO("asu_rgbd_player: finished: %s", counts.summary().c_str());
  while (config_.hold_clock_at_end && ros::ok()) advanceClockTo(clock_s_ + config_.clock_step_s);
  return counts;
}

}  // namespace asu::recordings
