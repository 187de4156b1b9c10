// Live playback: publishes a prepared recording like a camera driver, in simulated time on /clock
// at `rate` times the recording's speed. Per frame, in this order: /clock at the frame's stamp,
// tf map -> camera, the camera_infos, then the images (a consumer that looks the pose up at the
// image stamp finds it). A frame that cannot be read or has no pose is skipped whole, counted and
// logged (throttled) with the file's name.
#pragma once

#include <ros/ros.h>

#include "asu_recordings/player_config.h"
#include "asu_recordings/ros/frame_msgs.h"

namespace asu::recordings {

class RgbdPlayer {
 public:
  RgbdPlayer(ros::NodeHandle nh, PlayerConfig config, PreparedRecording recording);
  // Plays the frames once, then (hold_clock_at_end) keeps /clock running until shutdown.
  PlaybackCounts run();

 private:
  void waitForSubscribers();
  // Advances /clock in clock_step_s steps to t, paced against the wall clock.
  void advanceClockTo(double t_s);
  void publishClock(double t_s);
  void publishFrame(const ros_conv::FrameMessages& msgs);
  void publishStatus(const std::string& text);

  ros::NodeHandle nh_;
  PlayerConfig config_;
  PreparedRecording rec_;
  ros::Publisher clock_pub_, tf_pub_, depth_pub_, rgb_pub_, depth_info_pub_, rgb_info_pub_,
      status_pub_;
  double sim_start_s_ = 0.0, clock_s_ = 0.0;
  ros::WallTime wall_start_;
};

}  // namespace asu::recordings
