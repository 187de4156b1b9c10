#include "asu_telemetry/log_reader.h"

#include <lcm/lcm-cpp.hpp>

#include <cstdio>
#include <type_traits>

#include "asu_telemetry/message_codec.h"

namespace asu::telemetry {

namespace {

constexpr size_t kMaxErrorsKept = 10;

void Keep(const Record& record, double log_s, RunLog* log) {
  std::visit(
      [&](const auto& r) {
        using T = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<T, RobotPose>) {
          auto& list = r.source == PoseSource::kTf     ? log->poses
                       : r.source == PoseSource::kOdom ? log->odoms
                                                       : log->ground_truth;
          list.push_back({log_s, r});
        } else if constexpr (std::is_same_v<T, PlannerStatus>) {
          log->planner.push_back({log_s, r});
        } else if constexpr (std::is_same_v<T, NbvTarget>) {
          log->nbvs.push_back({log_s, r});
        } else if constexpr (std::is_same_v<T, PlanSummary>) {
          log->path_lengths.push_back({log_s, r.stamp_s, r.length_m, r.total_poses});
          log->last_path = Logged<T>{log_s, r};
        } else if constexpr (std::is_same_v<T, NodeHealth>) {
          log->health.push_back({log_s, r});
        } else if constexpr (std::is_same_v<T, FusionStats>) {
          log->fusion.push_back({log_s, r});
        } else if constexpr (std::is_same_v<T, OccupancyStats>) {
          log->occupancy.push_back({log_s, r});
        } else if constexpr (std::is_same_v<T, SemanticStats>) {
          log->semantic.push_back({log_s, r});
        } else if constexpr (std::is_same_v<T, ObjectList>) {
          log->last_objects = Logged<T>{log_s, r};
        } else if constexpr (std::is_same_v<T, Grid2d>) {
          log->last_grid = Logged<T>{log_s, r};
        } else if constexpr (std::is_same_v<T, Collision>) {
          log->collisions.push_back({log_s, r});
        } else if constexpr (std::is_same_v<T, RefereeScore>) {
          log->referee.push_back({log_s, r});
        }
      },
      record);
}

// LCM's reader accepts any file and returns no event for a foreign one; the magic number tells.
bool LooksLikeLcmLog(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  unsigned char magic[4] = {0, 0, 0, 0};
  const size_t n = std::fread(magic, 1, 4, f);
  std::fclose(f);
  return n == 0 || (magic[0] == 0xED && magic[1] == 0xA1 && magic[2] == 0xDA && magic[3] == 0x01);
}

}  // namespace

Status ReadLcmLog(const std::string& path, RunLog* log) {
  *log = RunLog();
  log->path = path;
  if (!LooksLikeLcmLog(path)) {
    return Status::Error("'" + path +
                         "' cannot be read or is not an LCM log (lcm-logger writes one)");
  }
  lcm::LogFile file(path, "r");
  if (!file.good()) return Status::Error("cannot open LCM log '" + path + "'");
  bool first = true;
  while (const lcm::LogEvent* e = file.readNextEvent()) {
    if (first) {
      log->start_utime = e->timestamp;
      first = false;
    }
    const double log_s = static_cast<double>(e->timestamp - log->start_utime) / 1e6;
    ++log->events;
    log->end_log_s = log_s;
    ChannelLog& channel = log->channels[e->channel];
    channel.log_s.push_back(log_s);
    DecodedMessage msg;
    if (Status s = Decode(e->data, e->datalen, &msg); !s.ok()) {
      ++log->undecodable;
      ++channel.undecodable;
      if (channel.type.empty()) channel.type = "?";
      if (log->errors.size() < kMaxErrorsKept)
        log->errors.push_back(e->channel + ": " + s.message());
      continue;
    }
    channel.type = LcmTypeName(msg.record);
    Keep(msg.record, log_s, log);
  }
  return Status::Ok();
}

}  // namespace asu::telemetry
