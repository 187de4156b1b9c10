#include "asu_telemetry/stats.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace asu::telemetry {

namespace {

std::vector<double> Finite(const std::vector<double>& samples) {
  std::vector<double> out;
  out.reserve(samples.size());
  for (double v : samples) {
    if (std::isfinite(v)) out.push_back(v);
  }
  return out;
}

double SortedQuantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

double Quantile(std::vector<double> samples, double q) {
  samples = Finite(samples);
  std::sort(samples.begin(), samples.end());
  return SortedQuantile(samples, q);
}

Summary Summarize(const std::vector<double>& samples) {
  std::vector<double> v = Finite(samples);
  std::sort(v.begin(), v.end());
  Summary s;
  s.count = v.size();
  if (v.empty()) return s;
  s.median = SortedQuantile(v, 0.5);
  s.p95 = SortedQuantile(v, 0.95);
  s.max = v.back();
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  return s;
}

}  // namespace asu::telemetry
