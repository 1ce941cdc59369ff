// Solves a Model (linear part only) with COIN-OR CBC (internal).
#pragma once

#include <string>
#include <vector>

#include "milp/model.hpp"

namespace tspcn::milp {

struct CbcOptions {
  double time_limit = 0.0;  ///< seconds, <= 0: none
  bool log = false;         ///< CBC's own progress log on stdout
  /// A feasible starting solution (all variables), or empty.
  std::vector<double> start;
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
