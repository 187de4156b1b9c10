#include "asu_planner/view_tour.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <random>

namespace asu::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Uniform asymmetric costs in [1, 100): no triangle inequality, the hard case for local search.
TourCostMatrix RandomCosts(int n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(1.0, 100.0);
  TourCostMatrix m(n);
  for (int a = 0; a <= n; ++a) {
    for (int b = 0; b <= n; ++b) {
      if (a != b) m.set(a, b, u(rng));
    }
  }
  return m;
}

// The shortest-path distances over RandomCosts' arcs (Floyd-Warshall): an asymmetric metric,
// as travel over one-way links gives.
TourCostMatrix MetricCosts(int n, std::uint32_t seed) {
  TourCostMatrix m = RandomCosts(n, seed);
  for (int k = 0; k <= n; ++k)
    for (int a = 0; a <= n; ++a)
      for (int b = 0; b <= n; ++b)
        if (m.at(a, k) + m.at(k, b) < m.at(a, b)) m.set(a, b, m.at(a, k) + m.at(k, b));
  return m;
}

// Points in a 20 m square, cost = distance x (1 + up to 60% one way): travel distances with
// detours that differ by direction.
TourCostMatrix PlanarCosts(int n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 20.0), s(0.0, 0.6);
  std::vector<double> x(n + 1), y(n + 1);
  for (int a = 0; a <= n; ++a) x[a] = u(rng), y[a] = u(rng);
  TourCostMatrix m(n);
  for (int a = 0; a <= n; ++a) {
    for (int b = 0; b <= n; ++b) {
      if (a != b) m.set(a, b, std::hypot(x[a] - x[b], y[a] - y[b]) * (1.0 + s(rng)));
    }
  }
  return m;
}

enum class Family { kUniform, kMetric, kPlanar };
const char* FamilyName(Family f) {
  return f == Family::kUniform ? "uniform" : f == Family::kMetric ? "metric" : "planar";
}
TourCostMatrix Costs(Family f, int n, std::uint32_t seed) {
  return f == Family::kUniform ? RandomCosts(n, seed)
         : f == Family::kMetric ? MetricCosts(n, seed)
                                : PlanarCosts(n, seed);
}

bool SameCost(const TourCost& a, const TourCost& b) {
  return a.unreachable == b.unreachable && std::abs(a.length - b.length) <= 1e-9 * (1 + b.length);
}

TEST(ViewTour, EdgeCases) {
  const TourCostMatrix none(0);
  const TourResult r0 = SolveOpenTour(none);
  EXPECT_TRUE(r0.order.empty());
  EXPECT_EQ(r0.cost.unreachable, 0);
  EXPECT_EQ(r0.cost.length, 0.0);
  EXPECT_TRUE(SolveOpenTourExhaustive(none).order.empty());

  TourCostMatrix one(1);
  one.set(0, 1, 3.5);
  const TourResult r1 = SolveOpenTour(one);
  ASSERT_EQ(r1.order, std::vector<int>({1}));
  EXPECT_EQ(r1.cost.length, 3.5);

  // Two nodes: 0 -> 2 -> 1 (2 + 1) beats 0 -> 1 -> 2 (1 + 5): the return arcs differ.
  TourCostMatrix two(2);
  two.set(0, 1, 1.0);
  two.set(0, 2, 2.0);
  two.set(1, 2, 5.0);
  two.set(2, 1, 1.0);
  two.set(1, 0, 0.1);
  two.set(2, 0, 0.1);
  EXPECT_EQ(SolveOpenTour(two).order, std::vector<int>({2, 1}));
  EXPECT_EQ(SolveOpenTourExhaustive(two).order, std::vector<int>({2, 1}));
  EXPECT_DOUBLE_EQ(SolveOpenTour(two).cost.length, 3.0);
}

TEST(ViewTour, OpenTourCostSumsTheArcsFromTheStart) {
  TourCostMatrix m(3);
  m.set(0, 2, 1.0);
  m.set(2, 3, 2.0);
  m.set(3, 1, 4.0);
  const TourCost c = OpenTourCost(m, {2, 3, 1});
  EXPECT_EQ(c.unreachable, 0);
  EXPECT_DOUBLE_EQ(c.length, 7.0);
  const TourCost d = OpenTourCost(m, {1, 2, 3});  // 0 -> 1 and 1 -> 2 unset (inf), 2 -> 3 = 2
  EXPECT_EQ(d.unreachable, 2);
  EXPECT_DOUBLE_EQ(d.length, 2.0);
}

// Every order the moves can reach in one step, by brute force from whole-tour costs: an
// independent check of the solver's incremental deltas.
std::vector<std::vector<int>> Neighbours(const std::vector<int>& order) {
  std::vector<std::vector<int>> out;
  const int n = static_cast<int>(order.size());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      std::vector<int> o = order;
      std::reverse(o.begin() + i, o.begin() + j + 1);
      out.push_back(o);
    }
  }
  for (int len = 1; len <= 3; ++len) {
    for (int i = 0; i + len <= n; ++i) {
      for (bool reversed : {false, true}) {
        std::vector<int> seg(order.begin() + i, order.begin() + i + len);
        if (reversed) std::reverse(seg.begin(), seg.end());
        std::vector<int> rest = order;
        rest.erase(rest.begin() + i, rest.begin() + i + len);
        for (std::size_t at = 0; at <= rest.size(); ++at) {
          std::vector<int> o = rest;
          o.insert(o.begin() + at, seg.begin(), seg.end());
          out.push_back(o);
        }
      }
    }
  }
  return out;
}

TEST(ViewTour, LocalSearchEndsInALocalOptimumOfBothNeighbourhoods) {
  for (int n = 2; n <= 12; ++n) {
    for (std::uint32_t seed = 0; seed < 20; ++seed) {
      const TourCostMatrix m = Costs(static_cast<Family>(seed % 3), n, seed);
      std::vector<int> start(n);
      std::iota(start.begin(), start.end(), 1);
      std::mt19937 rng(seed);
      for (int i = n - 1; i > 0; --i) std::swap(start[i], start[rng() % (i + 1)]);
      int moves = 0;
      const std::vector<int> best = ImproveOpenTour(m, start, 100000, &moves);
      const TourCost c = OpenTourCost(m, best);
      EXPECT_FALSE(OpenTourCost(m, start) < c);
      std::vector<int> sorted = best;
      std::sort(sorted.begin(), sorted.end());
      std::vector<int> all(n);
      std::iota(all.begin(), all.end(), 1);
      ASSERT_EQ(sorted, all) << "not a permutation";
      for (const std::vector<int>& o : Neighbours(best)) {
        const TourCost d = OpenTourCost(m, o);
        EXPECT_FALSE(d.length < c.length - 1e-7 * (1 + c.length))
            << "n " << n << " seed " << seed << ": a neighbour is shorter";
      }
    }
  }
}

// Statistics of the local search against the optimum, over many instances of each size.
struct GapStats {
  int instances = 0, optimal = 0;
  double worst_ratio = 1.0, sum_ratio = 0.0;
};

GapStats CompareWithExhaustive(Family family, int n, int seeds, const TourOptions& options) {
  GapStats s;
  TourOptions o = options;
  for (int seed = 0; seed < seeds; ++seed) {
    const TourCostMatrix m = Costs(family, n, 1000 + seed);
    o.seed = static_cast<std::uint32_t>(seed);
    const TourResult ls = SolveOpenTour(m, o);
    const TourResult ex = SolveOpenTourExhaustive(m);
    EXPECT_EQ(ls.cost.unreachable, 0);
    const double ratio = ls.cost.length / ex.cost.length;
    EXPECT_GE(ratio, 1.0 - 1e-9);
    ++s.instances;
    s.optimal += SameCost(ls.cost, ex.cost);
    s.worst_ratio = std::max(s.worst_ratio, ratio);
    s.sum_ratio += ratio;
  }
  return s;
}

TEST(ViewTour, LocalSearchMatchesExhaustiveSearchOnSmallInstances) {
  constexpr int kSeeds = 300;
  TourOptions plain;  // nearest neighbour + local search alone: reported, loosely bounded
  plain.restarts = 0;
  plain.kicks = 0;
  for (Family family : {Family::kUniform, Family::kMetric, Family::kPlanar}) {
    for (bool defaults : {false, true}) {
      int all = 0, optimal = 0;
      double worst = 1.0, sum = 0.0;
      for (int n = 3; n <= 8; ++n) {
        const GapStats s = CompareWithExhaustive(family, n, kSeeds, defaults ? TourOptions() : plain);
        std::printf("[ stats    ] %-7s costs, %s, N = %d: optimal %d of %d, mean ratio %.5f, "
                    "worst %.4f\n",
                    FamilyName(family), defaults ? "defaults" : "nn + local search", n, s.optimal,
                    s.instances, s.sum_ratio / s.instances, s.worst_ratio);
        all += s.instances;
        optimal += s.optimal;
        sum += s.sum_ratio;
        worst = std::max(worst, s.worst_ratio);
        if (defaults) {
          // The optimum on nearly every instance, within a few % on the rest.
          EXPECT_GE(s.optimal, kSeeds * 97 / 100) << FamilyName(family) << " N = " << n;
          EXPECT_LE(s.sum_ratio / s.instances, 1.005) << FamilyName(family) << " N = " << n;
          EXPECT_LE(s.worst_ratio, family == Family::kUniform ? 1.10 : 1.06)
              << FamilyName(family) << " N = " << n;
        } else {
          EXPECT_GE(s.optimal, kSeeds * 55 / 100) << FamilyName(family) << " N = " << n;
          EXPECT_LE(s.sum_ratio / s.instances, 1.06) << FamilyName(family) << " N = " << n;
        }
      }
      std::printf("[ stats    ] %-7s costs, %s, N = 3..8: optimal %d of %d, mean ratio %.5f, "
                  "worst %.4f\n",
                  FamilyName(family), defaults ? "defaults" : "nn + local search", optimal, all,
                  sum / all, worst);
    }
  }
}

TEST(ViewTour, Deterministic) {
  for (int n : {5, 12, 30}) {
    const TourCostMatrix m = RandomCosts(n, 77);
    TourOptions o;
    o.seed = 9;
    const TourResult a = SolveOpenTour(m, o), b = SolveOpenTour(m, o);
    EXPECT_EQ(a.order, b.order);
    EXPECT_EQ(a.cost.length, b.cost.length);
    EXPECT_EQ(a.moves, b.moves);
  }
}

TEST(ViewTour, SeededTieBreaking) {
  // Every arc costs 1: every order is optimal, the seed chooses which one nearest neighbour
  // takes; one seed always gives the same.
  TourCostMatrix m(6);
  for (int a = 0; a <= 6; ++a)
    for (int b = 0; b <= 6; ++b)
      if (a != b) m.set(a, b, 1.0);
  TourOptions o;
  std::vector<std::vector<int>> seen;
  for (std::uint32_t seed = 1; seed <= 8; ++seed) {
    o.seed = seed;
    const TourResult r = SolveOpenTour(m, o);
    EXPECT_DOUBLE_EQ(r.cost.length, 6.0);
    EXPECT_EQ(SolveOpenTour(m, o).order, r.order);
    if (std::find(seen.begin(), seen.end(), r.order) == seen.end()) seen.push_back(r.order);
  }
  EXPECT_GT(seen.size(), 1u);
}

TEST(ViewTour, WarmStartIsKeptWhenItIsOptimalAndIgnoredWhenInvalid) {
  const TourCostMatrix m = PlanarCosts(8, 5);
  const TourResult ex = SolveOpenTourExhaustive(m);
  TourOptions o;
  o.restarts = 0;
  o.kicks = 0;
  const TourResult warm = SolveOpenTour(m, o, &ex.order);
  EXPECT_TRUE(SameCost(warm.cost, ex.cost));
  const std::vector<int> bad = {1, 2, 2, 4, 5, 6, 7, 8};
  const TourResult r = SolveOpenTour(m, o, &bad);
  EXPECT_EQ(r.starts, 1);  // nearest neighbour only
  const std::vector<int> short_order = {1, 2};
  EXPECT_EQ(SolveOpenTour(m, o, &short_order).starts, 1);
}

TEST(ViewTour, UnreachableArcsAreAvoidedWhenTheyCanBe) {
  // Only the chain 0 -> 3 -> 1 -> 4 -> 2 is finite (and long); every other arc is +inf or NaN.
  TourCostMatrix m(4);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int a = 0; a <= 4; ++a)
    for (int b = 0; b <= 4; ++b)
      if (a != b) m.set(a, b, (a + b) % 2 ? kInf : nan);
  m.set(0, 3, 10.0);
  m.set(3, 1, 10.0);
  m.set(1, 4, 10.0);
  m.set(4, 2, 10.0);
  for (std::uint32_t seed = 0; seed < 10; ++seed) {
    TourOptions o;
    o.seed = seed;
    const TourResult r = SolveOpenTour(m, o);
    EXPECT_EQ(r.order, std::vector<int>({3, 1, 4, 2}));
    EXPECT_EQ(r.cost.unreachable, 0);
    EXPECT_DOUBLE_EQ(r.cost.length, 40.0);
  }
  EXPECT_EQ(SolveOpenTourExhaustive(m).order, std::vector<int>({3, 1, 4, 2}));
}

TEST(ViewTour, UnreachableNodesGoLast) {
  // Node 3 can neither be reached nor left: one unreachable arc is unavoidable, two when it is
  // visited before the end; the best tours visit it last, the others by their finite costs.
  TourCostMatrix m = PlanarCosts(5, 3);
  for (int a = 0; a <= 5; ++a) {
    if (a != 3) m.set(a, 3, kInf), m.set(3, a, kInf);
  }
  const TourResult ex = SolveOpenTourExhaustive(m);
  const TourResult r = SolveOpenTour(m);
  EXPECT_EQ(ex.cost.unreachable, 1);
  EXPECT_EQ(r.cost.unreachable, 1);
  EXPECT_EQ(r.order.back(), 3);
  EXPECT_TRUE(SameCost(r.cost, ex.cost));
  // Randomised: a fifth of the arcs unreachable; the solver matches the optimum's pair.
  int equal = 0;
  for (std::uint32_t seed = 0; seed < 200; ++seed) {
    TourCostMatrix q = RandomCosts(7, seed);
    std::mt19937 rng(seed + 5000);
    for (int a = 0; a <= 7; ++a)
      for (int b = 0; b <= 7; ++b)
        if (a != b && rng() % 5 == 0) q.set(a, b, kInf);
    const TourResult e = SolveOpenTourExhaustive(q), s = SolveOpenTour(q);
    EXPECT_EQ(s.cost.unreachable, e.cost.unreachable) << "seed " << seed;
    equal += SameCost(s.cost, e.cost);
  }
  std::printf("[ stats    ] N = 7, 20%% of the arcs unreachable: optimal %d of 200\n", equal);
  EXPECT_GE(equal, 190);
}

TEST(ViewTour, ScalesToTensOfNodes) {
  // 40 nodes: the result is no worse than nearest neighbour alone and a local optimum.
  const TourCostMatrix m = PlanarCosts(40, 11);
  const auto t0 = std::chrono::steady_clock::now();
  const TourResult timed = SolveOpenTour(m);
  std::printf("[ stats    ] N = 40 (planar): %.2f ms, %d local searches, %d moves\n",
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count(),
              timed.starts, timed.moves);
  TourOptions o;
  o.restarts = 0;
  o.kicks = 0;
  const TourResult r = SolveOpenTour(m);
  std::vector<int> nn = SolveOpenTour(m, o).order;
  EXPECT_FALSE(OpenTourCost(m, nn) < r.cost);
  EXPECT_EQ(r.order.size(), 40u);
}

}  // namespace
}  // namespace asu::planner
