#include "milp/cbc_solver.hpp"

#include <fmt/format.h>

#include <chrono>
#include <coin/CbcEventHandler.hpp>
#include <coin/CbcModel.hpp>
#include <coin/CbcSolver.hpp>
#include <coin/CoinFinite.hpp>
#include <coin/OsiClpSolverInterface.hpp>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

#include "milp/child_process.hpp"

namespace tspcn::milp {
namespace {

// Ends CBC's search at its next event once the parent process has asked it to stop.
class StopOnRequest : public CbcEventHandler {
 public:
  using CbcEventHandler::CbcEventHandler;
  CbcAction event(CbcEvent) override { return stop_requested() ? stop : noAction; }
  CbcEventHandler* clone() const override { return new StopOnRequest(*this); }
};

enum class Ending : int { optimal, infeasible, seconds, stopped };

// The answer of the CBC process: how it ended, the numbers, then the values.
std::string encode(const CbcModel& cbc, int n) {
  AnswerWriter out;
  Ending ending = Ending::stopped;
  if (cbc.isProvenOptimal())
    ending = Ending::optimal;
  else if (cbc.isProvenInfeasible())
    ending = Ending::infeasible;
  else if (cbc.isSecondsLimitReached())
    ending = Ending::seconds;
  const double* best = cbc.bestSolution();
  out.put(ending).put(best ? cbc.getObjValue() : 0.0).put(cbc.getBestPossibleObjValue());
  out.put(static_cast<long>(cbc.getNodeCount()));
  out.put_all(best ? std::vector<double>(best, best + n) : std::vector<double>{});
  return out.take();
}

// Runs in the child process.
std::string run_cbc(const Model& model, const CbcOptions& options) {
  const auto& vars = model.variables();
  const auto& rows = model.constraints();
  const int n = static_cast<int>(vars.size());
  const int m = static_cast<int>(rows.size());
  // Column-major matrix for loadProblem.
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

  OsiClpSolverInterface solver;
  solver.loadProblem(n, m, col_start.data(), row_index.data(), value.data(), col_lo.data(),
                     col_up.data(), obj.data(), row_lo.data(), row_up.data());
  for (int j = 0; j < n; ++j)
    if (vars[j].integer) solver.setInteger(j);
  solver.messageHandler()->setLogLevel(options.log ? 1 : 0);
  CbcModel cbc(solver);
  CbcSolverUsefulData data;
  CbcMain0(cbc, data);
  const StopOnRequest handler;
  cbc.passInEventHandler(&handler);
  if (!options.start.empty()) {
    if (static_cast<int>(options.start.size()) != n)
      throw std::invalid_argument("CBC start solution has the wrong size");
    std::vector<std::pair<std::string, double>> start;
    start.reserve(n);
    for (int j = 0; j < n; ++j) start.emplace_back(solver.getColName(j), options.start[j]);
    cbc.setMIPStart(start);
  }
  // Limits by the wall clock (CBC counts CPU seconds by default, which run slower than the clock
  // on a busy machine).
  std::vector<std::string> args = {"tspcn", "-timeMode=elapsed",
                                   fmt::format("-log={}", options.log ? 1 : 0),
                                   fmt::format("-slogLevel={}", options.log ? 1 : 0)};
  if (options.time_limit > 0.0) args.push_back(fmt::format("-seconds={:.6f}", options.time_limit));
  args.push_back("-solve");
  args.push_back("-quit");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  CbcMain1(
      static_cast<int>(argv.size()), argv.data(), cbc, [](CbcModel*, int) { return 0; }, data);
  return encode(cbc, n);
}

}  // namespace

CbcResult solve_with_cbc(const Model& model, const CbcOptions& options) {
  if (!model.quadratics().empty())
    throw std::invalid_argument("CBC solves linear models only (this one has quadratic rows)");
  if (!options.start.empty() && options.start.size() != model.variables().size())
    throw std::invalid_argument("CBC start solution has the wrong size");
  const auto start = std::chrono::steady_clock::now();
  const int n = static_cast<int>(model.variables().size());
  ChildLimits limits;
  limits.seconds = options.time_limit > 0.0 ? options.time_limit + options.overrun : 0.0;
  limits.stop = options.stop;
  limits.grace = options.grace;
  limits.memory_mb = options.memory_mb;
  const ChildOutcome child = run_in_child([&] { return run_cbc(model, options); }, limits);

  CbcResult result;
  const bool stopped = child.stopped;
  if (child.end == ChildOutcome::End::failed)
    throw std::runtime_error("CBC failed: " + child.failure +
                             (child.failure == "out of memory" ? " (raise --memory-limit)" : ""));
  if (child.end == ChildOutcome::End::killed) {
    // Asked to stop, CBC did not come back in time: no solution from it.
    result.status = stopped ? "stopped" : "time limit, no solution";
  } else {
    AnswerReader in(child.answer, "CBC process");
    const auto ending = in.get<Ending>();
    result.objective = in.get<double>();
    result.best_bound = in.get<double>();
    result.nodes = in.get<long>();
    result.values = in.get_all<double>();
    result.has_solution = !result.values.empty();
    if (result.has_solution && static_cast<int>(result.values.size()) != n)
      throw std::runtime_error("CBC process: answer of the wrong size");
    const bool out_of_time = ending == Ending::seconds || (child.asked && !stopped);
    if (ending == Ending::optimal)
      result.status = "optimal";
    else if (ending == Ending::infeasible)
      result.status = "infeasible";
    else if (out_of_time)
      result.status = result.has_solution ? "time limit" : "time limit, no solution";
    else
      result.status = "stopped";
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace tspcn::milp
