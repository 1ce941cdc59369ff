// The exact method: best-first branch and bound over partial visiting orders (internal).
//
// A node is a cyclic order of some targets; its bound is the certified lower bound of the
// fixed-order optimizer for the shortest closed tour through them in that order. Every completion
// visits them in the same cyclic order, and dropping the other targets' points only shortens a
// tour, so the bound holds for the whole subtree. A node whose optimal tour touches every target
// is complete (its tour, with the touched targets inserted where it crosses them, is feasible).
// Otherwise the untouched target farthest from its tour is inserted at every position: the
// children partition the node's completions.
// Each child first gets a certified bound from the parent's tour alone (InsertionBounds): a
// child it prunes is never solved, and their smallest bounds the node before it is expanded.
// With options.threads > 1 a batch of open nodes comes off the heap at a time and each thread
// processes its share (solve, scan, look-ahead, primal heuristic); the search's own thread then
// applies what they found in the order they came off: the same threads and node budget give
// the same result.
#pragma once

#include <vector>

#include "heuristic/search_clock.hpp"
#include "tspcn/instance.hpp"
#include "tspcn/solve_types.hpp"

namespace tspcn::exact {

struct ExactOutcome {
  std::vector<int> order;  ///< of the ids, in visiting order
  std::vector<Point> points;
  double length = 0.0;
  double lower_bound = 0.0;  ///< certified
  std::string stop_reason;   ///< "complete" (gap closed), "time limit", "memory limit", ...
  long nodes = 0, open_nodes = 0;
  long depth_first_nodes = 0;  ///< nodes evaluated depth first (the open nodes' memory full)
  SolveStatistics statistics;
};

/// Solves over the targets `ids` (the others are served by them), from the incumbent tour
/// `incumbent` (visiting order of ids with its points; may be empty).
ExactOutcome branch_and_bound(const Instance& instance, const std::vector<int>& ids,
                              const std::vector<int>& incumbent_order,
                              const std::vector<Point>& incumbent_points,
                              const SolveOptions& options, heuristic::SearchClock& clock);

}  // namespace tspcn::exact
