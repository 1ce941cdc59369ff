#include "seed_models/lp_subtour_cuts.hpp"

#include <coin/Clp_C_Interface.h>

#include <chrono>
#include <coin/CoinFinite.hpp>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "milp/child_process.hpp"
#include "seed_models/min_cut.hpp"

namespace tspcn::seed_models {
namespace {

// A cut sum_{i,j in S} x_ij <= |S| - 1 is violated when the LP weight across S is below 2.
constexpr double kViolation = 1e-6;
constexpr int kMaxRounds = 500;
// Below this many seconds CLP is not started.
constexpr double kLeastSeconds = 0.05;

double clp_bound(double v) {
  if (v == milp::kInfinity) return COIN_DBL_MAX;
  if (v == -milp::kInfinity) return -COIN_DBL_MAX;
  return v;
}

void append_rows(Clp_Simplex* clp, const milp::Model& model, std::size_t from) {
  const auto& rows = model.constraints();
  std::vector<CoinBigIndex> start{0};
  std::vector<int> column;
  std::vector<double> value, lo, up;
  for (std::size_t i = from; i < rows.size(); ++i) {
    for (const milp::Term& t : rows[i].terms) {
      column.push_back(t.variable);
      value.push_back(t.coefficient);
    }
    start.push_back(static_cast<CoinBigIndex>(column.size()));
    lo.push_back(clp_bound(rows[i].lower));
    up.push_back(clp_bound(rows[i].upper));
  }
  if (lo.empty()) return;
  Clp_addRows(clp, static_cast<int>(lo.size()), lo.data(), up.data(), start.data(), column.data(),
              value.data());
}

// The rounds themselves, in the LP process: the cuts go into this process's copy of `arcs` and
// come back to the parent as the sides they cut off.
std::string lp_rounds(ArcModel& arcs, double time_limit) {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  auto out_of_time = [&] {
    return milp::stop_requested() || (time_limit > 0.0 && elapsed() > time_limit);
  };
  const int n = arcs.targets;
  const auto& vars = arcs.model.variables();
  const int cols = static_cast<int>(vars.size());
  std::unique_ptr<Clp_Simplex, void (*)(Clp_Simplex*)> clp(Clp_newModel(), Clp_deleteModel);
  Clp_setLogLevel(clp.get(), 0);
  std::vector<CoinBigIndex> start(cols + 1, 0);
  std::vector<double> lo(cols), up(cols), obj(cols);
  for (int j = 0; j < cols; ++j) {
    lo[j] = clp_bound(vars[j].lower);
    up[j] = clp_bound(vars[j].upper);
    obj[j] = vars[j].objective;
  }
  std::vector<int> no_index(1, 0);
  std::vector<double> no_value(1, 0.0);
  Clp_loadProblem(clp.get(), cols, 0, start.data(), no_index.data(), no_value.data(), lo.data(),
                  up.data(), obj.data(), nullptr, nullptr);
  append_rows(clp.get(), arcs.model, 0);
  if (time_limit > 0.0) Clp_setMaximumSeconds(clp.get(), time_limit);
  Clp_initialSolve(clp.get());
  std::vector<double> weight(static_cast<std::size_t>(n) * n);
  int rounds = 0;
  double bound = 0.0;
  std::vector<std::vector<int>> sides;
  while (rounds < kMaxRounds && Clp_isProvenOptimal(clp.get())) {
    ++rounds;
    bound = Clp_getObjValue(clp.get());
    const double* x = Clp_getColSolution(clp.get());
    std::fill(weight.begin(), weight.end(), 0.0);
    for (int v = 0; v < cols; ++v)
      if (arcs.tail[v] >= 0 && x[v] > 1e-9) {
        weight[arcs.tail[v] * n + arcs.head[v]] += x[v];
        weight[arcs.head[v] * n + arcs.tail[v]] += x[v];
      }
    const std::size_t rows_before = arcs.model.constraints().size();
    for (const Cut& cut : light_cuts(weight, n, 2.0 - kViolation)) {
      // Cut on the side without target 0 (either side gives an equivalent cut).
      std::vector<char> in(n, 0);
      for (int v : cut.side) in[v] = 1;
      std::vector<int> side;
      for (int v = 0; v < n; ++v)
        if (in[v] != in[0]) side.push_back(v);
      if (side.size() < 2 || side.size() > static_cast<std::size_t>(n) - 1) continue;
      add_subtour_cut(arcs, side);
      sides.push_back(std::move(side));
    }
    if (arcs.model.constraints().size() == rows_before || out_of_time()) break;
    append_rows(clp.get(), arcs.model, rows_before);
    if (time_limit > 0.0) Clp_setMaximumSeconds(clp.get(), std::max(time_limit - elapsed(), 0.01));
    Clp_dual(clp.get(), 0);
  }
  milp::AnswerWriter out;
  out.put(rounds).put(bound);
  for (const std::vector<int>& side : sides) out.put_all(side);
  return out.take();
}

}  // namespace

LpCutsOutcome add_lp_subtour_cuts(ArcModel& arcs, double time_limit, const std::atomic<bool>* stop,
                                  double memory_mb) {
  LpCutsOutcome out;
  if (arcs.targets < 3) return out;
  if ((time_limit > 0.0 && time_limit < kLeastSeconds) || (stop && stop->load())) {
    out.abandoned = true;  // too little time to start CLP, or stopped
    return out;
  }
  milp::ChildLimits limits;
  limits.seconds = time_limit;
  limits.stop = stop;
  limits.grace = 0.25;
  limits.memory_mb = memory_mb;
  const milp::ChildOutcome child =
      milp::run_in_child([&] { return lp_rounds(arcs, time_limit); }, limits);
  if (child.end == milp::ChildOutcome::End::failed)
    throw std::runtime_error("CLP failed: " + child.failure +
                             (child.failure == "out of memory" ? " (raise --memory-limit)" : ""));
  if (child.end == milp::ChildOutcome::End::killed) {
    out.abandoned = true;  // the LP did not come back in time: no cuts
    return out;
  }
  milp::AnswerReader in(child.answer, "CLP process");
  out.rounds = in.get<int>();
  out.bound = in.get<double>();
  while (!in.done()) {
    const std::vector<int> side = in.get_all<int>();
    if (side.size() < 2 || side.size() >= static_cast<std::size_t>(arcs.targets))
      throw std::runtime_error("CLP process: bad cut");
    add_subtour_cut(arcs, side);
    ++out.cuts;
  }
  return out;
}

}  // namespace tspcn::seed_models
