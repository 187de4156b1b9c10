// report.md (report_writer.h).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "asu_core/class_catalog.h"
#include "asu_telemetry/health_keys.h"
#include "asu_telemetry/report_writer.h"
#include "asu_telemetry/text_format.h"

namespace asu::telemetry {

namespace {

std::string Counts(const std::vector<NamedCount>& counts) {
  std::string s;
  for (const NamedCount& c : counts) {
    if (c.count > 0) s += (s.empty() ? "" : ", ") + c.name + " " + std::to_string(c.count);
  }
  return s.empty() ? "0" : s;
}

void SummarySection(const RunFigures& f, std::ostringstream& md) {
  md << "## Summary\n\n| figure | value |\n|---|---|\n";
  md << StrFormat("| simulated time | %.1f s (%.1f to %.1f s) |\n", f.sim_duration_s, f.sim_start_s,
                  f.sim_end_s);
  md << StrFormat("| log time (wall) | %.1f s, %llu messages |\n", f.log_duration_s,
                  static_cast<unsigned long long>(f.events));
  md << StrFormat("| distance travelled | %.2f m (%s) |\n", f.distance_m,
                  f.distance_source.c_str());
  if (f.ground_truth_distance_m >= 0.0) {
    md << StrFormat("| distance, ground truth | %.2f m |\n", f.ground_truth_distance_m);
  }
  if (f.pose_jumps_skipped > 0) {
    md << StrFormat("| pose jumps skipped (> %.1f m) | %d |\n", kMaxPoseStepM,
                    f.pose_jumps_skipped);
  }
  if (f.has_referee) {
    const RefereeScore& r = f.referee;
    md << StrFormat(
        "| observed (referee) | %.1f %% of the %lld observable ground-truth surface voxels |\n",
        100.0 * r.observed_fraction, static_cast<long long>(r.gt_voxels));
    md << StrFormat("| labelled correctly (referee) | %.1f %% of them |\n",
                    100.0 * r.correct_fraction);
    md << StrFormat("| voxel accuracy (referee) | %.1f %% of the observed voxels |\n",
                    100.0 * r.voxel_accuracy);
    md << StrFormat("| objects identified (referee) | %d of %d |\n", r.objects_identified,
                    r.objects_total);
    md << StrFormat("| distance, referee | %.2f m |\n", r.distance_m);
  } else {
    md << "| referee | no ASU_REFEREE messages in the log: no score against the ground truth |\n";
  }
  if (f.has_planner) {
    md << "| planner end state | " << f.final_state
       << (f.final_reason.empty() ? "" : ": " + f.final_reason) << " |\n";
    md << StrFormat("| known volume (planner) | %.1f %% of the planner's bounding box |\n",
                    100.0 * f.final_known_volume_fraction);
    md << StrFormat("| remaining information (planner) | %.1f nats |\n",
                    f.final_remaining_information_nats);
    md << StrFormat("| next best views | %d reached of %d chosen (%d distinct on ASU_NBV) |\n",
                    f.nbv_reached, f.nbv_targets, f.nbvs_logged);
  } else {
    md << "| planner | no ASU_PLANNER messages in the log |\n";
  }
  md << StrFormat("| collisions | %lld |\n", static_cast<long long>(f.collisions));
  if (f.has_fusion) {
    md << StrFormat("| TSDF | %d blocks, %lld frames integrated, %lld dropped |\n", f.fusion_blocks,
                    static_cast<long long>(f.fusion_frames),
                    static_cast<long long>(f.fusion_dropped));
  } else {
    md << "| TSDF | no ASU_FUSION messages in the log |\n";
  }
  if (f.has_occupancy) {
    md << StrFormat("| occupancy | %lld occupied, %lld free, %lld frontier voxels; %.1f nats |\n",
                    static_cast<long long>(f.occupied_voxels),
                    static_cast<long long>(f.free_voxels),
                    static_cast<long long>(f.frontier_voxels), f.occupancy_entropy_nats);
  } else {
    md << "| occupancy | no ASU_OCCUPANCY messages in the log |\n";
  }
  if (f.has_semantic) {
    md << StrFormat("| semantic | %lld labelled voxels, %d objects; %.1f nats |\n",
                    static_cast<long long>(f.labelled_voxels), f.objects, f.semantic_entropy_nats);
  } else {
    md << "| semantic | no ASU_SEMANTIC messages in the log |\n";
  }
  if (f.undecodable > 0) {
    md << StrFormat("| undecodable messages | %llu |\n",
                    static_cast<unsigned long long>(f.undecodable));
  }
  md << "\n";
}

// What the progress figures are, so that no one reads the planner's own estimates as the score.
void Definitions(const RunFigures& f, std::ostringstream& md) {
  md << "## What the progress figures are\n\n";
  if (f.has_referee) {
    md << StrFormat(
        "The run's progress is the referee's (ASU_REFEREE, %d scores from asu_sim_referee): the "
        "semantic map judged against the simulator's ground truth. *Observed*: the observable "
        "ground-truth surface voxels with a labelled surface voxel at or next to them. *Labelled "
        "correctly*: of all of them, those labelled with their true class. *Voxel accuracy*: "
        "correct over observed (the segmentation's accuracy). *Objects identified*: "
        "ground-truth instances with at least half of their voxels labelled correctly.\n\n",
        f.referee_samples);
  } else {
    md << "No ASU_REFEREE in the log (no simulator referee, e.g. a real robot): there is no score "
          "against the ground truth, and the planner's figures below are its own estimates, not "
          "the run's progress.\n\n";
  }
  md << "The planner's own figures (ASU_PLANNER) are inputs of its decisions, not a score. *Known "
        "volume*: the voxels its map knows (free or occupied) over the volume of the mapped "
        "floor's bounding box between its height limits; free space counts, and the box holds "
        "volume no camera can see, so it is not the share of the scene that was seen. "
        "*Remaining information*: the entropy it still expects to remove (occupancy and "
        "semantic entropy of the known voxels, weighted, plus a frontier term, nats); it rises "
        "while the map grows (new voxels arrive uncertain) and falls as views settle them.\n\n";
}

void Classes(const RunFigures& f, std::ostringstream& md) {
  double total = 0.0;
  for (int n : f.voxels_per_class) total += n;
  if (total <= 0.0) return;
  md << "## Labelled voxels per class (at the end)\n\n| class | voxels | share "
        "|\n|---|---:|---:|\n";
  for (size_t i = 0; i < f.voxels_per_class.size(); ++i) {
    if (f.voxels_per_class[i] == 0) continue;
    md << StrFormat("| %s | %d | %.1f %% |\n", ClassName(static_cast<ClassId>(i)),
                    f.voxels_per_class[i], 100.0 * f.voxels_per_class[i] / total);
  }
  md << "\n";
}

void Stages(const RunFigures& f, std::ostringstream& md) {
  md << "## Time per stage\n\n";
  if (f.stages.empty()) {
    md << "No stage times in the log.\n\n";
    return;
  }
  md << "Planner stages from ASU_PLANNER (one sample per planning cycle), mapping stages from the "
        "nodes' status messages (one sample per status).\n\n"
        "| stage | samples | median ms | p95 ms | max ms |\n|---|---:|---:|---:|---:|\n";
  for (const StageFigures& s : f.stages) {
    md << StrFormat("| %s | %zu | %.2f | %.2f | %.2f |\n", s.name.c_str(), s.ms.count, s.ms.median,
                    s.ms.p95, s.ms.max);
  }
  md << "\n";
}

void Health(const RunFigures& f, std::ostringstream& md) {
  md << "## Node health (ASU_HEALTH, from /diagnostics)\n\n";
  if (f.health.empty()) {
    md << "No health reports in the log.\n\n";
    return;
  }
  md << "| status | reports | longest gap s | worst | WARN / ERROR reports | dropped | rejected | "
        "last message |\n|---|---:|---:|---|---:|---|---|---|\n";
  for (const HealthFigures& h : f.health) {
    md << StrFormat("| %s | %llu | %.1f | %s | %llu / %llu | %s | %s | %s |\n", h.name.c_str(),
                    static_cast<unsigned long long>(h.reports), h.max_gap_s,
                    HealthLevelName(h.worst), static_cast<unsigned long long>(h.warn_reports),
                    static_cast<unsigned long long>(h.error_reports), Counts(h.dropped).c_str(),
                    Counts(h.rejected).c_str(), h.last_message.c_str());
  }
  md << "\nInput rates and latencies over the reports (median / max):\n\n"
        "| status | rates (Hz) | latencies (ms) |\n|---|---|---|\n";
  for (const HealthFigures& h : f.health) {
    std::string rates, latencies;
    for (const auto& [name, s] : h.rates_hz) {
      rates +=
          StrFormat("%s%s %.1f / %.1f", rates.empty() ? "" : ", ", name.c_str(), s.median, s.max);
    }
    for (const auto& [name, s] : h.latencies_ms) {
      latencies += StrFormat("%s%s %.1f / %.1f", latencies.empty() ? "" : ", ", name.c_str(),
                             s.median, s.max);
    }
    md << "| " << h.name << " | " << (rates.empty() ? "-" : rates) << " | "
       << (latencies.empty() ? "-" : latencies) << " |\n";
  }
  md << "\n";
}

void Channels(const RunFigures& f, std::ostringstream& md) {
  md << "## LCM channels: rates and gaps\n\n"
        "Times are the logger's receive clock. A gap is an interval longer than max(1 s, 5 x the "
        "channel's median positive interval).\n\n"
        "| channel | type | messages | mean rate Hz | longest gap s | at log s | gaps |\n"
        "|---|---|---:|---:|---:|---:|---:|\n";
  for (const ChannelFigures& c : f.channels) {
    md << StrFormat("| %s | %s | %llu | %.2f | %.2f | %.1f | %d |\n", c.name.c_str(),
                    c.type.c_str(), static_cast<unsigned long long>(c.messages), c.rate_hz,
                    c.max_gap_s, c.max_gap_at_s, c.gaps);
  }
  md << "\n";
}

void Bag(const ReportInputs& in, std::ostringstream& md) {
  if (in.bag_path.empty()) return;
  md << "## ROS bag: " << in.bag_path << "\n\n";
  const nlohmann::json& b = in.bag_summary;
  if (b.is_null() || !b.contains("topics")) {
    md << "Not read: " << (in.plot_error.empty() ? "no summary from the plotter" : in.plot_error)
       << "\n\n";
    return;
  }
  md << StrFormat("Bag time %.1f s, %lld messages.\n\n", b.value("duration_s", 0.0),
                  static_cast<long long>(b.value("messages", 0)));
  md << "| topic | type | messages | mean rate Hz | longest gap s | at bag s |\n"
        "|---|---|---:|---:|---:|---:|\n";
  for (const auto& t : b["topics"]) {
    md << StrFormat("| %s | %s | %lld | %.2f | %.2f | %.1f |\n",
                    t.value("topic", std::string()).c_str(), t.value("type", std::string()).c_str(),
                    static_cast<long long>(t.value("messages", 0)), t.value("rate_hz", 0.0),
                    t.value("max_gap_s", 0.0), t.value("max_gap_at_s", 0.0));
  }
  md << "\n";
}

void Plots(const ReportInputs& in, std::ostringstream& md) {
  md << "## Plots\n\n";
  if (!in.plot_error.empty()) md << "Plots incomplete: " << in.plot_error << "\n\n";
  for (const std::string& png : in.plots) md << "![" << png << "](" << png << ")\n\n";
}

}  // namespace

std::string ReportMarkdown(const RunFigures& f, const ReportInputs& in) {
  std::ostringstream md;
  md << "# ASU run report\n\nLCM log: `" << in.log_path << "`";
  if (!in.bag_path.empty()) md << ", rosbag: `" << in.bag_path << "`";
  md << ". Written by `asu_report`; the figures are also in `report.json`.\n\n";
  SummarySection(f, md);
  Definitions(f, md);
  Classes(f, md);
  Stages(f, md);
  Health(f, md);
  Channels(f, md);
  Bag(in, md);
  Plots(in, md);
  return md.str();
}

}  // namespace asu::telemetry
