#include "seed_models/lp_subtour_cuts.hpp"

#include <coin/Clp_C_Interface.h>

#include <chrono>
#include <coin/CoinFinite.hpp>
#include <memory>

#include "seed_models/min_cut.hpp"

namespace tspcn::seed_models {
namespace {

// A cut sum_{i,j in S} x_ij <= |S| - 1 is violated when the LP weight across S is below 2.
constexpr double kViolation = 1e-6;
constexpr int kMaxRounds = 500;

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

}  // namespace

LpCutsOutcome add_lp_subtour_cuts(ArcModel& arcs, double time_limit) {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  LpCutsOutcome out;
  const int n = arcs.targets;
  if (n < 3) return out;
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
  Clp_initialSolve(clp.get());
  std::vector<double> weight(static_cast<std::size_t>(n) * n);
  while (out.rounds < kMaxRounds && Clp_isProvenOptimal(clp.get())) {
    ++out.rounds;
    out.bound = Clp_getObjValue(clp.get());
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
      ++out.cuts;
    }
    if (arcs.model.constraints().size() == rows_before) break;
    if (time_limit > 0.0 && elapsed() > time_limit) break;
    append_rows(clp.get(), arcs.model, rows_before);
    Clp_dual(clp.get(), 0);
  }
  return out;
}

}  // namespace tspcn::seed_models
