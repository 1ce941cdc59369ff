// The root of a branch and cut, on the LP alone, before CBC (internal): rounds of a separator's
// rows until none is violated, and reduced-cost fixing against a cutoff after every round: an
// integer column at 0 whose reduced cost d_j lifts the LP bound z to z + d_j >= cutoff is in no
// solution better than the cutoff, and is removed from the LP. On large models with many columns
// (T1 of the 76-target welding cells: 45,000 binaries) CBC's own root spends its time re-solving
// LPs with columns that this removes.
#pragma once

#include <chrono>
#include <vector>

#include "milp/cbc_branch_and_cut.hpp"

class OsiSolverInterface;
class OsiRowCut;

namespace tspcn::milp {

/// A lazy row as a CGL row cut (globally valid).
OsiRowCut as_row_cut(const LazyRow& row);

/// The columns an LP keeps, against the model's.
class ColumnMap {
 public:
  explicit ColumnMap(int columns);

  int model_columns() const { return static_cast<int>(position_.size()); }
  int kept() const { return static_cast<int>(original_.size()); }
  /// The model's column of kept column k.
  int original(int k) const { return original_[k]; }
  /// Removes the model's columns `gone` (kept ones, each once) from the map.
  void remove(const std::vector<int>& gone);
  /// A kept LP's values as the model's (0 for the removed columns).
  std::vector<double> expand(const double* kept_values) const;
  /// A row on the model's columns as one on the kept columns: the removed columns' terms are
  /// dropped (those columns are 0).
  LazyRow restrict(const LazyRow& row) const;

 private:
  std::vector<int> original_;  ///< per kept column
  std::vector<int> position_;  ///< per model column: its kept index, or -1
};

struct RootLoopOutcome {
  int rounds = 0;
  int rows_added = 0;
  int columns_removed = 0;
  /// The last LP's objective: a bound on every solution better than the cutoff (the LP has only
  /// valid rows and lost only columns that no such solution uses); -infinity when none was solved.
  double bound = -kInfinity;
};

/// Seconds between the root loop's progress lines.
inline constexpr double kRootProgressSeconds = 2.0;

/// Runs the loop on `solver` (the model loaded, not yet solved) until no row is violated, the
/// time is up (`seconds` from `start`, <= 0: none), the parent asks to stop, or `most_rounds`.
/// Removes columns only when `cutoff` is finite; `map` follows the removals. With `log`, a
/// progress line (round, bound, rows, columns removed, seconds) goes to stdout, flushed, every
/// `progress_seconds`.
RootLoopOutcome run_root_cut_loop(OsiSolverInterface& solver, const Separator& separator,
                                  double cutoff, double seconds,
                                  std::chrono::steady_clock::time_point start, int most_rounds,
                                  ColumnMap& map, bool log = false,
                                  double progress_seconds = kRootProgressSeconds);

}  // namespace tspcn::milp
