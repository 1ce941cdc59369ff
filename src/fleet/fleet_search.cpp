#include "fleet/fleet_search.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <thread>

#include "exact/branch_and_bound.hpp"
#include "fleet/fleet_bounds.hpp"
#include "fleet/inter_route_descent.hpp"
#include "fleet/plan_search.hpp"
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
// Options for a phase run inside the fleet search: its own time and iteration budget. The
// single route's searches and its bound run on the fleet's threads (the islands; the branch and
// bound's batches), its first tour from the fleet's starts; so does the search on plans.
SolveOptions phase_options(const SolveOptions& options, const heuristic::SearchClock& clock,
                           double share, long iterations) {
  SolveOptions o;
  o.seed = options.seed;
  o.threads = options.threads;
  o.starts = options.starts;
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
        schedule_(instance, options.fleet.timing, ends_),
        legs_(instance, ends_, schedule_),
        optimizer_(instance, ends_, schedule_),
        stops_(stops_of(instance, ids)),
        neighbors_(instance, stops_, 12),
        rng_(options.seed) {}

  FleetOutcome run() {
    // A first plan from the single route's first tour, then one from its search.
    const bool by_iterations = opt_.max_iterations >= 0;
    heuristic::SearchOutcome single = first_single_route();
    take_split(single);
    if (schedule_.active()) by_time();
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
    outcome_.lower_bound =
        fleet_lower_bound(legs_, stops_, objective_, single_bound, best_score_.total);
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

  // The single route's stops cut into the best pieces, improved by moves between them. With
  // timing a closed route is also tried the other way round (its direction decides the times).
  void take_split(const heuristic::SearchOutcome& single) {
    std::vector<int> stops;
    std::vector<Point> points;
    for (std::size_t k = 0; k < single.order.size(); ++k) {
      const int id = single.order[k];
      if (inst_[id].is_stop()) stops.push_back(id), points.push_back(single.points[k]);
    }
    // The cycle as the route runs: from its head (the start, or the depot).
    rotate_to_route(stops, points, single.order);
    split_and_descend(stops, points);
    if (schedule_.active() && inst_.route().closed()) {
      std::reverse(stops.begin(), stops.end());
      std::reverse(points.begin(), points.end());
      split_and_descend(stops, points);
    }
  }

  // With timing: the targets in the order their windows close (then open), each at its point
  // nearest the previous one, split and improved: a first plan that follows the clock.
  void by_time() {
    std::vector<int> stops = stops_;
    std::stable_sort(stops.begin(), stops.end(), [&](int a, int b) {
      if (schedule_.latest(a) != schedule_.latest(b))
        return schedule_.latest(a) < schedule_.latest(b);
      return schedule_.earliest(a) < schedule_.earliest(b);
    });
    std::vector<Point> points;
    std::optional<Point> last = ends_.head();
    for (int id : stops) {
      points.push_back(legs_.through(id, last, std::nullopt).point);
      last = points.back();
    }
    split_and_descend(stops, points);
  }

  void split_and_descend(const std::vector<int>& stops, const std::vector<Point>& points) {
    Plan plan = split_route(stops, points, ends_, objective_, schedule_);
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
    if (ends_.cyclic() && p.size() > 2) {  // a cycle without a depot: cut at its longest leg
      std::size_t cut = 0;
      double longest = -1.0;
      for (std::size_t k = 0; k < p.size(); ++k) {
        const double l = distance(p[k], p[(k + 1) % p.size()]);
        if (l > longest) longest = l, cut = (k + 1) % p.size();
      }
      std::rotate(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(cut), s.end());
      std::rotate(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(cut), p.end());
    }
    stops = std::move(s);
    points = std::move(p);
  }

  double bound_single_route(const heuristic::SearchOutcome& single) {
    if (clock_.out_of_time()) return 0.0;
    // Paths free at both ends, cycles without a depot: the fleet's bound does not use it.
    if (objective_.vehicles() > 1 && !ends_.head() && !ends_.tail()) return 0.0;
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
      ++stats_.improvements;
    }
  }

  // Step 3: the search on plans, on the fleet's threads (plan_search.hpp).
  void iterate() {
    const PlanSearchContext context{
        objective_, legs_,  neighbors_,      static_cast<int>(stops_.size()),
        opt_,       clock_, polish_reserve()};
    PlanSearchOutcome found = search_plans(context, best_, optimizer_, rng_, opt_.threads);
    best_ = std::move(found.best);
    best_score_ = found.score;
    outcome_.stop_reason = found.stop_reason;
    stats_.iterations = found.iterations;
    stats_.improvements += found.improvements;
    stats_.optimizer_calls += found.optimizer_calls;
    stats_.newton_steps += found.newton_steps;
  }

  // The time kept for the final polish: kPolishShare of the limit.
  double polish_reserve() const {
    return opt_.time_limit > 0.0 ? kPolishShare * opt_.time_limit : 0.0;
  }

  // Each route of the best plan polished by the single-route search (the longest first: it is
  // the objective of "max"), never made longer; with several threads, routes in parallel (each
  // from its own seed, so the same plan whatever thread takes it).
  void polish_best() {
    std::vector<int> order(best_.routes.size());
    for (std::size_t r = 0; r < order.size(); ++r) order[r] = static_cast<int>(r);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return best_.routes[a].length > best_.routes[b].length; });
    const int count = std::max(1, std::min(opt_.threads, static_cast<int>(order.size())));
    std::atomic<std::size_t> next{0};
    auto work = [&](RouteOptimizer& optimizer) {
      for (std::size_t k; (k = next.fetch_add(1)) < order.size();) {
        if (opt_.stop && opt_.stop->load()) break;
        const int r = order[k];
        optimizer.polish(best_.routes[r], kPolishIterations, opt_.seed + r, clock_, opt_);
      }
    };
    std::vector<std::unique_ptr<RouteOptimizer>> helpers;
    std::vector<std::thread> threads;
    for (int t = 1; t < count; ++t) {
      helpers.push_back(std::make_unique<RouteOptimizer>(inst_, ends_, schedule_));
      threads.emplace_back(work, std::ref(*helpers.back()));
    }
    work(optimizer_);
    for (auto& t : threads) t.join();
    for (const auto& h : helpers) {
      stats_.optimizer_calls += h->optimizer_calls();
      stats_.newton_steps += h->newton_steps();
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
    if (best_score_.violation > 0.0) outcome_.infeasibility = infeasibility();
  }

  // Why the best plan is infeasible: a target that no plan can serve in time or within the
  // route limit, if there is one; then what the plan breaks.
  std::string infeasibility() const {
    std::string why = unservable();
    if (why.empty())
      why = schedule_.active() ? "no plan within the windows, the horizon and the route limit found"
                               : "no plan within the route limit found";
    int number = 0, told = 0;  // routes as they are written: the used ones, from 1
    constexpr int kMostTold = 5;
    for (const VehicleRoute& r : best_.routes) {
      if (r.stops.empty()) continue;
      ++number;
      if (r.length > objective_.limit())
        why += fmt::format("; route {} is {:.6f} long", number, r.length);
      if (r.lateness <= 0.0) continue;
      const std::vector<double> begins = schedule_.begins(r.stops, r.points);
      for (std::size_t k = 0; k < r.stops.size(); ++k) {
        const int id = r.stops[k];
        if (Schedule::past(begins[k], schedule_.latest(id)) > 0.0 && told++ < kMostTold)
          why +=
              fmt::format("; route {}: target {} served at {:.6f}, after its window closes at {}",
                          number, id - inst_.first_stop(), begins[k], schedule_.latest(id));
      }
      if (Schedule::past(begins.back(), schedule_.horizon()) > 0.0)
        why += fmt::format("; route {} ends at {:.6f}, after the horizon {}", number, begins.back(),
                           schedule_.horizon());
    }
    if (told > kMostTold) why += fmt::format("; {} late services in all", told);
    return why;
  }

  // A target no route can serve: in time (the earliest arrival, straight from the head, is after
  // its window; or even then the route cannot end by the horizon) or within the route limit.
  std::string unservable() const {
    for (int id : stops_) {
      const int target = id - inst_.first_stop();
      const std::optional<Point>& head = ends_.head();
      const std::optional<Point>& tail = ends_.tail();
      const Target& t = inst_[id];
      const double arrival =
          head ? distance(*head, t.shape().project(*head)) / schedule_.speed() : 0.0;
      if (Schedule::past(arrival, schedule_.latest(id)) > 0.0)
        return fmt::format(
            "target {} cannot be reached in time even alone (its window closes at {}; the "
            "earliest arrival is {:.6f})",
            target, schedule_.latest(id), arrival);
      const double end =
          std::max(arrival, schedule_.earliest(id)) + schedule_.service(id) +
          (tail ? distance(t.shape().project(*tail), *tail) / schedule_.speed() : 0.0);
      if (Schedule::past(end, schedule_.horizon()) > 0.0)
        return fmt::format(
            "target {} cannot be served within the horizon {} even alone (its route ends at "
            "{:.6f} at the earliest)",
            target, schedule_.horizon(), end);
      const double lone = lone_route_length(legs_, id);
      if (lone > objective_.limit())
        return fmt::format(
            "target {} cannot be served within the route limit {} even alone "
            "(its shortest route is {:.6f})",
            target, objective_.limit(), lone);
    }
    return {};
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
  Schedule schedule_;
  PlanLegs legs_;
  RouteOptimizer optimizer_;
  std::vector<int> stops_;  // the searched targets to visit (ids_ less the route's own nodes)
  heuristic::NeighborLists neighbors_;
  std::mt19937_64 rng_;
  Plan best_;
  Score best_score_;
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
  return FleetSearch(instance, ids, options, clock).run();
}

}  // namespace tspcn::fleet
