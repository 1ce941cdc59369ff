// What both solution files record about a run (internal): method, seed, bound, status, stop
// reason, time, statistics and version.
#pragma once

#include <nlohmann/json.hpp>

#include "tspcn/solve.hpp"

namespace tspcn::io {

/// Adds the run's keys to a solution document.
inline void add_run_keys(nlohmann::json& doc, const SolveResult& result) {
  using nlohmann::json;
  const SolveStatistics& s = result.statistics;
  doc["method"] = result.method;
  doc["seed"] = result.seed;
  doc["lower_bound"] = result.lower_bound ? json(*result.lower_bound) : json(nullptr);
  doc["status"] = result.status;
  doc["stop_reason"] = result.stop_reason;
  doc["time_seconds"] = s.seconds;
  doc["statistics"] = {{"iterations", s.iterations},
                       {"improvements", s.improvements},
                       {"first_tour_seconds", s.first_tour_seconds},
                       {"starts", s.starts},
                       {"dominated_targets", s.dominated_targets},
                       {"optimizer_calls", s.optimizer_calls},
                       {"newton_steps", s.newton_steps},
                       {"milp_solves", s.milp_solves},
                       {"subtour_cuts", s.subtour_cuts},
                       {"milp_nodes", s.milp_nodes},
                       {"open_nodes", s.open_nodes}};
  doc["version"] = version();
}

}  // namespace tspcn::io
