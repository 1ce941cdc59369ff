// Model T2, phase two of the two-phase method: the order from T1 fixed, each point moves inside
// its circle and the bounding box of the sector T1 chose; minimise the tour length (internal).
#pragma once

#include <span>
#include <vector>

#include "tspcn/instance.hpp"

namespace tspcn::seed_models {

struct PhaseTwoResult {
  std::vector<Point> points;  ///< points[k] for order[k]
  double length = 0.0;
  int newton_steps = 0;
};

/// arc[k] is the arc (of `arcs`) T1 chose for target order[k]; `t1_points` its T1 points, a
/// feasible solution: the result is never longer. Solved by the barrier path-following method of
/// the fixed-order optimizer with the box barriers added, to a relative gap of about 1e-9.
PhaseTwoResult optimize_in_sectors(const Instance& instance, std::span<const int> order,
                                   std::span<const int> arc, int arcs,
                                   std::span<const Point> t1_points);

}  // namespace tspcn::seed_models
