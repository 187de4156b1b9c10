#include "asu_telemetry/telemetry_state.h"

#include <algorithm>
#include <type_traits>

namespace asu::telemetry {

double ChannelActivity::rateHz(double now_s) const {
  size_t n = 0;
  for (double t : recent_s) n += (now_s - t <= TelemetryState::kRateWindowS) ? 1 : 0;
  const double span_s = std::min(TelemetryState::kRateWindowS, std::max(1.0, now_s - first_s));
  return static_cast<double>(n) / span_s;
}

Status TelemetryState::ingest(const std::string& channel, const void* data, int size,
                              double now_s) {
  ++messages;
  ChannelActivity& a = channels[channel];
  if (a.count == 0) a.first_s = now_s;
  ++a.count;
  a.last_s = now_s;
  a.recent_s.push_back(now_s);
  while (!a.recent_s.empty() && now_s - a.recent_s.front() > kRateWindowS) a.recent_s.pop_front();
  DecodedMessage msg;
  if (Status s = Decode(data, size, &msg); !s.ok()) {
    ++undecodable;
    last_error = channel + ": " + s.message();
    a.type = "?";
    return s;
  }
  a.type = LcmTypeName(msg.record);
  keep(msg.record, now_s);
  return Status::Ok();
}

void TelemetryState::keep(const Record& record, double now_s) {
  std::visit(
      [&](const auto& r) {
        using T = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<T, RobotPose>) {
          auto& slot = r.source == PoseSource::kTf     ? pose
                       : r.source == PoseSource::kOdom ? odom
                                                       : ground_truth;
          slot = Latest<RobotPose>{r, now_s};
        } else if constexpr (std::is_same_v<T, PlannerStatus>) {
          planner = Latest<T>{r, now_s};
        } else if constexpr (std::is_same_v<T, NbvTarget>) {
          nbv = Latest<T>{r, now_s};
        } else if constexpr (std::is_same_v<T, PlanSummary>) {
          path = Latest<T>{r, now_s};
        } else if constexpr (std::is_same_v<T, NodeHealth>) {
          health[r.name] = Latest<T>{r, now_s};
        } else if constexpr (std::is_same_v<T, FusionStats>) {
          fusion = Latest<T>{r, now_s};
        } else if constexpr (std::is_same_v<T, OccupancyStats>) {
          occupancy = Latest<T>{r, now_s};
        } else if constexpr (std::is_same_v<T, SemanticStats>) {
          semantic = Latest<T>{r, now_s};
        } else if constexpr (std::is_same_v<T, ObjectList>) {
          objects = Latest<T>{r, now_s};
        } else if constexpr (std::is_same_v<T, Grid2d>) {
          grid = Latest<T>{r, now_s};
        } else if constexpr (std::is_same_v<T, Collision>) {
          collision = Latest<T>{r, now_s};
        } else if constexpr (std::is_same_v<T, RefereeScore>) {
          referee = Latest<T>{r, now_s};
        }
      },
      record);
}

}  // namespace asu::telemetry
