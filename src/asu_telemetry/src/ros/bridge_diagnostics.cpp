#include "asu_telemetry/ros/bridge_diagnostics.h"

#include "asu_telemetry/health_keys.h"

namespace asu::telemetry {

const char* BridgeProblemKey(BridgeProblem p) {
  switch (p) {
    case BridgeProblem::kNonFinitePose:
      return "rejected/non_finite_pose";
    case BridgeProblem::kNonFiniteNbv:
      return "rejected/non_finite_nbv";
    case BridgeProblem::kNonFinitePath:
      return "rejected/non_finite_path";
    case BridgeProblem::kPlannerStageMismatch:
      return "rejected/planner_stage_mismatch";
    case BridgeProblem::kBadDiagnosticStatus:
      return "rejected/bad_diagnostic_status";
    case BridgeProblem::kBadGrid:
      return "rejected/bad_grid";
    case BridgeProblem::kNoTransform:
      return "dropped/no_transform";
    case BridgeProblem::kBadRefereeScore:
      return "rejected/bad_referee_score";
  }
  return "rejected/unknown";
}

BridgeDiagnostics::BridgeDiagnostics(ros::NodeHandle nh, ros::NodeHandle nh_private,
                                     const TelemetryPublisher* publisher)
    : updater_(nh, nh_private), publisher_(publisher) {
  updater_.setHardwareID("none");
  updater_.add("lcm bridge", this, &BridgeDiagnostics::produce);
}

void BridgeDiagnostics::produce(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  const ros::Time now = ros::Time::now();
  const double dt_s = last_time_.isZero() || now <= last_time_ ? 0.0 : (now - last_time_).toSec();
  stat.add("rate_hz/ros_inputs",
           dt_s > 0.0 ? static_cast<double>(inputs_ - last_inputs_) / dt_s : 0.0);
  std::uint64_t rejected = 0, failed = 0;
  for (int i = 0; i < kNumBridgeProblems; ++i) {
    const auto p = static_cast<BridgeProblem>(i);
    stat.add(BridgeProblemKey(p), problems_[i]);
    if (p != BridgeProblem::kNoTransform) rejected += problems_[i];
  }
  for (const auto& [channel, c] : publisher_->counters()) failed += c.failed;
  stat.add("dropped/lcm_send_failed", failed);
  const LcmLink& link = publisher_->link();
  stat.add("lcm_url", link.url());
  stat.add("lcm", link.up() ? "up" : "down");
  stat.add("lcm_attempts", link.attempts());
  stat.add("empty_diagnostic_arrays", empty_arrays_);
  for (const auto& [channel, c] : publisher_->counters()) {
    stat.add("sent/" + channel, c.sent);
    stat.add("replaced/" + channel, c.replaced);
  }

  if (!link.up()) {
    stat.summaryf(diagnostic_updater::DiagnosticStatusWrapper::ERROR,
                  "LCM down, retrying every %.1f s (the ROS side keeps running): %s",
                  publisher_->config().retry_period_s, link.error().c_str());
  } else if (rejected > last_rejected_) {
    stat.summaryf(diagnostic_updater::DiagnosticStatusWrapper::WARN,
                  "%lu malformed ROS messages rejected since the last status",
                  static_cast<unsigned long>(rejected - last_rejected_));
  } else {
    stat.summaryf(diagnostic_updater::DiagnosticStatusWrapper::OK, "mirroring to %s",
                  link.url().c_str());
  }
  last_time_ = now;
  last_inputs_ = inputs_;
  last_rejected_ = rejected;
}

}  // namespace asu::telemetry
