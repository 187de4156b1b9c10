// Order statistics of timing samples, as numpy computes them by default (linear interpolation
// between the closest ranks), so figures can be checked by hand or against numpy.
#pragma once

#include <cstddef>
#include <vector>

namespace asu::telemetry {

struct Summary {
  std::size_t count = 0;
  double median = 0.0, p95 = 0.0, max = 0.0, mean = 0.0;
};

// Quantile q in [0, 1] of the finite samples; 0 when there are none.
double Quantile(std::vector<double> samples, double q);
// Non-finite samples are left out (count says how many were used).
Summary Summarize(const std::vector<double>& samples);

}  // namespace asu::telemetry
