#include "asu_semantic/ros/semantic_diagnostics.h"

namespace asu::semantic {

SemanticDiagnostics::SemanticDiagnostics(ros::NodeHandle nh, ros::NodeHandle nh_private)
    : updater_(nh, nh_private) {
  updater_.setHardwareID("none");
  updater_.add("labelling", this, &SemanticDiagnostics::produce);
  // update() itself publishes only every ~diagnostic_period; the timer just polls it.
  timer_ =
      nh.createTimer(ros::Duration(0.1), [this](const ros::TimerEvent&) { updater_.update(); });
}

void SemanticDiagnostics::setStatus(const asu_msgs::SemanticStatus& status) { status_ = status; }

void SemanticDiagnostics::produce(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  const ros::Time now = ros::Time::now();
  const double dt_s = last_time_.isZero() || now <= last_time_ ? 0.0 : (now - last_time_).toSec();
  auto rate = [dt_s](std::uint64_t count, std::uint64_t before) {
    return dt_s > 0.0 && count >= before ? static_cast<double>(count - before) / dt_s : 0.0;
  };
  const asu_msgs::SemanticStatus& s = status_;
  const std::uint64_t problems = s.rejected_messages + s.rejected_blocks + s.nan_blocks_skipped;
  stat.add("rate_hz/tsdf_messages", rate(s.tsdf_messages, last_messages_));
  stat.add("rate_hz/updates", rate(s.update_count, last_updates_));
  stat.add("latency_ms/update", s.total_ms);
  stat.add("latency_ms/input_to_labels", s.latency_ms);
  stat.add("latency_ms/per_fused_frame", s.ms_per_fused_frame);
  stat.add("rejected/messages", s.rejected_messages);
  stat.add("rejected/blocks", s.rejected_blocks);
  stat.add("dropped/nan_blocks", s.nan_blocks_skipped);
  stat.add("blocks", s.blocks_total);
  stat.add("blocks_pending", s.blocks_pending);
  stat.add("changes_gated", s.changes_gated_total);
  stat.add("surface_voxels", s.surface_voxels);
  stat.add("objects", s.num_objects);
  if (problems > last_problems_) {
    stat.summaryf(diagnostic_updater::DiagnosticStatusWrapper::WARN,
                  "%lu TSDF messages or blocks rejected since the last status",
                  static_cast<unsigned long>(problems - last_problems_));
  } else if (s.tsdf_messages == last_messages_) {
    stat.summary(diagnostic_updater::DiagnosticStatusWrapper::WARN, "no TSDF blocks received");
  } else if (s.blocks_pending > 0) {
    stat.summary(diagnostic_updater::DiagnosticStatusWrapper::OK,
                 "labelling (behind: blocks pending)");
  } else {
    stat.summary(diagnostic_updater::DiagnosticStatusWrapper::OK, "labelling");
  }
  last_time_ = now;
  last_messages_ = s.tsdf_messages;
  last_updates_ = s.update_count;
  last_problems_ = problems;
}

}  // namespace asu::semantic
