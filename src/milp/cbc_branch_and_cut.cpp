#include "milp/cbc_branch_and_cut.hpp"

#include <algorithm>
#include <chrono>
#include <coin/CbcModel.hpp>
#include <cstdio>
// CbcCutGenerator.hpp uses CbcModel.hpp's declarations.
#include <cmath>
#include <coin/CbcCutGenerator.hpp>
#include <coin/CglCutGenerator.hpp>
#include <coin/CglGomory.hpp>
#include <coin/CglZeroHalf.hpp>
#include <coin/CoinFinite.hpp>
#include <coin/OsiAuxInfo.hpp>
#include <coin/OsiClpSolverInterface.hpp>
#include <coin/OsiCuts.hpp>
#include <coin/OsiRowCut.hpp>
#include <stdexcept>

#include "milp/cbc_common.hpp"
#include "milp/child_process.hpp"
#include "milp/root_cut_loop.hpp"

namespace tspcn::milp {
namespace {

// Cut rounds on a fractional LP solution at a node below the root, after which CBC branches
// (each round re-solves the LP with dense rows: 100 and more rounds a node made random40_s1's
// tree crawl), and at the root (CBC's own limit on root passes does not hold for a generator it
// must call again). T1's root with the generalised subtour cuts needs more than 100: random40_s1
// closed its gap in 165 of CBC's root rounds, and random40_s2 had 407.9 of 426.3 at 100 (most of
// these rounds are now run before CBC, by run_root_cut_loop).
constexpr int kNodeRounds = 20;
constexpr int kRootRounds = 1000;

bool integral(const OsiSolverInterface& solver) {
  const double* x = solver.getColSolution();
  for (int j = 0; j < solver.getNumCols(); ++j)
    if (solver.isInteger(j) && std::abs(x[j] - std::round(x[j])) > 1e-6) return false;
  return true;
}

// Seconds since `start`.
double since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The separator as a CGL cut generator: CBC calls it on the LP solution of every node and on
// every integer solution. On a fractional solution it gives up (no rows: CBC branches) after
// kNodeRounds (kRootRounds at the root), and once CBC's time is up or the child is asked to stop,
// so that CBC soon reaches its next check of the clock or its next event, where it stops.
class LazyRows : public CglCutGenerator {
 public:
  LazyRows(const Separator& separator, const ColumnMap& map, double seconds,
           std::chrono::steady_clock::time_point start)
      : separator_(&separator), map_(&map), seconds_(seconds), start_(start) {}
  CglCutGenerator* clone() const override { return new LazyRows(*this); }
  void generateCuts(const OsiSolverInterface& solver, OsiCuts& cuts,
                    const CglTreeInfo info = CglTreeInfo()) override {
    const bool late = stop_requested() || (seconds_ > 0.0 && since(start_) >= seconds_);
    const int most = info.level > 0 ? kNodeRounds : kRootRounds;
    if ((late || info.pass >= most) && !integral(solver)) return;
    for (const LazyRow& row : (*separator_)(map_->expand(solver.getColSolution()), info.level))
      cuts.insert(as_row_cut(map_->restrict(row)));
  }

 private:
  const Separator* separator_;
  const ColumnMap* map_;  ///< CBC's columns against the model's
  double seconds_;        ///< CBC's time limit (<= 0: none)
  std::chrono::steady_clock::time_point start_;
};

// Runs in the child process.
std::string run_branch_and_cut(const Model& model, const Separator& separator,
                               const BranchCutOptions& options) {
  const int n = static_cast<int>(model.variables().size());
  const auto start = std::chrono::steady_clock::now();
  OsiClpSolverInterface solver;
  load_model(model, solver);
  solver.messageHandler()->setLogLevel(0);
  // The root's rounds on the LP alone first, removing the columns no better solution can use.
  ColumnMap map(n);
  RootLoopOutcome root;
  if (options.cutoff < kInfinity) {
    root = run_root_cut_loop(solver, separator, options.cutoff, options.time_limit, start,
                             kRootRounds, map, options.log);
    if (options.log) {
      std::printf(
          "root cut loop: %d rounds, %d rows, %d of %d columns removed, bound %.6f (%.2f s)\n",
          root.rounds, root.rows_added, root.columns_removed, n, root.bound, since(start));
      std::fflush(stdout);
    }
    // Out of time already: CBC's first steps (its own LP, Gomory cuts) would not look at the
    // clock before the child is killed, and the root's bound would be lost with it.
    const bool late = options.time_limit > 0.0 && since(start) >= options.time_limit;
    if (late || stop_requested()) return encode_unsearched_answer(late, root.bound);
  }
  CbcModel cbc(solver);
  cbc.setLogLevel(options.log ? 1 : 0);
  // The lazy rows at every node, again while they find cuts, and on every integer solution; the
  // solver characteristics "cuts are needed for an integral solution" (below) make CBC ask them
  // before it takes one. Strong branching is off: CBC would take an integral child it met there
  // unchecked.
  LazyRows lazy(separator, map, options.time_limit, start);
  cbc.addCutGenerator(&lazy, 1, "lazy rows", true, true);
  cbc.cutGenerator(0)->setMustCallAgain(true);
  cbc.setNumberStrong(0);
  cbc.setNumberBeforeTrust(0);
  cbc.setSpecialOptions(4);  // no re-solve of a solution once taken
  // CGL's Gomory and zero-half cuts on the rows so far (valid: the lazy rows only cut more).
  CglGomory gomory;
  CglZeroHalf zero_half;
  // ... but not after a root of our own: there CBC's first Gomory and zero-half rounds on the
  // kept columns took 18 s of car_door_25's 60 (the child was then killed inside them at the time
  // limit, its bound lost), and random40_s2 is solved in 5.6 s without them, 9.2 s with them.
  if (options.cutoff == kInfinity) {
    cbc.addCutGenerator(&gomory, -1, "Gomory");
    cbc.addCutGenerator(&zero_half, -1, "zero-half");
  }
  if (!options.priorities.empty()) {
    std::vector<int> priorities(map.kept());
    for (int k = 0; k < map.kept(); ++k) priorities[k] = options.priorities[map.original(k)];
    cbc.passInPriorities(priorities.data(), false);
  }
  if (options.cutoff < kInfinity) cbc.setCutoff(options.cutoff);
  if (options.time_limit > 0.0) {
    cbc.setUseElapsedTime(true);  // the wall clock, as solve_with_cbc
    cbc.setMaximumSeconds(std::max(0.01, options.time_limit - since(start)));  // what is left
  }
  stop_on_request(cbc);
  cbc.initialSolve();
  // After the first LP (before it, CBC's initial solve resets the characteristics and takes an
  // integral first LP unchecked: the tests' two cycles).
  OsiBabSolver characteristics;
  characteristics.setSolverType(4);
  cbc.solver()->setAuxiliaryInfo(&characteristics);
  cbc.passInSolverCharacteristics(&characteristics);
  cbc.branchAndBound();
  return encode_answer(
      cbc, [&map](const double* best) { return map.expand(best); }, root.bound);
}

}  // namespace

CbcResult solve_with_branch_and_cut(const Model& model, const Separator& separator,
                                    const BranchCutOptions& options) {
  if (!model.quadratics().empty())
    throw std::invalid_argument("CBC solves linear models only (this one has quadratic rows)");
  const int n = static_cast<int>(model.variables().size());
  if (!options.priorities.empty() && static_cast<int>(options.priorities.size()) != n)
    throw std::invalid_argument("branching priorities of the wrong size");
  const auto start = std::chrono::steady_clock::now();
  const ChildLimits limits = cbc_child_limits(options.time_limit, options.overrun, options.grace,
                                              options.stop, options.memory_mb);
  const ChildOutcome child =
      run_in_child([&] { return run_branch_and_cut(model, separator, options); }, limits);
  CbcResult result = decode_answer(child, n);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace tspcn::milp
