#include "asu_sim/ros/sim_diagnostics.h"

namespace asu::sim {

SimDiagnostics::SimDiagnostics(ros::NodeHandle nh, ros::NodeHandle nh_private,
                               double requested_real_time_factor)
    : updater_(nh, nh_private),
      requested_rtf_(requested_real_time_factor),
      last_wall_(std::chrono::steady_clock::now()) {
  updater_.setHardwareID("none");
  updater_.add("simulator", this, &SimDiagnostics::produce);
}

void SimDiagnostics::collision(const std::string& object_name, std::uint32_t total) {
  collisions_ = total;
  last_collision_ = object_name;
}

void SimDiagnostics::stepDone(double step_ms, double sim_time_s, bool camera_frame) {
  step_ms_sum_ += step_ms;
  ++period_steps_;
  sim_time_s_ = sim_time_s;
  if (camera_frame) ++camera_frames_;
  updater_.update();
}

void SimDiagnostics::produce(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  // Rates in simulated time, the clock of every stamp the simulator publishes.
  const auto wall = std::chrono::steady_clock::now();
  const double dt_s = sim_time_s_ > last_sim_time_s_ ? sim_time_s_ - last_sim_time_s_ : 0.0;
  const double wall_s = std::chrono::duration<double>(wall - last_wall_).count();
  auto rate = [dt_s](std::uint64_t count, std::uint64_t before) {
    return dt_s > 0.0 ? static_cast<double>(count - before) / dt_s : 0.0;
  };
  const double rtf = wall_s > 0.0 ? (sim_time_s_ - last_sim_time_s_) / wall_s : 0.0;
  stat.add("rate_hz/cmd_vel", rate(cmd_vel_, last_cmd_vel_));
  stat.add("rate_hz/pan_cmd", rate(pan_cmd_, last_pan_cmd_));
  stat.add("latency_ms/step", period_steps_ > 0 ? step_ms_sum_ / period_steps_ : 0.0);
  stat.add("rejected/non_finite_cmd_vel", rejected_cmd_vel_);
  stat.add("rejected/non_finite_pan_cmd", rejected_pan_cmd_);
  stat.add("clamped_cmd_vel", clamped_cmd_vel_);
  stat.add("camera_frame_rate_hz", rate(camera_frames_, last_camera_frames_));
  stat.add("real_time_factor", rtf);
  stat.add("sim_time_s", sim_time_s_);
  stat.add("collisions", collisions_);

  const std::uint64_t rejected = rejected_cmd_vel_ + rejected_pan_cmd_;
  if (rejected > last_rejected_) {
    stat.summaryf(diagnostic_updater::DiagnosticStatusWrapper::WARN,
                  "%lu non-finite commands ignored since the last status",
                  static_cast<unsigned long>(rejected - last_rejected_));
  } else if (collisions_ > last_collisions_) {
    stat.summaryf(diagnostic_updater::DiagnosticStatusWrapper::WARN,
                  "collision with %s (%lu so far)", last_collision_.c_str(),
                  static_cast<unsigned long>(collisions_));
  } else if (requested_rtf_ > 0.0) {
    stat.summaryf(diagnostic_updater::DiagnosticStatusWrapper::OK,
                  "simulating at %.2fx real time (%.2fx requested)", rtf, requested_rtf_);
  } else {
    stat.summaryf(diagnostic_updater::DiagnosticStatusWrapper::OK,
                  "simulating at %.2fx real time (as fast as possible)", rtf);
  }
  last_wall_ = wall;
  last_sim_time_s_ = sim_time_s_;
  last_cmd_vel_ = cmd_vel_;
  last_pan_cmd_ = pan_cmd_;
  last_camera_frames_ = camera_frames_;
  last_rejected_ = rejected;
  last_collisions_ = collisions_;
  step_ms_sum_ = 0.0;
  period_steps_ = 0;
}

}  // namespace asu::sim
