// The ASU convention for the key/value pairs of a node's diagnostic status, so that the bridge,
// the monitor and the report can read every node's health without knowing the node:
//   "rate_hz/<input>"     measured input rate, Hz (over the last diagnostics period)
//   "latency_ms/<what>"   a delay or a processing time, ms
//   "dropped/<reason>"    inputs lost for that reason (no transform, stale, ...), cumulative
//   "rejected/<reason>"   malformed inputs refused for that reason (NaN, bad encoding, ...),
//   cumulative
// Any other key, or one of these whose value is not a number, is kept as a plain value.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "asu_telemetry/telemetry_types.h"

namespace asu::telemetry {

inline constexpr const char* kRateKeyPrefix = "rate_hz/";
inline constexpr const char* kLatencyKeyPrefix = "latency_ms/";
inline constexpr const char* kDroppedKeyPrefix = "dropped/";
inline constexpr const char* kRejectedKeyPrefix = "rejected/";

// Sorts key/value pairs into health's rates, latencies, dropped, rejected and values (in the
// order given). health's other fields are left as they are.
void SortHealthValues(const std::vector<std::pair<std::string, std::string>>& key_values,
                      NodeHealth* health);

// The inverse: key/value pairs in the convention (rates, latencies, dropped, rejected, values).
std::vector<std::pair<std::string, std::string>> HealthKeyValues(const NodeHealth& health);

// Sum of all dropped and rejected counts.
std::int64_t TotalDropped(const NodeHealth& health);
std::int64_t TotalRejected(const NodeHealth& health);

const char* HealthLevelName(HealthLevel level);  // OK, WARN, ERROR, STALE

// Formats a number for a diagnostic value: integers without a fraction, others with up to 6
// significant digits ("12", "0.5", "nan").
std::string FormatHealthNumber(double value);

}  // namespace asu::telemetry
