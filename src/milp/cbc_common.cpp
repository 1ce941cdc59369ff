#include "milp/cbc_common.hpp"

#include <algorithm>
#include <coin/CbcEventHandler.hpp>
#include <coin/CbcModel.hpp>
#include <coin/CoinFinite.hpp>
#include <coin/OsiClpSolverInterface.hpp>
#include <stdexcept>
#include <vector>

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

double coin_bound(double v) {
  if (v == kInfinity) return COIN_DBL_MAX;
  if (v == -kInfinity) return -COIN_DBL_MAX;
  return v;
}

}  // namespace

void load_model(const Model& model, OsiClpSolverInterface& solver) {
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
    col_lo[j] = coin_bound(vars[j].lower);
    col_up[j] = coin_bound(vars[j].upper);
    obj[j] = vars[j].objective;
  }
  for (int i = 0; i < m; ++i) {
    row_lo[i] = coin_bound(rows[i].lower);
    row_up[i] = coin_bound(rows[i].upper);
  }
  solver.loadProblem(n, m, col_start.data(), row_index.data(), value.data(), col_lo.data(),
                     col_up.data(), obj.data(), row_lo.data(), row_up.data());
  for (int j = 0; j < n; ++j)
    if (vars[j].integer) solver.setInteger(j);
}

void stop_on_request(CbcModel& cbc) {
  static const StopOnRequest handler;
  cbc.passInEventHandler(&handler);  // CBC keeps a copy
}

ChildLimits cbc_child_limits(double time_limit, double overrun, double grace,
                             const std::atomic<bool>* stop, double memory_mb) {
  ChildLimits limits;
  limits.seconds = time_limit > 0.0 ? time_limit + overrun : 0.0;
  limits.stop = stop;
  limits.grace = grace;
  limits.memory_mb = memory_mb;
  return limits;
}

std::string encode_unsearched_answer(bool out_of_time, double bound) {
  AnswerWriter out;
  out.put(out_of_time ? Ending::seconds : Ending::stopped).put(0.0).put(bound);
  out.put(0L);
  out.put_all(std::vector<double>{});
  return out.take();
}

std::string encode_answer(const CbcModel& cbc, int n) {
  return encode_answer(
      cbc, [n](const double* best) { return std::vector<double>(best, best + n); }, -kInfinity);
}

std::string encode_answer(const CbcModel& cbc,
                          const std::function<std::vector<double>(const double*)>& expand,
                          double known_bound) {
  AnswerWriter out;
  Ending ending = Ending::stopped;
  if (cbc.isProvenOptimal())
    ending = Ending::optimal;
  else if (cbc.isProvenInfeasible())
    ending = Ending::infeasible;
  else if (cbc.isSecondsLimitReached())
    ending = Ending::seconds;
  const double* best = cbc.bestSolution();
  out.put(ending)
      .put(best ? cbc.getObjValue() : 0.0)
      .put(std::max(cbc.getBestPossibleObjValue(), known_bound));
  out.put(static_cast<long>(cbc.getNodeCount()));
  out.put_all(best ? expand(best) : std::vector<double>{});
  return out.take();
}

CbcResult decode_answer(const ChildOutcome& child, int n) {
  CbcResult result;
  const bool stopped = child.stopped;
  if (child.end == ChildOutcome::End::failed)
    throw std::runtime_error("CBC failed: " + child.failure +
                             (child.failure == "out of memory" ? " (raise --memory-limit)" : ""));
  if (child.end == ChildOutcome::End::killed) {
    // Asked to stop, CBC did not come back in time: no solution from it.
    result.status = stopped ? "stopped" : "time limit, no solution";
    return result;
  }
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
  return result;
}

}  // namespace tspcn::milp
