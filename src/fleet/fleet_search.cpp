#include "fleet/fleet_search.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <random>
#include <stdexcept>

#include "exact/branch_and_bound.hpp"
#include "fleet/fleet_bounds.hpp"
#include "fleet/inter_route_descent.hpp"
#include "fleet/regroup.hpp"
#include "fleet/route_optimizer.hpp"
#include "fleet/split.hpp"
#include "heuristic/iterated_local_search.hpp"

namespace tspcn::fleet {
namespace {

// Shares of the time limit: the single route's search (after its first tour) and the exact
// method's bound on it. The rest goes to the plans.
constexpr double kSingleRouteShare = 0.15;
constexpr double kBoundShare = 0.10;
// At the end each route of the best plan is polished by this many iterations of the
// single-route search, in the last kPolishShare of the time limit. (Polishing every changed route
// each iteration took most of the time: bubbles4 with K = 2, 5 s, seed 1: 17 iterations and a
// longest route of 466.90 with it, 804 iterations and 440.38 without.)
constexpr long kPolishIterations = 100;
constexpr double kPolishShare = 0.03;
// Targets regrouped per iteration: between these, at most a fifth of them.
constexpr int kFewestRegrouped = 3, kMostRegrouped = 30;
// A plan whose objective is at most this share worse than the current one is accepted (shrinking
// to 0 over the budget), every other iteration; after this many iterations without a new best the
// search goes back to the best.
constexpr double kAcceptWorse = 0.01;
constexpr long kReturnToBest = 100;

// Options for a phase run inside the fleet search: its own time and iteration budget.
SolveOptions phase_options(const SolveOptions& options, const heuristic::SearchClock& clock,
                           double share, long iterations) {
  SolveOptions o;
  o.seed = options.seed;
  o.stop = options.stop;
  o.progress_interval = 0.0;
  o.exact = options.exact;
  o.max_iterations = iterations;
  o.time_limit = options.time_limit > 0.0
                     ? std::max(1e-3, std::min(share * options.time_limit,
                                               options.time_limit - clock.seconds()))
                     : 0.0;
  return o;
}

class FleetSearch {
 public:
  FleetSearch(const Instance& instance, const std::vector<int>& ids, const SolveOptions& options,
              heuristic::SearchClock& clock)
      : inst_(instance),
        ids_(ids),
        opt_(options),
        clock_(clock),
        objective_(options.fleet),
        ends_(instance),
        legs_(instance, ends_),
        optimizer_(instance, ends_),
        stops_(stops_of(instance, ids)),
        neighbors_(instance, stops_, 12),
        rng_(options.seed) {}

  FleetOutcome run() {
    // A first plan from the single route's first tour, then one from its search.
    const bool by_iterations = opt_.max_iterations >= 0;
    heuristic::SearchOutcome single = first_single_route();
    take_split(single);
    stats_.first_tour_seconds = clock_.seconds();
    if (!clock_.out_of_time()) {
      SolveOptions o =
          phase_options(opt_, clock_, kSingleRouteShare, by_iterations ? opt_.max_iterations : -1);
      o.initial_order = single.order;
      heuristic::SearchClock c(o, heuristic::SearchClock::Clock::now());
      heuristic::SearchOutcome longer = heuristic::iterated_local_search(inst_, ids_, o, c);
      add(longer.statistics);
      if (longer.length < single.length) single = std::move(longer), take_split(single);
    }
    const double single_bound = bound_single_route(single);
    outcome_.lower_bound = fleet_lower_bound(legs_, stops_, objective_, single_bound);
    if (opt_.on_message)
      opt_.on_message(fmt::format("first plan {:.6f} at {:.2f} s; bound {:.6f}",
                                  best_score_.objective, stats_.first_tour_seconds,
                                  outcome_.lower_bound));
    iterate();
    finish();
    return std::move(outcome_);
  }

 private:
  static std::vector<int> stops_of(const Instance& instance, const std::vector<int>& ids) {
    std::vector<int> out;
    for (int id : ids)
      if (instance[id].is_stop()) out.push_back(id);
    return out;
  }

  // The single route's first tour (cheapest insertion and its descent, no iterations).
  heuristic::SearchOutcome first_single_route() {
    SolveOptions o = phase_options(opt_, clock_, 1.0, 0);
    heuristic::SearchClock c(o, heuristic::SearchClock::Clock::now());
    heuristic::SearchOutcome out = heuristic::iterated_local_search(inst_, ids_, o, c);
    add(out.statistics);
    return out;
  }

  // The single route's stops cut into the best pieces, improved by moves between them.
  void take_split(const heuristic::SearchOutcome& single) {
    std::vector<int> stops;
    std::vector<Point> points;
    for (std::size_t k = 0; k < single.order.size(); ++k) {
      const int id = single.order[k];
      if (inst_[id].is_stop()) stops.push_back(id), points.push_back(single.points[k]);
    }
    // The cycle as the route runs: from its head (the start, or the depot).
    rotate_to_route(stops, points, single.order);
    Plan plan = split_route(stops, points, ends_, objective_);
    for (VehicleRoute& r : plan.routes) optimizer_.optimize_points(r);
    descend(plan);
    consider(plan);
  }

  void rotate_to_route(std::vector<int>& stops, std::vector<Point>& points,
                       const std::vector<int>& cycle) const {
    std::vector<int> path = inst_.route().path_of(cycle);
    if (inst_.has_depot()) {  // a closed route's cycle: from the depot
      const auto depot = std::find(path.begin(), path.end(), 0);
      if (depot != path.end()) std::rotate(path.begin(), depot, path.end());
    }
    std::vector<int> position(inst_.size(), -1);
    for (std::size_t k = 0; k < stops.size(); ++k) position[stops[k]] = static_cast<int>(k);
    std::vector<int> s;
    std::vector<Point> p;
    for (int id : path)
      if (position[id] >= 0) s.push_back(id), p.push_back(points[position[id]]);
    stops = std::move(s);
    points = std::move(p);
  }

  double bound_single_route(const heuristic::SearchOutcome& single) {
    if (clock_.out_of_time()) return 0.0;
    SolveOptions o =
        phase_options(opt_, clock_, kBoundShare,
                      opt_.max_iterations >= 0 ? 20 * static_cast<long>(ids_.size()) : -1);
    heuristic::SearchClock c(o, heuristic::SearchClock::Clock::now());
    const exact::ExactOutcome bb =
        exact::branch_and_bound(inst_, ids_, single.order, single.points, o, c);
    add(bb.statistics);
    return std::min(bb.lower_bound, single.length);
  }

  void descend(Plan& plan) {
    inter_route_descent(plan, objective_, legs_, neighbors_, optimizer_, rng_, clock_);
  }

  void consider(const Plan& plan) {
    const Score s = objective_.score(plan);
    if (best_.routes.empty() || Objective::better(s, best_score_)) {
      best_ = plan, best_score_ = s;
      current_ = plan, current_score_ = objective_.score(plan);
      ++stats_.improvements;
      since_best_ = 0;
    }
  }

  void iterate() {
    const int most =
        std::clamp(static_cast<int>(stops_.size()) / 5, kFewestRegrouped, kMostRegrouped);
    for (long it = 0;; ++it) {
      stats_.iterations = it;
      std::string stop =
          clock_.should_stop(it, best_score_.violation > 0.0 ? std::numeric_limits<double>::max()
                                                             : best_score_.objective);
      if (stop.empty() && opt_.max_iterations < 0 && clock_.out_of_time(polish_reserve()))
        stop = "time limit";
      if (!stop.empty()) {
        outcome_.stop_reason = stop;
        return;
      }
      clock_.report(it, best_score_.objective);
      Plan plan = current_;
      const int count = kFewestRegrouped + static_cast<int>(rng_() % (most - kFewestRegrouped + 1));
      const std::vector<int> changed = regroup(plan, objective_, legs_, neighbors_, count, rng_);
      for (int r : changed) optimizer_.optimize_points(plan.routes[r]);
      descend(plan);
      const Score s = objective_.score(plan);
      ++since_best_;
      if (Objective::better(s, best_score_)) {
        best_ = plan, best_score_ = s, since_best_ = 0;
        ++stats_.improvements;
      }
      const double share = kAcceptWorse * (1.0 - clock_.progress(it));
      if (Objective::better(s, current_score_) ||
          (it % 2 == 0 && Objective::within(s, current_score_, share)))
        current_ = std::move(plan), current_score_ = s;
      if (since_best_ >= kReturnToBest)
        current_ = best_, current_score_ = objective_.score(best_), since_best_ = 0;
    }
  }

  // The time kept for the final polish: kPolishShare of the limit.
  double polish_reserve() const {
    return opt_.time_limit > 0.0 ? kPolishShare * opt_.time_limit : 0.0;
  }

  // Each route of the best plan polished by the single-route search (the longest first: it is
  // the objective of "max"), never made longer.
  void polish_best() {
    std::vector<int> order(best_.routes.size());
    for (std::size_t r = 0; r < order.size(); ++r) order[r] = static_cast<int>(r);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return best_.routes[a].length > best_.routes[b].length; });
    for (int r : order) {
      if (opt_.stop && opt_.stop->load()) break;
      optimizer_.polish(best_.routes[r], kPolishIterations, opt_.seed + r, clock_, opt_);
    }
    best_score_ = objective_.score(best_);
  }

  void finish() {
    polish_best();
    outcome_.plan = best_;
    outcome_.score = best_score_;
    stats_.optimizer_calls += optimizer_.optimizer_calls();
    stats_.newton_steps += optimizer_.newton_steps();
    outcome_.statistics = stats_;
    outcome_.statistics.improvements = stats_.improvements;
    if (best_score_.violation > 0.0) {
      std::string why;
      for (int id : stops_) {
        const double lone = lone_route_length(legs_, id);
        if (lone > objective_.limit()) {
          why = fmt::format(
              "target {} cannot be served within the route limit {} even alone "
              "(its shortest route is {:.6f})",
              id - inst_.first_stop(), objective_.limit(), lone);
          break;
        }
      }
      if (why.empty()) why = "no plan within the route limit found";
      int number = 0;  // as the routes are written: the used ones, from 1
      for (const VehicleRoute& r : best_.routes)
        if (!r.stops.empty() && (++number, r.length > objective_.limit()))
          why += fmt::format("; route {} is {:.6f} long", number, r.length);
      outcome_.infeasibility = why;
    }
  }

  void add(const SolveStatistics& s) {
    stats_.optimizer_calls += s.optimizer_calls;
    stats_.newton_steps += s.newton_steps;
  }

  const Instance& inst_;
  const std::vector<int>& ids_;
  const SolveOptions& opt_;
  heuristic::SearchClock& clock_;
  Objective objective_;
  RouteEnds ends_;
  PlanLegs legs_;
  RouteOptimizer optimizer_;
  std::vector<int> stops_;  // the searched targets to visit (ids_ less the route's own nodes)
  heuristic::NeighborLists neighbors_;
  std::mt19937_64 rng_;
  Plan best_, current_;
  Score best_score_, current_score_;
  long since_best_ = 0;
  SolveStatistics stats_;
  FleetOutcome outcome_;
};

}  // namespace

FleetOutcome fleet_search(const Instance& instance, const std::vector<int>& ids,
                          const SolveOptions& options, heuristic::SearchClock& clock) {
  const FleetOptions& f = options.fleet;
  if (f.vehicles < 1) throw std::invalid_argument("vehicles must be at least 1");
  if (f.objective != "sum" && f.objective != "max")
    throw std::invalid_argument("objective must be \"sum\" or \"max\"");
  if (!(f.max_route_length > 0.0))
    throw std::invalid_argument("the route length limit must be a number > 0");
  const RouteEnds ends(instance);
  if (f.vehicles > 1 && !ends.head() && !ends.tail())
    throw std::invalid_argument(
        "several vehicles need a depot, a start or an end (routes that are free at both ends, "
        "or cycles without a depot, are not supported yet)");
  return FleetSearch(instance, ids, options, clock).run();
}

}  // namespace tspcn::fleet
