// Branch and cut with CBC (internal): a model whose rows are incomplete. A family too large to
// state (subtour cuts, say) is separated from the LP solution at every node, and every integer
// solution is checked against it before CBC takes it. Runs in a child process like
// solve_with_cbc, with the same time limit, stop request and memory limit.
#pragma once

#include <atomic>
#include <functional>
#include <vector>

#include "milp/cbc_solver.hpp"
#include "milp/model.hpp"

namespace tspcn::milp {

/// lower <= sum terms <= upper, valid for every feasible solution.
struct LazyRow {
  std::vector<Term> terms;
  double lower = -kInfinity, upper = kInfinity;
};

/// The rows of the family that `values` (one per column), the LP solution of a node at `depth`
/// (0: the root), violates. For an integral `values`, none means that it is a feasible solution;
/// for a fractional one the separator may leave out rows that are costly to find or to carry.
/// Called in the child process.
using Separator = std::function<std::vector<LazyRow>(const std::vector<double>& values, int depth)>;

struct BranchCutOptions {
  double time_limit = 0.0;  ///< seconds, <= 0: none
  bool log = false;         ///< CBC's own progress log on stdout
  const std::atomic<bool>* stop = nullptr;
  double overrun = 0.05;  ///< as in CbcOptions
  /// As in CbcOptions, longer: a node's cut round (an LP re-solve with dense rows, Gomory and
  /// zero-half cuts) can take longer than 0.25 s before CBC looks at its stop request.
  double grace = 1.0;
  double memory_mb = 0.0;
  /// Only solutions with a smaller objective are searched for (a known solution's value), or
  /// +infinity. CBC then finds no solution when that one is optimal: status "infeasible".
  double cutoff = kInfinity;
  /// Per column, its branching priority (smaller first), or empty for CBC's default.
  std::vector<int> priorities;
};

/// Throws std::invalid_argument if the model has quadratic constraints or the priorities the
/// wrong size.
CbcResult solve_with_branch_and_cut(const Model& model, const Separator& separator,
                                    const BranchCutOptions& options);

}  // namespace tspcn::milp
