#include "milp/root_cut_loop.hpp"

#include <cmath>
#include <coin/CoinFinite.hpp>
#include <coin/OsiCuts.hpp>
#include <coin/OsiRowCut.hpp>
#include <coin/OsiSolverInterface.hpp>
#include <cstdio>

#include "milp/child_process.hpp"

namespace tspcn::milp {
namespace {

// A reduced cost must exceed the gap to the cutoff by this much (relative to the cutoff) for its
// column to be removed: the LP's duals carry round-off.
constexpr double kFixingMargin = 1e-7;
// Added rows slack by more than this at an LP solution (and without a dual) are dropped every
// kPurgePeriod rounds: the loop adds hundreds a round and most go slack soon after.
constexpr double kSlack = 1e-6;
constexpr int kPurgePeriod = 5;

double since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Removes the integer columns at 0 whose reduced cost shows them useless below the cutoff (such a
// column is at least 1 where it is not 0, which raises the LP bound by at least its reduced
// cost; a continuous one could be slightly above 0 and is kept); returns how many.
int fix_by_reduced_cost(OsiSolverInterface& solver, double cutoff, ColumnMap& map) {
  const double z = solver.getObjValue();
  const double* d = solver.getReducedCost();
  const double* x = solver.getColSolution();
  const double* lower = solver.getColLower();
  const double margin = kFixingMargin * std::max(1.0, std::abs(cutoff));
  std::vector<int> gone, gone_original;
  for (int j = 0; j < solver.getNumCols(); ++j)
    if (solver.isInteger(j) && lower[j] == 0.0 && std::abs(x[j]) < 1e-9 &&
        z + d[j] > cutoff + margin) {
      gone.push_back(j);
      gone_original.push_back(map.original(j));
    }
  if (gone.empty()) return 0;
  solver.deleteCols(static_cast<int>(gone.size()), gone.data());
  map.remove(gone_original);
  return static_cast<int>(gone.size());
}

// Drops the added rows (from `first_added` on) that are slack and carry no dual.
void purge_slack_rows(OsiSolverInterface& solver, int first_added) {
  const double* activity = solver.getRowActivity();
  const double* lower = solver.getRowLower();
  const double* upper = solver.getRowUpper();
  const double* dual = solver.getRowPrice();
  std::vector<int> slack;
  for (int i = first_added; i < solver.getNumRows(); ++i)
    if (std::abs(dual[i]) < 1e-12 && activity[i] > lower[i] + kSlack &&
        activity[i] < upper[i] - kSlack)
      slack.push_back(i);
  if (!slack.empty()) solver.deleteRows(static_cast<int>(slack.size()), slack.data());
}

}  // namespace

OsiRowCut as_row_cut(const LazyRow& row) {
  std::vector<int> index;
  std::vector<double> element;
  for (const Term& t : row.terms) index.push_back(t.variable), element.push_back(t.coefficient);
  OsiRowCut cut;
  cut.setRow(static_cast<int>(index.size()), index.data(), element.data());
  cut.setLb(row.lower == -kInfinity ? -COIN_DBL_MAX : row.lower);
  cut.setUb(row.upper == kInfinity ? COIN_DBL_MAX : row.upper);
  cut.setGloballyValid(true);
  return cut;
}

ColumnMap::ColumnMap(int columns) : original_(columns), position_(columns) {
  for (int j = 0; j < columns; ++j) original_[j] = position_[j] = j;
}

void ColumnMap::remove(const std::vector<int>& gone) {
  for (int j : gone) position_[j] = -1;
  original_.clear();
  for (int j = 0; j < model_columns(); ++j)
    if (position_[j] >= 0) position_[j] = kept(), original_.push_back(j);
}

std::vector<double> ColumnMap::expand(const double* kept_values) const {
  std::vector<double> values(position_.size(), 0.0);
  for (int k = 0; k < kept(); ++k) values[original_[k]] = kept_values[k];
  return values;
}

LazyRow ColumnMap::restrict(const LazyRow& row) const {
  LazyRow out{{}, row.lower, row.upper};
  for (const Term& t : row.terms)
    if (position_[t.variable] >= 0) out.terms.push_back({position_[t.variable], t.coefficient});
  return out;
}

RootLoopOutcome run_root_cut_loop(OsiSolverInterface& solver, const Separator& separator,
                                  double cutoff, double seconds,
                                  std::chrono::steady_clock::time_point start, int most_rounds,
                                  ColumnMap& map, bool log, double progress_seconds) {
  RootLoopOutcome out;
  const int model_rows = solver.getNumRows();
  double next_report = since(start) + progress_seconds;
  solver.initialSolve();
  while (solver.isProvenOptimal() && out.rounds < most_rounds && !stop_requested() &&
         !(seconds > 0.0 && since(start) >= seconds)) {
    out.bound = solver.getObjValue();
    if (log && since(start) >= next_report) {
      next_report = since(start) + progress_seconds;
      // Flushed: the child's stdout is fully buffered when it is a file or a pipe.
      std::printf("root cut loop: round %d, bound %.6f, %d rows, %d columns removed (%.2f s)\n",
                  out.rounds, out.bound, out.rows_added, out.columns_removed, since(start));
      std::fflush(stdout);
    }
    if (std::isfinite(cutoff)) {
      const int removed = fix_by_reduced_cost(solver, cutoff, map);
      out.columns_removed += removed;
      if (removed > 0) {  // the same solution, re-read from a re-solve of the smaller LP
        solver.resolve();
        if (!solver.isProvenOptimal()) break;
      }
    }
    const std::vector<double> values = map.expand(solver.getColSolution());
    const std::vector<LazyRow> rows = separator(values, 0);
    if (rows.empty()) break;
    if (++out.rounds % kPurgePeriod == 0) purge_slack_rows(solver, model_rows);
    OsiCuts cuts;
    for (const LazyRow& row : rows) cuts.insert(as_row_cut(map.restrict(row)));
    solver.applyCuts(cuts);
    out.rows_added += static_cast<int>(rows.size());
    solver.resolve();
  }
  if (solver.isProvenOptimal()) out.bound = solver.getObjValue();
  return out;
}

}  // namespace tspcn::milp
