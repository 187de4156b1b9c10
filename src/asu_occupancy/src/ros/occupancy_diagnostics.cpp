#include "asu_occupancy/ros/occupancy_diagnostics.h"

#include <numeric>

namespace asu::occupancy {

namespace {

const char* ProblemKey(int i) {
  static constexpr const char* kKeys[kNumFrameProblems] = {
      "rejected/bad_image", "rejected/no_frame_id", "rejected/insert_failed", "dropped/stale_frame",
      "dropped/no_transform"};
  return kKeys[i];
}

}  // namespace

OccupancyDiagnostics::OccupancyDiagnostics(ros::NodeHandle nh, ros::NodeHandle nh_private)
    : updater_(nh, nh_private) {
  updater_.setHardwareID("none");
  updater_.add("insertion", this, &OccupancyDiagnostics::produce);
  // update() itself publishes only every ~diagnostic_period; the timer just polls it.
  timer_ =
      nh.createTimer(ros::Duration(0.1), [this](const ros::TimerEvent&) { updater_.update(); });
}

void OccupancyDiagnostics::frameInserted(double age_ms, double insert_ms) {
  ++frames_inserted_;
  ++period_inserted_;
  age_ms_sum_ += age_ms;
  insert_ms_sum_ += insert_ms;
}

void OccupancyDiagnostics::frameDropped(FrameProblem problem, const std::string& message) {
  ++problems_[static_cast<int>(problem)];
  last_problem_ = message;
}

void OccupancyDiagnostics::produce(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  const ros::Time now = ros::Time::now();
  const double dt_s = last_time_.isZero() || now <= last_time_ ? 0.0 : (now - last_time_).toSec();
  auto rate = [dt_s](std::uint64_t count, std::uint64_t before) {
    return dt_s > 0.0 ? static_cast<double>(count - before) / dt_s : 0.0;
  };
  const std::uint64_t problems =
      std::accumulate(problems_.begin(), problems_.end(), std::uint64_t{0});
  stat.add("rate_hz/frames", rate(frames_received_, last_received_));
  stat.add("rate_hz/inserted", rate(frames_inserted_, last_inserted_));
  const double n = static_cast<double>(period_inserted_);
  stat.add("latency_ms/frame_age", period_inserted_ > 0 ? age_ms_sum_ / n : 0.0);
  stat.add("latency_ms/insert", period_inserted_ > 0 ? insert_ms_sum_ / n : 0.0);
  for (int i = 0; i < kNumFrameProblems; ++i) stat.add(ProblemKey(i), problems_[i]);
  stat.add("frames_inserted", frames_inserted_);

  const std::uint64_t new_problems = problems - last_problems_;
  if (new_problems > 0) {
    stat.summaryf(diagnostic_updater::DiagnosticStatusWrapper::WARN,
                  "%lu frames dropped or rejected since the last status; last: %s",
                  static_cast<unsigned long>(new_problems), last_problem_.c_str());
  } else if (frames_received_ == last_received_) {
    stat.summary(diagnostic_updater::DiagnosticStatusWrapper::WARN, "no frames received");
  } else {
    stat.summary(diagnostic_updater::DiagnosticStatusWrapper::OK, "inserting");
  }
  last_time_ = now;
  last_received_ = frames_received_;
  last_inserted_ = frames_inserted_;
  last_problems_ = problems;
  period_inserted_ = 0;
  age_ms_sum_ = insert_ms_sum_ = 0.0;
}

}  // namespace asu::occupancy
