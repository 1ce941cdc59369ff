// The paper's model T0 solved: the convex MINLP that `export-model --model t0` writes, built in
// memory and solved by COIN-OR Bonmin (internal; reached through tspcn::solve, method "t0").
#pragma once

#include "heuristic/search_clock.hpp"
#include "tspcn/instance.hpp"
#include "tspcn/solve_types.hpp"

namespace tspcn::seed_models {

/// Most targets T0 is built for: it has N(N - 1) binaries and as many cones, and Bonmin solves an
/// NLP at every node (see docs/paper-methods.md for the times measured).
inline constexpr std::size_t kMaxT0Targets = 100;

/// Bonmin's tour, its points re-optimised for its order by the fixed-order optimizer (never
/// longer); status "optimal" only when Bonmin proves it. Circles and closed tours only.
SolveResult solve_t0(const Instance& instance, const SolveOptions& options,
                     const heuristic::SearchClock& clock);

}  // namespace tspcn::seed_models
