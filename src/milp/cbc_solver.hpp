// Solves a Model (linear part only) with COIN-OR CBC (internal). CBC runs in a child process
// (milp/child_process.hpp), so that the time limit and a stop request hold inside CBC's own steps.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "milp/model.hpp"

namespace tspcn::milp {

struct CbcOptions {
  double time_limit = 0.0;  ///< seconds, <= 0: none
  bool log = false;         ///< CBC's own progress log on stdout
  /// A feasible starting solution (all variables), or empty.
  std::vector<double> start;
  /// Set from another thread (or a signal handler): CBC ends at its next node with its best
  /// solution (status "stopped").
  const std::atomic<bool>* stop = nullptr;
  /// CBC stops itself at `time_limit`; one that has not `overrun` seconds later is asked to, and
  /// one that has not answered `grace` seconds after that is killed (no solution).
  double overrun = 0.05;
  double grace = 0.25;
  double memory_mb = 0.0;  ///< address-space limit of the CBC process (<= 0: none)
};

struct CbcResult {
  /// "optimal", "time limit" (stopped with a solution), "time limit, no solution",
  /// "infeasible", or "stopped" (abandoned, with or without a solution).
  std::string status;
  bool has_solution = false;
  double objective = 0.0;   ///< of the best integer solution
  double best_bound = 0.0;  ///< CBC's proven bound on the optimum
  std::vector<double> values;
  long nodes = 0;
  double seconds = 0.0;
};

/// Throws std::invalid_argument if the model has quadratic constraints.
CbcResult solve_with_cbc(const Model& model, const CbcOptions& options);

}  // namespace tspcn::milp
