#include "asu_core/distance_transform.h"

#include <cmath>
#include <limits>

namespace asu {
namespace {

constexpr double kFar = 1e30;  // "no obstacle" as a squared distance

// 1-D squared distance transform of f (n samples) into d; v (n) and z (n + 1) are scratch.
// The lower envelope of the parabolas (x - p)^2 + f[p]; kFar samples never reach it where a
// finite one exists, since their intersections with it lie far outside the grid.
void Transform1d(const double* f, int n, double* d, int* v, double* z) {
  const auto intersection = [f](int q, int p) {
    return ((f[q] + static_cast<double>(q) * q) - (f[p] + static_cast<double>(p) * p)) /
           (2.0 * (q - p));
  };
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    double s = intersection(q, v[k]);
    while (s <= z[k]) {  // ends at k = 0 at the latest, since z[0] = -inf
      --k;
      s = intersection(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}

}  // namespace

std::vector<float> EuclideanDistanceTransform(int width, int height,
                                              const std::vector<std::uint8_t>& obstacle) {
  const int n_max = width > height ? width : height;
  std::vector<double> sq(static_cast<std::size_t>(width) * height);
  for (std::size_t i = 0; i < sq.size(); ++i) sq[i] = obstacle[i] ? 0.0 : kFar;
  std::vector<double> f(n_max), d(n_max), z(n_max + 1);
  std::vector<int> v(n_max);
  // Columns (along y), then rows (along x).
  for (int x = 0; x < width; ++x) {
    for (int y = 0; y < height; ++y) f[y] = sq[static_cast<std::size_t>(y) * width + x];
    Transform1d(f.data(), height, d.data(), v.data(), z.data());
    for (int y = 0; y < height; ++y) sq[static_cast<std::size_t>(y) * width + x] = d[y];
  }
  for (int y = 0; y < height; ++y) {
    double* row = sq.data() + static_cast<std::size_t>(y) * width;
    for (int x = 0; x < width; ++x) f[x] = row[x];
    Transform1d(f.data(), width, d.data(), v.data(), z.data());
    for (int x = 0; x < width; ++x) row[x] = d[x];
  }
  std::vector<float> out(sq.size());
  for (std::size_t i = 0; i < sq.size(); ++i) {
    out[i] = sq[i] >= kFar * 0.5 ? std::numeric_limits<float>::infinity()
                                 : static_cast<float>(std::sqrt(sq[i]));
  }
  return out;
}

}  // namespace asu
