// One vehicle's route made as short as its stops allow: the points by the fixed-order
// optimizer (warm, from the route's points), and the order by the single-route search of
// heuristic/ on the route's own targets (polish). Both minimise length alone; with windows a
// change is taken only if the route gets no later (schedule.hpp), so they never break a window.
#pragma once

#include <cstdint>

#include "fleet/plan.hpp"
#include "fleet/route_ends.hpp"
#include "fleet/schedule.hpp"
#include "heuristic/search_clock.hpp"
#include "tspcn/fixed_order_optimizer.hpp"

namespace tspcn::fleet {

class RouteOptimizer {
 public:
  RouteOptimizer(const Instance& instance, const RouteEnds& ends, const Schedule& schedule);

  /// The best points for the route's order (never longer than the route's own points, nor
  /// later); sets the route's length and lateness.
  void optimize_points(VehicleRoute& route);
  /// A better order and points for the route's stops: the single-route search over the route's
  /// targets for `iterations` iterations (every order when they are few; deterministic for a
  /// seed), stopped early by `clock` (the fleet search's). Never longer or later than before.
  void polish(VehicleRoute& route, long iterations, std::uint64_t seed,
              const heuristic::SearchClock& clock, const SolveOptions& options);

  long optimizer_calls() const { return calls_; }
  long newton_steps() const { return steps_; }

 private:
  // Whether a route of this length and lateness replaces one of route's.
  static bool takes(const VehicleRoute& route, double length, double lateness);

  const Instance* instance_;
  const RouteEnds* ends_;
  const Schedule* schedule_;
  FixedOrderOptimizer optimizer_;
  long calls_ = 0, steps_ = 0;
};

}  // namespace tspcn::fleet
