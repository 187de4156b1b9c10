// The order in which to visit view clusters: an open asymmetric travelling-salesman path from a
// fixed start (the robot) through every node once, not returning, over a cost matrix (travel
// distances; cost(a, b) may differ from cost(b, a)). FUEL, TARE and RACER order their viewpoint
// clusters this way; for the tens of clusters a house has, a construction plus local search is
// enough (ROS-free, no solver library).
//
// Costs: index 0 is the start, 1..N the nodes. A non-finite cost (NaN, +inf: unreachable) is an
// arc to avoid: a tour's cost is the pair (arcs without a finite cost, length of the others),
// compared lexicographically, so a tour with fewer unreachable arcs is always better and no
// arithmetic ever meets an infinity.
//
// SolveOpenTour: starts from the warm start (the previous replanning's order, when given), from
// nearest neighbour (ties broken by seeded keys) and from `restarts` seeded random orders; each
// is improved by local search until no move improves it, and the best is then kicked (iterated
// local search, TourOptions::kicks):
//   2-opt: reverse a stretch of the path (asymmetric: the stretch's arcs are taken backwards);
//   Or-opt: move a stretch of 1 to 3 nodes elsewhere, as it is or reversed.
// Every pass applies the best move of the whole neighbourhood (ties: the first in scan order),
// so the result depends on the costs, the warm start and the seed only. The best local optimum
// wins (ties: the earlier start, the warm start first). SolveOpenTourExhaustive enumerates all
// orders (tests, N <= 10).
#pragma once

#include <cstdint>
#include <vector>

namespace asu::planner {

struct TourCost {
  int unreachable = 0;  // arcs whose cost is not finite
  double length = 0.0;  // the sum of the finite ones
  bool operator<(const TourCost& o) const {
    return unreachable != o.unreachable ? unreachable < o.unreachable : length < o.length;
  }
  TourCost operator+(const TourCost& o) const { return {unreachable + o.unreachable, length + o.length}; }
  TourCost operator-(const TourCost& o) const { return {unreachable - o.unreachable, length - o.length}; }
};

// (N + 1) x (N + 1) costs, row = from, column = to; 0 = the start, 1..N the nodes. A new matrix
// has every cost +inf (unreachable) but the diagonal (0).
class TourCostMatrix {
 public:
  explicit TourCostMatrix(int nodes = 0);
  int nodes() const { return nodes_; }
  double at(int from, int to) const { return cost_[static_cast<std::size_t>(from) * (nodes_ + 1) + to]; }
  void set(int from, int to, double cost) {
    cost_[static_cast<std::size_t>(from) * (nodes_ + 1) + to] = cost;
  }
  TourCost arc(int from, int to) const;  // {1, 0} when not finite

 private:
  int nodes_ = 0;
  std::vector<double> cost_;
};

struct TourOptions {
  std::uint32_t seed = 1;  // tie-breaking of the construction and the random starts
  int restarts = 5;        // seeded random starts besides the warm start and nearest neighbour
  // Then iterated local search: this many seeded double-bridge kicks of the best order (three
  // cuts, A B C D -> A C B D: no stretch reversed, a move 2-opt and Or-opt cannot undo in one
  // step), each followed by local search, kept when better.
  int kicks = 20;
  int max_passes = 100000; // a bound on improving moves per start (never reached in practice)
};

struct TourResult {
  std::vector<int> order;  // the nodes 1..N in visiting order (empty for N = 0)
  TourCost cost;
  int starts = 0;          // local searches run (starts and kicks)
  int moves = 0;           // improving moves applied, over all starts
};

// The cost of start -> order[0] -> ... -> order.back().
TourCost OpenTourCost(const TourCostMatrix& costs, const std::vector<int>& order);

// warm_start: a permutation of 1..N (ignored when it is not one).
TourResult SolveOpenTour(const TourCostMatrix& costs, const TourOptions& options = TourOptions(),
                         const std::vector<int>* warm_start = nullptr);

// The optimum by enumeration (ties: the lexicographically first order). N <= 10 (asserted).
TourResult SolveOpenTourExhaustive(const TourCostMatrix& costs);

// Local search alone, from the given order (a permutation of 1..N): the improved order.
std::vector<int> ImproveOpenTour(const TourCostMatrix& costs, std::vector<int> order,
                                 int max_passes = 100000, int* moves = nullptr);

}  // namespace asu::planner
