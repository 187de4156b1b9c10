#include "asu_telemetry/dashboard.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <vector>

#include "asu_core/class_catalog.h"
#include "asu_telemetry/health_keys.h"
#include "asu_telemetry/text_format.h"

namespace asu::telemetry {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

class Painter {
 public:
  explicit Painter(bool color) : color_(color) {}
  std::string paint(const std::string& text, const char* code) const {
    return color_ ? std::string("\x1b[") + code + "m" + text + "\x1b[0m" : text;
  }
  std::string bold(const std::string& t) const { return paint(t, "1"); }
  std::string dim(const std::string& t) const { return paint(t, "2"); }
  std::string level(HealthLevel l) const {
    const std::string name = StrFormat("%-5s", HealthLevelName(l));
    switch (l) {
      case HealthLevel::kOk:
        return paint(name, "32");
      case HealthLevel::kWarn:
        return paint(name, "33");
      case HealthLevel::kError:
        return paint(name, "31;1");
      case HealthLevel::kStale:
        return paint(name, "35");
    }
    return name;
  }

 private:
  bool color_;
};

// Cuts a line to width visible columns; ANSI sequences take no column.
std::string CutToWidth(const std::string& line, int width, bool color) {
  if (width <= 0) return line;
  std::string out;
  int visible = 0;
  for (size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\x1b') {
      const size_t end = line.find('m', i);
      if (end == std::string::npos) break;
      out += line.substr(i, end - i + 1);
      i = end;
      continue;
    }
    if (visible == width) {
      if (color) out += "\x1b[0m";
      return out;
    }
    // UTF-8 continuation bytes share the column of their lead byte.
    if ((static_cast<unsigned char>(line[i]) & 0xC0) != 0x80) ++visible;
    out += line[i];
  }
  return out;
}

std::string Age(const Painter& p, double age_s, double stale_after_s) {
  if (age_s > stale_after_s) return p.paint(StrFormat("  STALE %.0f s", age_s), "33");
  return p.dim(StrFormat("  (%.1f s ago)", age_s));
}

std::string Label(const char* name) { return StrFormat("%-10s", name); }

std::string PoseText(const RobotPose& r) {
  std::string s =
      StrFormat("x %7.2f m  y %7.2f m  yaw %6.1f deg", r.x_m, r.y_m, r.yaw_rad * kRadToDeg);
  // + 0.0 turns a negative zero into "0.0" rather than "-0.0".
  if (std::isfinite(r.pan_rad)) s += StrFormat("  pan %6.1f deg", r.pan_rad * kRadToDeg + 0.0);
  return s;
}

void PoseLines(const TelemetryState& st, double now_s, const DashboardOptions& o, const Painter& p,
               std::vector<std::string>* lines) {
  if (!st.pose && !st.ground_truth && !st.odom) {
    lines->push_back(Label("pose") + p.dim("no data (ASU_POSE, ASU_ODOM, ASU_GROUND_TRUTH)"));
    return;
  }
  if (st.pose) {
    lines->push_back(Label("pose") + PoseText(st.pose->value) +
                     StrFormat("  sim %.2f s", st.pose->value.stamp_s) +
                     Age(p, now_s - st.pose->received_s, o.stale_after_s));
  }
  std::string extra;
  if (st.ground_truth) extra += "truth " + PoseText(st.ground_truth->value) + "   ";
  if (st.odom)
    extra += StrFormat("odom x %.2f y %.2f (%.2f m/s, %.2f rad/s)", st.odom->value.x_m,
                       st.odom->value.y_m, st.odom->value.linear_mps, st.odom->value.angular_radps);
  if (!extra.empty()) lines->push_back(Label("") + extra);
}

void PlannerLines(const TelemetryState& st, double now_s, const DashboardOptions& o,
                  const Painter& p, std::vector<std::string>* lines) {
  if (!st.planner) {
    lines->push_back(Label("planner") + p.dim("no data (ASU_PLANNER: is the planner running?)"));
    return;
  }
  const PlannerStatus& s = st.planner->value;
  std::string line =
      Label("planner") + p.bold(StrFormat("%-12s", s.state.c_str())) +
      StrFormat("remaining information %.1f nats  known volume %.1f %%  NBV %d reached / %d chosen",
                s.total_entropy_nats, 100.0 * s.coverage_fraction, s.nbv_reached, s.nbv_targets);
  if (!s.reason.empty()) line += "  (" + s.reason + ")";
  lines->push_back(line + Age(p, now_s - st.planner->received_s, o.stale_after_s));
  if (!s.stages.empty()) {
    std::string stages;
    double total_ms = 0.0;
    for (const StageTime& t : s.stages) {
      stages += StrFormat("%s %.1f ms  ", t.name.c_str(), t.ms);
      total_ms += t.ms;
    }
    lines->push_back(Label("stages") + stages + p.dim(StrFormat("(total %.1f ms)", total_ms)));
  }
  std::string target;
  if (st.nbv) {
    target += StrFormat("NBV x %.2f y %.2f yaw %.1f deg   ", st.nbv->value.x_m, st.nbv->value.y_m,
                        st.nbv->value.yaw_rad * kRadToDeg);
  }
  if (st.path) {
    target +=
        StrFormat("path %.2f m, %d poses", st.path->value.length_m, st.path->value.total_poses);
  }
  if (!target.empty()) lines->push_back(Label("target") + target);
}

// The simulator's referee, when it scores: the run's progress against the ground truth.
void RefereeLines(const TelemetryState& st, double now_s, const DashboardOptions& o,
                  const Painter& p, std::vector<std::string>* lines) {
  if (!st.referee) return;  // a real robot has no referee
  const RefereeScore& r = st.referee->value;
  lines->push_back(
      Label("referee") +
      p.bold(StrFormat("observed %.1f %%  labelled right %.1f %%", 100.0 * r.observed_fraction,
                       100.0 * r.correct_fraction)) +
      StrFormat("  (accuracy %.1f %% of the observed)  objects %d / %d  distance %.2f m",
                100.0 * r.voxel_accuracy, r.objects_identified, r.objects_total, r.distance_m) +
      Age(p, now_s - st.referee->received_s, o.stale_after_s));
}

std::string TopClasses(const std::vector<int>& voxels_per_class, int n) {
  const double total = std::accumulate(voxels_per_class.begin(), voxels_per_class.end(), 0.0);
  if (total <= 0.0) return "";
  std::vector<int> ids(voxels_per_class.size());
  std::iota(ids.begin(), ids.end(), 0);
  std::stable_sort(ids.begin(), ids.end(),
                   [&](int a, int b) { return voxels_per_class[a] > voxels_per_class[b]; });
  std::string s = " top:";
  for (int i = 0; i < n && i < static_cast<int>(ids.size()); ++i) {
    if (voxels_per_class[ids[i]] == 0) break;
    s += StrFormat(" %s %.0f%%", ClassName(static_cast<ClassId>(ids[i])),
                   100.0 * voxels_per_class[ids[i]] / total);
  }
  return s;
}

void MapLines(const TelemetryState& st, double now_s, const DashboardOptions& o, const Painter& p,
              std::vector<std::string>* lines) {
  if (st.fusion) {
    const FusionStats& f = st.fusion->value;
    lines->push_back(
        Label("fusion") +
        StrFormat("%d / %d blocks  %lld frames integrated, %lld dropped  %.1f ms/frame",
                  f.num_blocks, f.max_blocks, static_cast<long long>(f.frames_integrated),
                  static_cast<long long>(f.frames_dropped), f.integrate_ms_last) +
        Age(p, now_s - st.fusion->received_s, o.stale_after_s));
  } else {
    lines->push_back(Label("fusion") + p.dim("no data (ASU_FUSION)"));
  }
  if (st.occupancy) {
    const OccupancyStats& s = st.occupancy->value;
    lines->push_back(
        Label("occupancy") +
        StrFormat("%lld occupied  %lld free  %lld frontier voxels  entropy %.1f nats  "
                  "%.1f ms/frame",
                  static_cast<long long>(s.num_occupied), static_cast<long long>(s.num_free),
                  static_cast<long long>(s.num_frontier), s.total_entropy_nats, s.insert_ms_last) +
        Age(p, now_s - st.occupancy->received_s, o.stale_after_s));
  } else {
    lines->push_back(Label("occupancy") + p.dim("no data (ASU_OCCUPANCY)"));
  }
  if (st.semantic) {
    const SemanticStats& s = st.semantic->value;
    lines->push_back(
        Label("semantic") +
        StrFormat("%lld labelled voxels  entropy %.1f nats  %d objects  %.0f ms/update  "
                  "%lld changes gated",
                  static_cast<long long>(s.surface_voxels), s.total_entropy_nats, s.num_objects,
                  s.total_ms, static_cast<long long>(s.changes_gated_total)) +
        TopClasses(s.voxels_per_class, 4) +
        Age(p, now_s - st.semantic->received_s, o.stale_after_s));
  } else {
    lines->push_back(Label("semantic") + p.dim("no data (ASU_SEMANTIC)"));
  }
  std::string misc;
  if (st.grid) {
    const Grid2d& g = st.grid->value;
    misc += StrFormat("grid %d x %d cells at %.2f m   ", g.width, g.height, g.resolution_m);
  }
  if (st.collision) {
    const Collision& c = st.collision->value;
    misc += p.paint(
        StrFormat("collisions %lld (last: %s at %.2f, %.2f)",
                  static_cast<long long>(c.total_collisions), c.object_name.c_str(), c.x_m, c.y_m),
        "33");
  } else {
    misc += "collisions 0";
  }
  lines->push_back(Label("") + misc);
}

std::string JoinValues(const std::vector<NamedValue>& values, const char* format) {
  std::string s;
  for (const NamedValue& v : values) s += v.name + " " + StrFormat(format, v.value) + " ";
  return s.empty() ? "-" : s;
}

void HealthLines(const TelemetryState& st, double now_s, const DashboardOptions& o,
                 const Painter& p, std::vector<std::string>* lines) {
  if (st.health.empty()) {
    lines->push_back(Label("health") + p.dim("no data (ASU_HEALTH: /diagnostics)"));
    return;
  }
  lines->push_back(Label("health") +
                   p.bold(StrFormat("%-5s  %-28s %-32s %-30s %5s %5s  %s", "LEVEL", "STATUS",
                                    "RATES (Hz)", "LATENCIES (ms)", "DROP", "REJ", "MESSAGE")));
  for (const auto& [name, latest] : st.health) {
    const NodeHealth& h = latest.value;
    const bool stale = now_s - latest.received_s > o.stale_after_s;
    const std::string level = stale ? p.level(HealthLevel::kStale) : p.level(h.level);
    lines->push_back(Label("") + level +
                     StrFormat("  %-28.28s %-32.32s %-30.30s %5lld %5lld  ", name.c_str(),
                               JoinValues(h.rates_hz, "%.1f").c_str(),
                               JoinValues(h.latencies_ms, "%.1f").c_str(),
                               static_cast<long long>(TotalDropped(h)),
                               static_cast<long long>(TotalRejected(h))) +
                     h.message);
  }
}

void ChannelLines(const TelemetryState& st, double now_s, const Painter& p,
                  std::vector<std::string>* lines) {
  std::string s;
  for (const auto& [name, a] : st.channels)
    s += StrFormat("%s %.1f  ", name.c_str(), a.rateHz(now_s));
  lines->push_back(Label("channels") + (s.empty() ? p.dim("none received") : s + p.dim("(Hz)")));
  if (st.undecodable > 0) {
    lines->push_back(Label("") + p.paint(StrFormat("%llu undecodable messages; last: %s",
                                                   static_cast<unsigned long long>(st.undecodable),
                                                   st.last_error.c_str()),
                                         "33"));
  }
}

}  // namespace

std::string RenderDashboard(const TelemetryState& state, double now_s,
                            const DashboardOptions& options) {
  const Painter p(options.color);
  std::vector<std::string> lines;
  lines.push_back(p.bold("ASU monitor") + "  " + options.url +
                  StrFormat("  %llu messages on %zu channels",
                            static_cast<unsigned long long>(state.messages),
                            state.channels.size()));
  PoseLines(state, now_s, options, p, &lines);
  PlannerLines(state, now_s, options, p, &lines);
  RefereeLines(state, now_s, options, p, &lines);
  MapLines(state, now_s, options, p, &lines);
  HealthLines(state, now_s, options, p, &lines);
  ChannelLines(state, now_s, p, &lines);
  std::ostringstream out;
  for (const std::string& line : lines)
    out << CutToWidth(line, options.width, options.color) << '\n';
  return out.str();
}

}  // namespace asu::telemetry
