// What the two CBC drivers (cbc_solver: a whole model; cbc_branch_and_cut: a model with lazy rows)
// share (internal): loading a Model into CLP, ending CBC's search on the parent's request, and
// the answer the CBC child process sends back.
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include "milp/cbc_solver.hpp"
#include "milp/child_process.hpp"
#include "milp/model.hpp"

class CbcModel;
class OsiClpSolverInterface;

namespace tspcn::milp {

/// Loads the linear part of `model` (columns, rows, objective, integrality) into `solver`.
void load_model(const Model& model, OsiClpSolverInterface& solver);

/// Passes CBC an event handler that ends its search at the next event once the parent process
/// has asked the child to stop (stop_requested()). The handler lives as long as the process.
void stop_on_request(CbcModel& cbc);

/// The child's limits for a CBC run of `time_limit` seconds (<= 0: none): asked to stop
/// `overrun` seconds after it, killed `grace` seconds after that.
ChildLimits cbc_child_limits(double time_limit, double overrun, double grace,
                             const std::atomic<bool>* stop, double memory_mb);

/// In the child: how CBC ended, its numbers and its best solution (of `n` columns).
std::string encode_answer(const CbcModel& cbc, int n);
/// In the child: the answer of a run stopped before CBC's search began (by the time limit, or
/// else by the parent's request), without a solution, with the bound proven so far.
std::string encode_unsearched_answer(bool out_of_time, double bound);

/// The same, CBC's best solution (of CBC's columns) given as the model's values by `expand`,
/// and the bound no lower than `known_bound` (one proven before CBC ran).
std::string encode_answer(const CbcModel& cbc,
                          const std::function<std::vector<double>(const double*)>& expand,
                          double known_bound);

/// In the parent: the result from the child's outcome (status text as CbcResult documents it);
/// throws std::runtime_error if the child failed. `seconds` is left 0.
CbcResult decode_answer(const ChildOutcome& child, int n);

}  // namespace tspcn::milp
