// Strengthens an ArcModel before branch and bound: its LP relaxation is solved with CLP and every
// violated subtour cut (connected components, then light minimum cuts of the support graph) is
// added, until none is violated (internal).
#pragma once

#include "seed_models/arc_model.hpp"

namespace tspcn::seed_models {

struct LpCutsOutcome {
  int rounds = 0;
  int cuts = 0;
  double bound = 0.0;  ///< the final LP value: a lower bound on the model's optimum
};

/// Adds the cuts to `arcs`. Stops after `time_limit` seconds (<= 0: none).
LpCutsOutcome add_lp_subtour_cuts(ArcModel& arcs, double time_limit);

}  // namespace tspcn::seed_models
