// Solves an ArcModel with CBC, adding a subtour-elimination cut for every subtour of the
// solution and solving again, until the solution is one tour or time runs out (internal).
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "milp/cbc_solver.hpp"
#include "seed_models/arc_model.hpp"

namespace tspcn::seed_models {

struct LoopOptions {
  /// Seconds left for the whole loop (<= 0: none).
  double time_limit = 0.0;
  bool log = false;
  /// A feasible solution of every round (e.g. a nearest-neighbour tour), or empty.
  std::vector<double> start;
  /// Add cuts and solve again while the solution has subtours (false: one solve, e.g. MTZ).
  bool add_cuts = true;
  const std::atomic<bool>* stop = nullptr;
  double memory_mb = 0.0;  ///< address-space limit of each CBC process (<= 0: none)
  /// Called after each round with a one-line summary.
  std::function<void(const std::string&)> report;
};

struct LoopOutcome {
  milp::CbcResult last;        ///< the last CBC solve
  std::vector<int> successor;  ///< of the last solution (empty if none)
  int rounds = 0;              ///< CBC solves
  int cuts = 0;                ///< subtour cuts added
  bool single_tour = false;    ///< the last solution is one tour
  double seconds = 0.0;
};

LoopOutcome solve_with_subtour_cuts(ArcModel& arcs, const LoopOptions& options);

}  // namespace tspcn::seed_models
