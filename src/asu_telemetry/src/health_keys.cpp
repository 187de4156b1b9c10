#include "asu_telemetry/health_keys.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace asu::telemetry {

namespace {

bool StartsWith(const std::string& s, const char* prefix, std::string* rest) {
  const size_t n = std::strlen(prefix);
  if (s.size() <= n || s.compare(0, n, prefix) != 0) return false;
  *rest = s.substr(n);
  return true;
}

// A whole string that is a number ("nan" and "inf" included, as std::to_string never writes
// them but Python's str() does).
bool ParseDouble(const std::string& text, double* value) {
  if (text.empty()) return false;
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin || errno == ERANGE) return false;
  while (*end == ' ') ++end;
  if (*end != '\0') return false;
  *value = v;
  return true;
}

bool ParseCount(const std::string& text, std::int64_t* count) {
  double v = 0.0;
  if (!ParseDouble(text, &v) || !std::isfinite(v) || v < 0.0 || v != std::floor(v) || v > 9.0e15) {
    return false;
  }
  *count = static_cast<std::int64_t>(v);
  return true;
}

}  // namespace

void SortHealthValues(const std::vector<std::pair<std::string, std::string>>& key_values,
                      NodeHealth* health) {
  for (const auto& [key, text] : key_values) {
    std::string name;
    double value = 0.0;
    std::int64_t count = 0;
    if (StartsWith(key, kRateKeyPrefix, &name) && ParseDouble(text, &value)) {
      health->rates_hz.push_back({name, value});
    } else if (StartsWith(key, kLatencyKeyPrefix, &name) && ParseDouble(text, &value)) {
      health->latencies_ms.push_back({name, value});
    } else if (StartsWith(key, kDroppedKeyPrefix, &name) && ParseCount(text, &count)) {
      health->dropped.push_back({name, count});
    } else if (StartsWith(key, kRejectedKeyPrefix, &name) && ParseCount(text, &count)) {
      health->rejected.push_back({name, count});
    } else {
      health->values.emplace_back(key, text);
    }
  }
}

std::vector<std::pair<std::string, std::string>> HealthKeyValues(const NodeHealth& health) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const NamedValue& v : health.rates_hz) {
    out.emplace_back(kRateKeyPrefix + v.name, FormatHealthNumber(v.value));
  }
  for (const NamedValue& v : health.latencies_ms) {
    out.emplace_back(kLatencyKeyPrefix + v.name, FormatHealthNumber(v.value));
  }
  for (const NamedCount& c : health.dropped) {
    out.emplace_back(kDroppedKeyPrefix + c.name, std::to_string(c.count));
  }
  for (const NamedCount& c : health.rejected) {
    out.emplace_back(kRejectedKeyPrefix + c.name, std::to_string(c.count));
  }
  out.insert(out.end(), health.values.begin(), health.values.end());
  return out;
}

std::int64_t TotalDropped(const NodeHealth& health) {
  std::int64_t n = 0;
  for (const NamedCount& c : health.dropped) n += c.count;
  return n;
}

std::int64_t TotalRejected(const NodeHealth& health) {
  std::int64_t n = 0;
  for (const NamedCount& c : health.rejected) n += c.count;
  return n;
}

const char* HealthLevelName(HealthLevel level) {
  switch (level) {
    case HealthLevel::kOk:
      return "OK";
    case HealthLevel::kWarn:
      return "WARN";
    case HealthLevel::kError:
      return "ERROR";
    case HealthLevel::kStale:
      return "STALE";
  }
  return "?";
}

std::string FormatHealthNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[64];
  if (value == std::floor(value) && std::abs(value) < 1e15) {
    std::snprintf(buf, sizeof(buf), "%.0f", value);
  } else {
    std::snprintf(buf, sizeof(buf), "%.6g", value);
  }
  return buf;
}

}  // namespace asu::telemetry
