#include "asu_ros_common/ros/frame_diagnostics.h"

#include <numeric>

namespace asu::ros_common {

FrameDiagnostics::FrameDiagnostics(ros::NodeHandle nh, ros::NodeHandle nh_private,
                                   FrameDiagnosticsConfig config, Extra extra)
    : config_(std::move(config)),
      extra_(std::move(extra)),
      updater_(nh, nh_private),
      problems_(config_.problem_keys.size(), 0) {
  updater_.setHardwareID("none");
  updater_.add(config_.task, this, &FrameDiagnostics::produce);
  // update() itself publishes only every ~diagnostic_period; the timer just polls it.
  timer_ =
      nh.createTimer(ros::Duration(0.1), [this](const ros::TimerEvent&) { updater_.update(); });
}

void FrameDiagnostics::frameProcessed(double age_ms, double work_ms) {
  ++frames_processed_;
  ++period_processed_;
  age_ms_sum_ += age_ms;
  work_ms_sum_ += work_ms;
}

void FrameDiagnostics::frameDropped(int problem, const std::string& message) {
  if (problem >= 0 && problem < static_cast<int>(problems_.size())) ++problems_[problem];
  last_problem_ = message;
}

void FrameDiagnostics::produce(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  const ros::Time now = ros::Time::now();
  const double dt_s = last_time_.isZero() || now <= last_time_ ? 0.0 : (now - last_time_).toSec();
  auto rate = [dt_s](std::uint64_t count, std::uint64_t before) {
    return dt_s > 0.0 ? static_cast<double>(count - before) / dt_s : 0.0;
  };
  const std::uint64_t problems =
      std::accumulate(problems_.begin(), problems_.end(), std::uint64_t{0});
  stat.add("rate_hz/frames", rate(frames_received_, last_received_));
  stat.add("rate_hz/" + config_.processed, rate(frames_processed_, last_processed_));
  const double n = static_cast<double>(period_processed_);
  stat.add("latency_ms/frame_age", period_processed_ > 0 ? age_ms_sum_ / n : 0.0);
  stat.add("latency_ms/" + config_.work, period_processed_ > 0 ? work_ms_sum_ / n : 0.0);
  for (std::size_t i = 0; i < problems_.size(); ++i)
    stat.add(config_.problem_keys[i], problems_[i]);
  stat.add("frames_" + config_.processed, frames_processed_);
  const std::string extra_warning = extra_ ? extra_(stat) : std::string();

  const std::uint64_t new_problems = problems - last_problems_;
  if (new_problems > 0) {
    stat.summaryf(diagnostic_updater::DiagnosticStatusWrapper::WARN,
                  "%lu frames dropped or rejected since the last status; last: %s",
                  static_cast<unsigned long>(new_problems), last_problem_.c_str());
  } else if (frames_received_ == last_received_) {
    stat.summary(diagnostic_updater::DiagnosticStatusWrapper::WARN, "no frames received");
  } else if (!extra_warning.empty()) {
    stat.summary(diagnostic_updater::DiagnosticStatusWrapper::WARN, extra_warning);
  } else {
    stat.summary(diagnostic_updater::DiagnosticStatusWrapper::OK, config_.ok_message);
  }
  last_time_ = now;
  last_received_ = frames_received_;
  last_processed_ = frames_processed_;
  last_problems_ = problems;
  period_processed_ = 0;
  age_ms_sum_ = work_ms_sum_ = 0.0;
}

}  // namespace asu::ros_common
