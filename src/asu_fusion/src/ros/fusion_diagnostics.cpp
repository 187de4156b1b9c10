#include "asu_fusion/ros/fusion_diagnostics.h"

#include <numeric>

namespace asu::fusion {

namespace {

const char* ProblemKey(int i) {
  static constexpr const char* kKeys[kNumFrameProblems] = {
      "rejected/bad_camera_info", "rejected/size_mismatch",      "rejected/bad_encoding",
      "rejected/no_valid_depth",  "rejected/integration_failed", "dropped/no_transform"};
  return kKeys[i];
}

}  // namespace

FusionDiagnostics::FusionDiagnostics(ros::NodeHandle nh, ros::NodeHandle nh_private)
    : updater_(nh, nh_private) {
  updater_.setHardwareID("none");
  updater_.add("integration", this, &FusionDiagnostics::produce);
  // update() itself publishes only every ~diagnostic_period; the timer just polls it.
  timer_ =
      nh.createTimer(ros::Duration(0.1), [this](const ros::TimerEvent&) { updater_.update(); });
}

void FusionDiagnostics::frameIntegrated(double age_ms, double integrate_ms) {
  ++frames_integrated_;
  ++period_integrated_;
  age_ms_sum_ += age_ms;
  integrate_ms_sum_ += integrate_ms;
}

void FusionDiagnostics::frameDropped(FrameProblem problem, const std::string& message) {
  ++problems_[static_cast<int>(problem)];
  last_problem_ = message;
}

void FusionDiagnostics::setBlocks(std::size_t num_blocks, std::size_t max_blocks) {
  num_blocks_ = num_blocks;
  max_blocks_ = max_blocks;
}

void FusionDiagnostics::produce(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  const ros::Time now = ros::Time::now();
  const double dt_s = last_time_.isZero() || now <= last_time_ ? 0.0 : (now - last_time_).toSec();
  auto rate = [dt_s](std::uint64_t count, std::uint64_t before) {
    return dt_s > 0.0 ? static_cast<double>(count - before) / dt_s : 0.0;
  };
  const std::uint64_t problems =
      std::accumulate(problems_.begin(), problems_.end(), std::uint64_t{0});
  stat.add("rate_hz/frames", rate(frames_received_, last_received_));
  stat.add("rate_hz/integrated", rate(frames_integrated_, last_integrated_));
  const double n = static_cast<double>(period_integrated_);
  stat.add("latency_ms/frame_age", period_integrated_ > 0 ? age_ms_sum_ / n : 0.0);
  stat.add("latency_ms/integrate", period_integrated_ > 0 ? integrate_ms_sum_ / n : 0.0);
  for (int i = 0; i < kNumFrameProblems; ++i) stat.add(ProblemKey(i), problems_[i]);
  stat.add("frames_integrated", frames_integrated_);
  stat.add("blocks", num_blocks_);
  stat.add("max_blocks", max_blocks_);

  const std::uint64_t new_problems = problems - last_problems_;
  if (new_problems > 0) {
    stat.summaryf(diagnostic_updater::DiagnosticStatusWrapper::WARN,
                  "%lu frames dropped or rejected since the last status; last: %s",
                  static_cast<unsigned long>(new_problems), last_problem_.c_str());
  } else if (frames_received_ == last_received_) {
    stat.summary(diagnostic_updater::DiagnosticStatusWrapper::WARN, "no frames received");
  } else if (max_blocks_ > 0 && num_blocks_ >= max_blocks_) {
    stat.summary(diagnostic_updater::DiagnosticStatusWrapper::WARN,
                 "volume full (~max_blocks): new blocks are refused");
  } else {
    stat.summary(diagnostic_updater::DiagnosticStatusWrapper::OK, "integrating");
  }
  last_time_ = now;
  last_received_ = frames_received_;
  last_integrated_ = frames_integrated_;
  last_problems_ = problems;
  period_integrated_ = 0;
  age_ms_sum_ = integrate_ms_sum_ = 0.0;
}

}  // namespace asu::fusion
