#include "asu_planner/view_tour.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

namespace asu::planner {
namespace {

bool IsPermutation(const std::vector<int>& order, int n) {
  if (static_cast<int>(order.size()) != n) return false;
  std::vector<char> seen(n + 1, 0);
  for (int v : order) {
    if (v < 1 || v > n || seen[v]) return false;
    seen[v] = 1;
  }
  return true;
}

// The seeded random order of Fisher-Yates with std::mt19937's outputs (fully specified by the
// standard, unlike std::shuffle's use of them): the same order on every platform.
std::vector<int> RandomOrder(int n, std::mt19937* rng) {
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 1);
  for (int i = n - 1; i > 0; --i) {
    const int j = static_cast<int>((*rng)() % static_cast<std::uint32_t>(i + 1));
    std::swap(order[i], order[j]);
  }
  return order;
}

// Nearest neighbour from the start; among equal arcs the node with the smaller seeded key.
std::vector<int> NearestNeighbourOrder(const TourCostMatrix& costs, std::uint32_t seed) {
  const int n = costs.nodes();
  std::mt19937 rng(seed);
  std::vector<std::uint32_t> key(n + 1);
  for (int v = 1; v <= n; ++v) key[v] = rng();
  std::vector<char> used(n + 1, 0);
  std::vector<int> order;
  int at = 0;
  for (int step = 0; step < n; ++step) {
    int best = -1;
    TourCost best_arc;
    for (int v = 1; v <= n; ++v) {
      if (used[v]) continue;
      const TourCost a = costs.arc(at, v);
      if (best < 0 || a < best_arc || (!(best_arc < a) && key[v] < key[best])) {
        best = v;
        best_arc = a;
      }
    }
    used[best] = 1;
    order.push_back(best);
    at = best;
  }
  return order;
}

}  // namespace

TourCostMatrix::TourCostMatrix(int nodes)
    : nodes_(std::max(0, nodes)),
      cost_(static_cast<std::size_t>(nodes_ + 1) * (nodes_ + 1),
            std::numeric_limits<double>::infinity()) {
  for (int i = 0; i <= nodes_; ++i) set(i, i, 0.0);
}

TourCost TourCostMatrix::arc(int from, int to) const {
  const double c = at(from, to);
  return std::isfinite(c) ? TourCost{0, c} : TourCost{1, 0.0};
}

TourCost OpenTourCost(const TourCostMatrix& costs, const std::vector<int>& order) {
  TourCost total;
  int at = 0;
  for (int v : order) {
    total = total + costs.arc(at, v);
    at = v;
  }
  return total;
}

std::vector<int> ImproveOpenTour(const TourCostMatrix& costs, std::vector<int> order,
                                 int max_passes, int* moves) {
  const int n = static_cast<int>(order.size());
  if (moves) *moves = 0;
  if (n < 2) return order;
  // p[0] is the start; p[1..n] the order.
  std::vector<int> p(n + 1, 0);
  std::copy(order.begin(), order.end(), p.begin() + 1);
  // Prefix sums of the path's arcs forwards (F[k]: p[0] -> ... -> p[k]) and backwards
  // (R[k]: the same arcs each taken from its head to its tail), so that any stretch's cost
  // either way is one difference.
  std::vector<TourCost> F(n + 1), R(n + 1);
  auto arc = [&](int a, int b) { return costs.arc(p[a], p[b]); };
  enum Kind { kNone, kTwoOpt, kOrOpt, kOrOptReversed };
  for (int pass = 0; pass < max_passes; ++pass) {
    for (int k = 1; k <= n; ++k) {
      F[k] = F[k - 1] + arc(k - 1, k);
      R[k] = R[k - 1] + arc(k, k - 1);
    }
    // A move must gain more than rounding can produce: prefix differences are not exact.
    TourCost best{0, -1e-9 * (1.0 + std::abs(F[n].length))};
    Kind kind = kNone;
    int bi = 0, bj = 0, bk = 0;
    auto consider = [&](const TourCost& delta, Kind k, int i, int j, int at) {
      if (delta < best) best = delta, kind = k, bi = i, bj = j, bk = at;
    };
    // 2-opt: reverse p[i..j].
    for (int i = 1; i < n; ++i) {
      for (int j = i + 1; j <= n; ++j) {
        TourCost old_cost = arc(i - 1, i) + (F[j] - F[i]);
        TourCost new_cost = arc(i - 1, j) + (R[j] - R[i]);
        if (j < n) {
          old_cost = old_cost + arc(j, j + 1);
          new_cost = new_cost + arc(i, j + 1);
        }
        consider(new_cost - old_cost, kTwoOpt, i, j, 0);
      }
    }
    // Or-opt: move p[i..e] (1 to 3 nodes) between p[k] and p[k + 1] (after p[n]: k = n),
    // forwards or reversed.
    for (int len = 1; len <= 3 && len < n; ++len) {
      for (int i = 1; i + len - 1 <= n; ++i) {
        const int e = i + len - 1;
        TourCost removal = TourCost{} - arc(i - 1, i);
        if (e < n) removal = removal + arc(i - 1, e + 1) - arc(e, e + 1);
        const TourCost reversal = (R[e] - R[i]) - (F[e] - F[i]);
        for (int k = 0; k <= n; ++k) {
          if (k >= i - 1 && k <= e) continue;  // its own place, or inside the stretch
          const bool has_next = k < n;
          TourCost fwd = removal + arc(k, i);
          TourCost rev = removal + arc(k, e) + reversal;
          if (has_next) {
            const TourCost gap = arc(k, k + 1);
            fwd = fwd + arc(e, k + 1) - gap;
            rev = rev + arc(i, k + 1) - gap;
          }
          consider(fwd, kOrOpt, i, e, k);
          if (len > 1) consider(rev, kOrOptReversed, i, e, k);
        }
      }
    }
    if (kind == kNone) break;
    if (moves) ++*moves;
    if (kind == kTwoOpt) {
      std::reverse(p.begin() + bi, p.begin() + bj + 1);
      continue;
    }
    std::vector<int> segment(p.begin() + bi, p.begin() + bj + 1);
    if (kind == kOrOptReversed) std::reverse(segment.begin(), segment.end());
    const int len = bj - bi + 1;
    p.erase(p.begin() + bi, p.begin() + bj + 1);
    const int insert_at = bk < bi ? bk + 1 : bk + 1 - len;
    p.insert(p.begin() + insert_at, segment.begin(), segment.end());
  }
  return std::vector<int>(p.begin() + 1, p.end());
}

TourResult SolveOpenTour(const TourCostMatrix& costs, const TourOptions& options,
                         const std::vector<int>* warm_start) {
  const int n = costs.nodes();
  TourResult result;
  if (n == 0) return result;
  std::vector<std::vector<int>> starts;
  if (warm_start && IsPermutation(*warm_start, n)) starts.push_back(*warm_start);
  starts.push_back(NearestNeighbourOrder(costs, options.seed));
  if (n > 2) {
    std::mt19937 rng(options.seed * 2654435761u + 1u);
    for (int r = 0; r < options.restarts; ++r) starts.push_back(RandomOrder(n, &rng));
  }
  bool have = false;
  for (const std::vector<int>& s : starts) {
    int moves = 0;
    std::vector<int> order = ImproveOpenTour(costs, s, options.max_passes, &moves);
    ++result.starts;
    result.moves += moves;
    const TourCost c = OpenTourCost(costs, order);
    if (!have || c < result.cost) {
      result.order = std::move(order);
      result.cost = c;
      have = true;
    }
  }
  if (n >= 3) {
    std::mt19937 rng(options.seed * 2246822519u + 7u);
    for (int k = 0; k < options.kicks; ++k) {
      // Three distinct cut positions in 0..n (A or D may be empty: the first node moves too).
      int cut[3];
      for (int c = 0; c < 3; ++c) {
        bool fresh = false;
        while (!fresh) {
          cut[c] = static_cast<int>(rng() % static_cast<std::uint32_t>(n + 1));
          fresh = true;
          for (int d = 0; d < c; ++d) fresh &= cut[d] != cut[c];
        }
      }
      std::sort(cut, cut + 3);
      const std::vector<int>& b = result.order;
      std::vector<int> kicked(b.begin(), b.begin() + cut[0]);
      kicked.insert(kicked.end(), b.begin() + cut[1], b.begin() + cut[2]);
      kicked.insert(kicked.end(), b.begin() + cut[0], b.begin() + cut[1]);
      kicked.insert(kicked.end(), b.begin() + cut[2], b.end());
      int moves = 0;
      std::vector<int> order = ImproveOpenTour(costs, std::move(kicked), options.max_passes, &moves);
      ++result.starts;
      result.moves += moves;
      const TourCost c = OpenTourCost(costs, order);
      if (c < result.cost) {
        result.order = std::move(order);
        result.cost = c;
      }
    }
  }
  return result;
}

TourResult SolveOpenTourExhaustive(const TourCostMatrix& costs) {
  const int n = costs.nodes();
  assert(n <= 10);
  TourResult result;
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 1);
  result.order = order;
  result.cost = OpenTourCost(costs, order);
  while (std::next_permutation(order.begin(), order.end())) {
    ++result.starts;
    const TourCost c = OpenTourCost(costs, order);
    if (c < result.cost) {
      result.cost = c;
      result.order = order;
    }
  }
  return result;
}

}  // namespace asu::planner
