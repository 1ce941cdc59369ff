#include "milp/cbc_solver.hpp"

#include <coin/Cbc_C_Interface.h>

#include <chrono>
#include <coin/CoinFinite.hpp>
#include <memory>
#include <stdexcept>
#include <string>

namespace tspcn::milp {

CbcResult solve_with_cbc(const Model& model, const CbcOptions& options) {
  if (!model.quadratics().empty())
    throw std::invalid_argument("CBC solves linear models only (this one has quadratic rows)");
  const auto start = std::chrono::steady_clock::now();
  const auto& vars = model.variables();
  const auto& rows = model.constraints();
  const int n = static_cast<int>(vars.size());
  const int m = static_cast<int>(rows.size());
  // Column-major matrix for Cbc_loadProblem.
  std::vector<int> count(n + 1, 0);
  for (const Constraint& c : rows)
    for (const Term& t : c.terms) ++count[t.variable + 1];
  std::vector<CoinBigIndex> col_start(n + 1, 0);
  for (int j = 0; j < n; ++j) col_start[j + 1] = col_start[j] + count[j + 1];
  std::vector<int> fill(col_start.begin(), col_start.end() - 1);
  std::vector<int> row_index(col_start[n]);
  std::vector<double> value(col_start[n]);
  for (int i = 0; i < m; ++i)
    for (const Term& t : rows[i].terms) {
      row_index[fill[t.variable]] = i;
      value[fill[t.variable]++] = t.coefficient;
    }
  std::vector<double> col_lo(n), col_up(n), obj(n), row_lo(m), row_up(m);
  for (int j = 0; j < n; ++j) {
    col_lo[j] = vars[j].lower == -kInfinity ? -COIN_DBL_MAX : vars[j].lower;
    col_up[j] = vars[j].upper == kInfinity ? COIN_DBL_MAX : vars[j].upper;
    obj[j] = vars[j].objective;
  }
  for (int i = 0; i < m; ++i) {
    row_lo[i] = rows[i].lower == -kInfinity ? -COIN_DBL_MAX : rows[i].lower;
    row_up[i] = rows[i].upper == kInfinity ? COIN_DBL_MAX : rows[i].upper;
  }

  std::unique_ptr<Cbc_Model, void (*)(Cbc_Model*)> cbc(Cbc_newModel(), Cbc_deleteModel);
  Cbc_loadProblem(cbc.get(), n, m, col_start.data(), row_index.data(), value.data(), col_lo.data(),
                  col_up.data(), obj.data(), row_lo.data(), row_up.data());
  for (int j = 0; j < n; ++j)
    if (vars[j].integer) Cbc_setInteger(cbc.get(), j);
  Cbc_setLogLevel(cbc.get(), options.log ? 1 : 0);
  if (!options.log) Cbc_setParameter(cbc.get(), "slogLevel", "0");
  // Limits by the wall clock (CBC counts CPU seconds by default, which run slower than the clock
  // on a busy machine).
  Cbc_setParameter(cbc.get(), "timeMode", "elapsed");
  if (options.time_limit > 0.0) Cbc_setMaximumSeconds(cbc.get(), options.time_limit);
  if (!options.start.empty()) {
    if (static_cast<int>(options.start.size()) != n)
      throw std::invalid_argument("CBC start solution has the wrong size");
    std::vector<int> index(n);
    for (int j = 0; j < n; ++j) index[j] = j;
    Cbc_setMIPStartI(cbc.get(), n, index.data(), options.start.data());
  }
  Cbc_solve(cbc.get());

  CbcResult result;
  const double* best = Cbc_bestSolution(cbc.get());
  result.has_solution = best != nullptr;
  if (best) {
    result.values.assign(best, best + n);
    result.objective = Cbc_getObjValue(cbc.get());
  }
  result.best_bound = Cbc_getBestPossibleObjValue(cbc.get());
  result.nodes = Cbc_getNodeCount(cbc.get());
  if (Cbc_isProvenOptimal(cbc.get()))
    result.status = "optimal";
  else if (Cbc_isProvenInfeasible(cbc.get()))
    result.status = "infeasible";
  else if (Cbc_isSecondsLimitReached(cbc.get()))
    result.status = result.has_solution ? "time limit" : "time limit, no solution";
  else
    result.status = "stopped";
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace tspcn::milp
