// The fleet search's perturbation: a group of nearby targets (a random target and its nearest,
// taken from whichever routes hold them) is taken out and each is put back, in random order,
// where the plan's score grows least (any leg of any route, an empty route included). Whole
// groups change routes this way, which single moves between two routes rarely do.
#pragma once

#include <random>
#include <vector>

#include "fleet/plan.hpp"
#include "fleet/plan_legs.hpp"
#include "heuristic/neighbor_lists.hpp"

namespace tspcn::fleet {

/// Regroups `count` targets around one drawn from the longest route (every other time) or from
/// all; returns the indices of the routes it changed. Points are held (the caller re-optimises).
std::vector<int> regroup(Plan& plan, const Objective& objective, const PlanLegs& legs,
                         const heuristic::NeighborLists& neighbors, int count,
                         std::mt19937_64& rng);

}  // namespace tspcn::fleet
