// A convex mixed-integer nonlinear program (a milp::Model with quadratic rows) solved by COIN-OR
// Bonmin (internal). Each quadratic row is handed to Bonmin in a convex, smooth form: a row with
// positive squares only (sum c x^2 + linear <= upper) as it is; a second-order cone row
// x_1^2 + ... + x_k^2 - t^2 <= 0 (t >= 0) as sqrt(x_1^2 + ... + x_k^2 + eps^2) - t <= eps, which
// every point of the cone satisfies and which lets t fall short of |x| by at most eps (a
// relaxation: Bonmin's bound stays a bound). Bonmin runs in a child process
// (milp/child_process.hpp), so that the time limit and a stop request hold inside its steps.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "milp/model.hpp"

namespace tspcn::milp {

struct MinlpOptions {
  double time_limit = 0.0;  ///< seconds; 0: none
  /// "B-OA" (outer approximation) or "B-BB" (NLP branch and bound). (Bonmin's B-Hyb aborts on
  /// an assertion inside Cbc on a 6-circle T0: not offered.)
  std::string algorithm = "B-OA";
  double cone_epsilon = 1e-9;  ///< eps of the cone rows, in the model's length unit
  bool log = false;  ///< Bonmin's own output on stdout (else stdout is silenced while it runs)
  /// When it becomes true (or the time limit passes), Bonmin is asked to stop: its branch and
  /// bound ends at its next node with its best solution (which then proves nothing: status
  /// "feasible" or "none"); one that has not answered 0.25 s later is killed (status "none").
  const std::atomic<bool>* stop = nullptr;
  double memory_mb = 0.0;  ///< address-space limit of the Bonmin process (<= 0: none)
};

struct MinlpResult {
  /// "optimal" (proven by Bonmin), "feasible" (a solution, not proven), "infeasible", or "none"
  /// (stopped without a solution).
  std::string status = "none";
  std::vector<double> x;  ///< the best solution (empty when none)
  double objective = 0.0;
  double bound = 0.0;  ///< Bonmin's lower bound
  long nodes = 0;
};

MinlpResult solve_minlp(const Model& model, const MinlpOptions& options);

}  // namespace tspcn::milp
