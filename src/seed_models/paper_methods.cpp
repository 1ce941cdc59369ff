#include "seed_models/paper_methods.hpp"

#include <fmt/format.h>

#include <optional>
#include <stdexcept>

#include "seed_models/arc_points.hpp"
#include "seed_models/circle.hpp"
#include "seed_models/lp_subtour_cuts.hpp"
#include "seed_models/paper_models.hpp"
#include "seed_models/phase_two.hpp"
#include "seed_models/subtour_loop.hpp"
#include "seed_models/t1_branch_cut.hpp"
#include "seed_models/t1_order_search.hpp"
#include "tspcn/fixed_order_optimizer.hpp"

namespace tspcn::seed_models {
namespace {

double remaining(const SolveOptions& options, const heuristic::SearchClock& clock) {
  if (options.time_limit <= 0.0) return 0.0;
  return std::max(options.time_limit - clock.seconds(), 0.01);
}

void say(const SolveOptions& options, const std::string& line) {
  if (options.on_message) options.on_message(line);
}

// A one-target instance: its centre is the (zero-length) optimal tour.
SolveResult single_target(const Instance& instance) {
  SolveResult r;
  r.tour.order = {0};
  r.tour.points = {circle(instance[0]).center};
  r.tour.length = 0.0;
  r.lower_bound = 0.0;
  r.status = "optimal";
  r.stop_reason = "complete";
  return r;
}

// Runs the CBC loop and turns its last solution into one visiting order (patching subtours left
// by a time limit). Fills the MILP statistics and returns the status text of the phase.
struct IntegerTour {
  std::vector<int> order;
  std::vector<double> values;
  std::string status;
  std::string detail;
  bool timed_out = false;
};

IntegerTour integer_tour(ArcModel& arcs, const std::vector<double>& start, bool add_cuts,
                         const SolveOptions& options, const heuristic::SearchClock& clock,
                         const Instance& instance, SolveStatistics& stats) {
  LoopOptions lo;
  lo.time_limit = remaining(options, clock);
  lo.log = options.milp.solver_log;
  lo.start = start;
  lo.add_cuts = add_cuts;
  lo.stop = options.stop;
  lo.memory_mb = options.exact.memory_limit_mb;
  lo.report = [&](const std::string& line) { say(options, "  CBC " + line); };
  LoopOutcome out = solve_with_subtour_cuts(arcs, lo);
  stats.milp_solves += out.rounds;
  stats.subtour_cuts += out.cuts;
  stats.milp_nodes += out.last.nodes;
  std::string kept_start;
  if (!out.last.has_solution) {
    // Out of time before CBC took even the start solution: the start tour is the answer.
    if (start.empty())
      throw std::runtime_error("CBC found no integer solution (" + out.last.status +
                               "); raise --time-limit");
    out.last.values = start;
    out.successor = successors(arcs, start);
    out.single_tour = true;
    kept_start = ", no CBC solution: start tour kept";
  }
  IntegerTour t;
  t.values = out.last.values;
  t.status = out.last.status + kept_start;
  t.timed_out = out.last.status != "optimal" || !out.single_tour;
  if (out.single_tour) {
    t.order = order_from(out.successor);
  } else {
    t.order = patch_cycles(cycles(out.successor), [&](int i, int j) {
      return distance(circle(instance[i]).center, circle(instance[j]).center);
    });
    t.status += ", subtours patched";
  }
  t.detail =
      fmt::format("{} CBC solve{}, {} subtour cuts, {} nodes, objective {:.9g}, bound {:.9g}",
                  out.rounds, out.rounds == 1 ? "" : "s", out.cuts, out.last.nodes,
                  out.last.objective, out.last.best_bound);
  return t;
}

template <typename PhaseResult>
std::string stop_reason(const PhaseResult& t, const SolveOptions& options) {
  if (options.stop && options.stop->load()) return "interrupted";
  return t.timed_out ? "time limit" : "complete";
}

// Phase one's answer: the visiting order and the candidate point per target.
struct PhaseOne {
  std::vector<int> order, chosen;
  std::string status, detail;
  bool timed_out = false;
};

double t1_length_of(const std::vector<std::vector<Point>>& points, const std::vector<int>& order,
                    const std::vector<int>& chosen) {
  std::vector<Point> p;
  for (int id : order) p.push_back(points[id][chosen[id]]);
  return closed_length(p);
}

// T1 by CBC rounds (formulations mtz, cuts, linked): the directed model, its LP's subtour cuts
// first (cuts, linked), then CBC solved again after each round's subtour cuts.
PhaseOne phase_one_by_rounds(const Instance& instance, const SolveOptions& options,
                             const heuristic::SearchClock& clock, T1Model& t1,
                             const std::vector<int>& first_order, SolveStatistics& stats) {
  const MilpMethodOptions& mo = options.milp;
  t1.start = t1_solution(t1, first_order);
  say(options, fmt::format("T1: {} targets x {} arcs, {} binaries, {} rows, formulation {}",
                           instance.size(), mo.arcs, t1.arcs.model.binary_count(),
                           t1.arcs.model.constraints().size(), mo.formulation));
  std::string lp_detail;
  if (t1.subtours == Subtours::cuts) {
    // Cuts violated by the LP relaxation first: branch and bound then rarely meets a subtour.
    const LpCutsOutcome lp = add_lp_subtour_cuts(t1.arcs, 0.5 * remaining(options, clock),
                                                 options.stop, options.exact.memory_limit_mb);
    stats.subtour_cuts += lp.cuts;
    if (lp.abandoned)
      say(options, "T1 LP relaxation: abandoned (out of time), no cuts");
    else
      say(options, fmt::format("T1 LP relaxation: {} subtour cuts in {} rounds, bound {:.6f}",
                               lp.cuts, lp.rounds, lp.bound));
    if (!lp.abandoned) lp_detail = fmt::format(", LP bound with its subtour cuts {:.9g}", lp.bound);
  }
  IntegerTour t = integer_tour(t1.arcs, t1.start, t1.subtours == Subtours::cuts, options, clock,
                               instance, stats);
  PhaseOne one{t.order, chosen_points(t1, t.values), t.status, t.detail + lp_detail, t.timed_out};
  if (one.timed_out && !one.order.empty()) {
    // Stopped early: keep whichever of the patched solution and the start tour is shorter.
    const std::vector<int> start_points = best_points_for_order(t1, first_order);
    if (t1_length_of(t1.points, first_order, start_points) <
        t1_length_of(t1.points, one.order, one.chosen)) {
      one.order = first_order;
      one.chosen = start_points;
      one.status += ", CBC's start tour kept";
    }
  }
  return one;
}

// T1 by branch and cut (formulation branch-cut): CBC searches only tours shorter than the start
// tour, so "no solution" with a finished search proves the start tour optimal.
PhaseOne phase_one_by_branch_and_cut(const Instance& instance, const SolveOptions& options,
                                     const heuristic::SearchClock& clock,
                                     const std::vector<std::vector<Point>>& points,
                                     const std::vector<int>& first_order, SolveStatistics& stats) {
  // The start order improved for T1 itself (at most a tenth of the time left), unless the start
  // is to be the nearest-neighbour tour, nothing of tspcn's own search.
  const std::vector<int> start_order =
      options.milp.heuristic_start
          ? improve_t1_order(points, first_order,
                             options.time_limit > 0.0 ? 0.1 * remaining(options, clock) : 0.0)
          : first_order;
  const std::vector<int> start_points = best_points_for_order(points, start_order);
  const double start_length = t1_length_of(points, start_order, start_points);
  milp::BranchCutOptions bc;
  bc.time_limit = remaining(options, clock);
  bc.log = options.milp.solver_log;
  bc.stop = options.stop;
  bc.memory_mb = options.exact.memory_limit_mb;
  // Shorter than the start by more than rounding: CBC's answer is then a strictly better tour.
  bc.cutoff = start_length - 1e-9 * std::max(start_length, 1.0);
  say(options, fmt::format("T1: {} targets x {} arcs, {} binaries, formulation branch-cut, start "
                           "tour {:.6f} (its order improved for T1: {:.6f})",
                           instance.size(), options.milp.arcs, t1_branch_cut_binaries(points),
                           t1_order_length(points, first_order), start_length));
  const T1BranchCutOutcome r = solve_t1_branch_and_cut(points, bc);
  stats.milp_solves += 1;
  stats.milp_nodes += r.cbc.nodes;
  PhaseOne one;
  const bool finished = r.cbc.status == "optimal" || r.cbc.status == "infeasible";
  one.timed_out = !finished;
  if (r.cbc.has_solution) {
    one.order = r.order;
    one.chosen = r.point;
    one.status = finished ? "optimal" : r.cbc.status;
  } else {
    one.order = start_order;
    one.chosen = start_points;
    one.status = finished ? "optimal" : r.cbc.status + ", CBC's start tour kept";
  }
  one.detail = fmt::format(
      "branch and cut: {} binaries, {} rows, {} nodes, bound {:.9g}{}", r.binaries, r.rows,
      r.cbc.nodes, finished ? t1_length_of(points, one.order, one.chosen) : r.cbc.best_bound,
      r.cbc.has_solution ? ""
      : finished         ? ", no tour shorter than the start tour"
                         : ", none shorter than the start tour found");
  return one;
}

}  // namespace

SolveResult solve_two_phase(const Instance& instance, const SolveOptions& options,
                            const heuristic::SearchClock& clock, const StartOrder& start_order) {
  const MilpMethodOptions& mo = options.milp;
  if (mo.formulation != "mtz" && mo.formulation != "cuts" && mo.formulation != "linked" &&
      mo.formulation != "branch-cut")
    throw std::invalid_argument("unknown formulation '" + mo.formulation +
                                "' (mtz, cuts, linked or branch-cut)");
  if (mo.arcs < 3) throw std::invalid_argument("--arcs must be at least 3");
  if (instance.dimension() != 2)
    throw std::invalid_argument("the two-phase method is defined for circles (2D) only");
  if (instance.size() == 1) return single_target(instance);
  SolveResult result;
  const bool branch_cut = mo.formulation == "branch-cut";
  std::vector<std::vector<Point>> points;
  std::optional<T1Model> t1;
  if (branch_cut) {
    for (std::size_t i = 0; i < instance.size(); ++i)
      points.push_back(arc_midpoints(instance[i], mo.arcs));
    const std::size_t binaries = t1_branch_cut_binaries(points);
    if (binaries > kMaxT1Binaries)
      throw std::invalid_argument(fmt::format(
          "model T1 would have {} binaries (more than {}): use fewer --arcs, the cutting-plane or "
          "the heuristic method",
          binaries, kMaxT1Binaries));
  } else {
    const Subtours subtours = mo.formulation == "mtz" ? Subtours::mtz : Subtours::cuts;
    const PointLinks links = mo.formulation == "linked" ? PointLinks::linked : PointLinks::none;
    t1 = build_t1(instance, mo.arcs, subtours, links);
    points = t1->points;
  }
  // CBC's starting tour: the default heuristic's order (a short deterministic run) with the best
  // arc midpoints for it. It changes nothing in the model, only how soon CBC can prune.
  const std::vector<int> first_order =
      mo.heuristic_start
          ? start_order(options.time_limit > 0.0 ? 0.1 * remaining(options, clock) : 10.0)
          : nearest_neighbour_order(instance);
  const double t1_start = clock.seconds();
  PhaseOne t = branch_cut ? phase_one_by_branch_and_cut(instance, options, clock, points,
                                                        first_order, result.statistics)
                          : phase_one_by_rounds(instance, options, clock, *t1, first_order,
                                                result.statistics);
  const std::vector<int>& chosen = t.chosen;
  std::vector<int> arc(t.order.size());
  std::vector<Point> tour_points(t.order.size());
  for (std::size_t k = 0; k < t.order.size(); ++k) {
    const int id = t.order[k];
    // A radius-0 target has one candidate; its "arc" index is irrelevant to T2 (it is fixed).
    arc[k] = chosen[id];
    tour_points[k] = points[id][chosen[id]];
  }
  const double t1_length = closed_length(tour_points);
  result.phases.push_back({fmt::format("T1 ({}, {} arcs)", mo.formulation, mo.arcs), t1_length,
                           t.status, clock.seconds() - t1_start, t.detail});

  const double t2_start = clock.seconds();
  PhaseTwoResult t2 = optimize_in_sectors(instance, t.order, arc, mo.arcs, tour_points);
  result.statistics.newton_steps += t2.newton_steps;
  result.phases.push_back({"T2 (points inside the chosen sectors)", t2.length, "optimal",
                           clock.seconds() - t2_start,
                           fmt::format("{} Newton steps", t2.newton_steps)});
  result.tour.order = t.order;
  result.tour.points = t2.points;
  result.tour.length = t2.length;

  if (mo.free_points) {
    const double t3_start = clock.seconds();
    FixedOrderOptimizer optimizer(instance);
    const OrderOptimum free = optimizer.solve(t.order, t2.points);
    result.statistics.newton_steps += free.newton_steps;
    ++result.statistics.optimizer_calls;
    if (free.length < result.tour.length) {
      result.tour.points = free.points;
      result.tour.length = free.length;
    }
    result.phases.push_back(
        {"points re-optimised without sector bounds", result.tour.length,
         free.converged ? "optimal" : "not converged", clock.seconds() - t3_start,
         fmt::format("certified bound for this order {:.9g}", free.lower_bound)});
  }
  result.tour.length = closed_length(result.tour.points);
  result.status = "feasible";
  result.stop_reason = stop_reason(t, options);
  return result;
}

SolveResult solve_cutting_plane(const Instance& instance, const SolveOptions& options,
                                const heuristic::SearchClock& clock) {
  if (instance.size() == 1) return single_target(instance);
  SolveResult result;
  CenterTspModel model = build_center_tsp(instance);
  say(options, fmt::format("centre TSP: {} targets, {} binaries", instance.size(),
                           model.arcs.model.binary_count()));
  const double start = clock.seconds();
  IntegerTour t =
      integer_tour(model.arcs, model.start, true, options, clock, instance, result.statistics);
  auto centre_length_of = [&](const std::vector<int>& order) {
    double length = 0.0;
    for (std::size_t k = 0; k < order.size(); ++k)
      length += distance(circle(instance[order[k]]).center,
                         circle(instance[order[(k + 1) % order.size()]]).center);
    return length;
  };
  if (t.timed_out) {
    // Stopped early, the patched subtours can be longer than CBC's start tour: keep the shorter.
    const std::vector<int> start_order = order_from(successors(model.arcs, model.start));
    if (centre_length_of(start_order) < centre_length_of(t.order)) {
      t.order = start_order;
      t.status += ", CBC's start tour kept";
    }
  }
  const double centre_length = centre_length_of(t.order);
  result.phases.push_back({"TSP on the centres (assignment + subtour cuts)", centre_length,
                           t.status, clock.seconds() - start, t.detail});
  const double points_start = clock.seconds();
  FixedOrderOptimizer optimizer(instance);
  const OrderOptimum opt = optimizer.solve(t.order);
  result.statistics.newton_steps += opt.newton_steps;
  ++result.statistics.optimizer_calls;
  result.phases.push_back({"points for that order (fixed-order optimizer)", opt.length,
                           opt.converged ? "optimal" : "not converged",
                           clock.seconds() - points_start,
                           fmt::format("certified bound for this order {:.9g}", opt.lower_bound)});
  result.tour.order = t.order;
  result.tour.points = opt.points;
  result.tour.length = closed_length(opt.points);
  result.status = "feasible";
  result.stop_reason = stop_reason(t, options);
  return result;
}

}  // namespace tspcn::seed_models
