// The fixed-order tour optimizer: the shortest closed tour visiting the targets in a given order.
// On an open route (route.hpp) the order is the route's cycle, and solve() gives the shortest
// path: the legs of the break are not there.
//
// For an order (t_0, ..., t_{m-1}) it minimises sum_i |p_{i+1} - p_i| (indices cyclic) over points
// p_i inside target t_i: a convex (for disks and balls second-order cone) program, each target's
// set entering through its shape's barrier terms. It is solved by a primal barrier
// path-following Newton method whose Newton systems are (cyclic) block-tridiagonal, so a step
// costs O(m). Every result carries a certified lower bound for the order: with the leg
// directions w_i (|w_i| <= 1) of the final iterate and h_i the support function of target t_i,
//   -sum_i h_i(w_i - w_{i-1})      (for a disk: c_i . (w_{i-1} - w_i) - r_i |w_{i-1} - w_i|)
// is at most the length of every closed tour visiting the targets in that order; it is evaluated
// with its floating-point rounding error bounded and subtracted.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "tspcn/instance.hpp"

namespace tspcn {

struct FixedOrderOptions {
  /// Stop when (length - lower_bound) <= relative_gap * length.
  double relative_gap = 1e-9;
  int max_newton_steps = 400;
  /// A warm solve starts the barrier weight at this fraction of a cold solve's. The branch and
  /// bound uses 0.1 (measured on its nodes: 23 Newton steps per solve at 0.1, 53 at 0.01, 126 at
  /// 0.001); the heuristic's tuning was measured with 0.01.
  double warm_mu_factor = 1e-2;
  /// The active-set phase (2D; routes whose free targets are disks): a window, and a warm solve of
  /// a closed route, are first solved on a guessed active set (corners held on their circles and
  /// moved by their angles, straight points on their legs, vertices where two circles meet:
  /// Newton's method on a tridiagonal system, src/tour/boundary_newton.hpp); kept where its KKT
  /// test holds (a whole route: where the certificate closes the gap), else the barrier method.
  /// Same optima to the gap. Whole-route attempts are made while most of them succeed (else one
  /// in 128: a failure costs about a barrier solve). On 1000 random disks a 2-opt or Or-opt move
  /// re-solved whole and certified: 1.1-1.8 ms against 5.6-5.8 ms
  /// (bench/results/optimizer-active-set.txt). Off by default: the heuristic's 10 s runs of the
  /// 12 hardest Mennell instances were no shorter with it (bench/results/active-set.md); the
  /// branch and bound turns it on for its nodes (bench/results/exact-active-set-96dc3b3.md).
  bool active_set = false;
};

struct OrderOptimum {
  std::vector<Point> points;  ///< points[k] lies in target order[k]
  double length = 0.0;        ///< length of the closed tour (solve_path: the path) through points
  double lower_bound = 0.0;   ///< certified: no tour in this order is shorter
  int newton_steps = 0;
  bool converged = false;  ///< the requested gap was reached
  /// solve_or_prune stopped early: lower_bound >= its level (points feasible, not optimal).
  bool pruned = false;
  /// The certificate's leg directions: directions[k] for the leg from points[k] to the next point
  /// (closed routes only; empty on an open route). They let solve_local() re-solve a changed
  /// order without solving it whole.
  std::vector<Point> directions;
  /// solve_local(): the points its windows re-optimised, summed over its widenings (the order's
  /// size added when it solved the whole order).
  int window_points = 0;
};

class FixedOrderOptimizer {
 public:
  explicit FixedOrderOptimizer(const Instance& instance, FixedOrderOptions options = {});
  ~FixedOrderOptimizer();
  FixedOrderOptimizer(FixedOrderOptimizer&&) noexcept;
  FixedOrderOptimizer& operator=(FixedOrderOptimizer&&) noexcept;

  /// Cold solve from the centers. `order` holds distinct target ids: on an open route a cycle
  /// holding the route's break (Route::break_at), whose legs do not count.
  OrderOptimum solve(std::span<const int> order);
  /// Warm solve: start from warm[k], a point in target order[k] (e.g. the previous solution's
  /// point of that target after a change of order).
  OrderOptimum solve(std::span<const int> order, std::span<const Point> warm);

  /// The shortest open path visiting the targets in this order, from order.front() to
  /// order.back() (no leg back), with its certified lower bound; warm points optional.
  OrderOptimum solve_path(std::span<const int> order, std::span<const Point> warm = {});

  /// Warm solve that stops as soon as its certified lower bound reaches `level` (a branch and
  /// bound's pruning level): then `pruned` is set and the points are feasible but not optimal.
  OrderOptimum solve_or_prune(std::span<const int> order, std::span<const Point> warm,
                              double level);

  /// Re-solve after a local change of the order (a 2-opt or Or-opt move, an insertion), with the
  /// certificate of solve(): `points` and `directions` are a certified optimum's (OrderOptimum)
  /// carried over to `order` (a leg the change reversed: its direction negated), right except
  /// next to the positions `changed` (a new leg's direction may be anything, e.g. zero). Windows
  /// around the changed positions are re-optimised with the rest fixed and widened until the
  /// certificate of the whole order closes the gap; the whole order is solved (warm) when they
  /// would hold half of it, or on an open route. Same result as solve(order, points), to the gap.
  OrderOptimum solve_local(std::span<const int> order, std::span<const Point> points,
                           std::span<const Point> directions, std::span<const int> changed);

  /// Re-optimises only points[first .. first+count-1] (positions taken cyclically) with every
  /// other point held fixed, to about `relative_accuracy` of the window's length. Returns the new
  /// length of the whole route. For the search's local moves. On an open route a window over the
  /// free-end node's legs is solved whole.
  double optimize_window(std::span<const int> order, std::span<Point> points, int first, int count,
                         double relative_accuracy = 1e-7);

  const Instance& instance() const { return *instance_; }
  const FixedOrderOptions& options() const { return options_; }

  struct Workspace;  // buffers reused between calls (opaque)

 private:
  OrderOptimum solve_route(std::span<const int> order, std::span<const Point> warm, double level);

  const Instance* instance_;
  FixedOrderOptions options_;
  std::unique_ptr<Workspace> work_;
};

/// What solve_local() starts from after a change of order.
struct CarriedOver {
  std::vector<Point> points;      ///< points[k] for order[k]
  std::vector<Point> directions;  ///< directions[k] for the leg from order[k] to the next
  std::vector<int> changed;       ///< the positions at the ends of the legs that are new
};

/// The optimum `previous` of `previous_order` carried over to `order` (a closed route through the
/// same targets, some moved; a target new to it starts at its anchor): each target's point, each
/// leg's direction where the leg was there before (negated where it is reversed), zero and both
/// ends named as changed where it is new.
CarriedOver carry_over(const Instance& instance, std::span<const int> previous_order,
                       const OrderOptimum& previous, std::span<const int> order);

/// The certified lower bound for an order from leg directions: directions[i] is w_i for the leg
/// from order[i] to order[i+1] (cyclic); each is scaled into the unit ball if needed (on an open
/// route those of the break's legs are taken as zero).
double certified_order_bound(const Instance& instance, std::span<const int> order,
                             std::span<const Point> directions);

}  // namespace tspcn
