// Putting targets back on a tour's legs where their detours cost least: the search's
// ruin-and-recreate, its random first orders and its compress rounds use these (the detour on one
// leg, with an open route's break, is tour::detour_on_leg).
#pragma once

#include <limits>
#include <vector>

#include "heuristic/neighbor_lists.hpp"
#include "heuristic/tour_state.hpp"
#include "tspcn/instance.hpp"

namespace tspcn::heuristic {

/// Where a target goes: after `after` (-1: nowhere yet), at `point`, at this extra length.
struct LegChoice {
  int after = -1;
  double cost = std::numeric_limits<double>::infinity();
  Point point{};
};

/// The leg next to one of `id`'s neighbours on the tour (the legs before and after each) where
/// its detour is least; after = -1 when none of them is on the tour.
LegChoice cheapest_leg_near(const Instance& instance, const NeighborLists& neighbors,
                            const TourState& tour, int id);

/// Inserts `id` (not on the tour) where its detour is least: on the legs next to its neighbours,
/// on every leg when none of them is on the tour. Its point becomes the detour's point.
void insert_cheapest(const Instance& instance, const NeighborLists& neighbors, TourState& tour,
                     int id);

/// Inserts every target of `ids` (none on the tour) on the leg next to one of its neighbours
/// where its detour is least, in waves: all targets with a neighbour on the tour at once (several
/// on one leg in their order along it), then those with a neighbour among the inserted, ...
/// O(n log n) per wave, not O(n) per target.
void insert_all_cheapest(const Instance& instance, const NeighborLists& neighbors, TourState& tour,
                         std::vector<int> ids);

}  // namespace tspcn::heuristic
