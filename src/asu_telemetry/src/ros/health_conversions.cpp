// diagnostic_msgs/DiagnosticStatus <-> NodeHealth (ros_conversions.h), by the key convention of
// health_keys.h.
#include <string>

#include "asu_telemetry/health_keys.h"
#include "asu_telemetry/ros/ros_conversions.h"

namespace asu::telemetry::ros_conv {

Status FromRos(const diagnostic_msgs::DiagnosticStatus& msg, double stamp_s, NodeHealth* out) {
  if (msg.name.empty()) return Status::Error("diagnostic status without a name");
  if (msg.level < diagnostic_msgs::DiagnosticStatus::OK ||
      msg.level > diagnostic_msgs::DiagnosticStatus::STALE) {
    return Status::Error("diagnostic status '" + msg.name + "' has unknown level " +
                         std::to_string(static_cast<int>(msg.level)));
  }
  NodeHealth health;
  health.stamp_s = stamp_s;
  health.name = msg.name;
  health.hardware_id = msg.hardware_id;
  health.level = static_cast<HealthLevel>(msg.level);
  health.message = msg.message;
  std::vector<std::pair<std::string, std::string>> key_values;
  key_values.reserve(msg.values.size());
  for (const diagnostic_msgs::KeyValue& kv : msg.values) key_values.emplace_back(kv.key, kv.value);
  SortHealthValues(key_values, &health);
  *out = std::move(health);
  return Status::Ok();
}

void ToRos(const NodeHealth& in, diagnostic_msgs::DiagnosticStatus* out) {
  out->name = in.name;
  out->hardware_id = in.hardware_id;
  out->level = static_cast<std::int8_t>(in.level);
  out->message = in.message;
  out->values.clear();
  for (const auto& [key, value] : HealthKeyValues(in)) {
    diagnostic_msgs::KeyValue kv;
    kv.key = key;
    kv.value = value;
    out->values.push_back(kv);
  }
}

}  // namespace asu::telemetry::ros_conv
