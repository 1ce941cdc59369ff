// Which targets a route through some points already touches (internal).
#pragma once

#include <span>
#include <vector>

#include "tspcn/instance.hpp"

namespace tspcn::exact {

/// Distance from the target to the route through points[k] for order[k] (0 when a leg meets it;
/// an open route's break has no legs).
double distance_to_tour(const Instance& instance, const Target& target, std::span<const int> order,
                        std::span<const Point> points);

/// The first of `candidates` farthest from the tour among those at distance > tolerance,
/// or -1 when the tour touches them all (within tolerance).
int farthest_untouched(const Instance& instance, std::span<const int> candidates,
                       std::span<const int> order, std::span<const Point> points, double tolerance);

/// Whether the tour touches every one of `candidates` (within tolerance); stops at the first
/// untouched one, starting the scan at `start` (the search passes its last untouched target).
bool touches_all(const Instance& instance, std::span<const int> candidates,
                 std::span<const int> order, std::span<const Point> points, double tolerance,
                 int& start);

}  // namespace tspcn::exact
