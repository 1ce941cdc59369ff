// What both solution files share (internal): the run's keys (method, seed, bound, status, stop
// reason, time, statistics, version) and reading one back.
#pragma once

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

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
                       {"open_nodes", s.open_nodes},
                       {"depth_first_nodes", s.depth_first_nodes}};
  doc["version"] = version();
}

/// A JSON file, parsed; InputError naming the file when it cannot be opened or is not JSON.
inline nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not valid JSON (" + e.what() + ")");
  }
}

}  // namespace tspcn::io
