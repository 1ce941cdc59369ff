// Strengthens an ArcModel before branch and bound: its LP relaxation is solved with CLP and every
// violated subtour cut (connected components, then light minimum cuts of the support graph) is
// added, until none is violated (internal). CLP runs in a child process (milp/child_process.hpp) so
// that the time limit and a stop request hold inside a long LP solve.
#pragma once

#include <atomic>

#include "seed_models/arc_model.hpp"

namespace tspcn::seed_models {

struct LpCutsOutcome {
  int rounds = 0;
  int cuts = 0;
  double bound = 0.0;      ///< the final LP value: a lower bound on the model's optimum
  bool abandoned = false;  ///< out of time before CLP finished an LP: no cuts were added
};

/// Adds the cuts to `arcs`. Stops after `time_limit` seconds (<= 0: none) or once `stop` is set;
/// CLP's process may take `memory_mb` MiB of address space (<= 0: no limit).
LpCutsOutcome add_lp_subtour_cuts(ArcModel& arcs, double time_limit,
                                  const std::atomic<bool>* stop = nullptr, double memory_mb = 0.0);

}  // namespace tspcn::seed_models
