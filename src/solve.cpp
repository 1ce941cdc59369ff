// The solve call: removes dominated targets, runs the chosen method, puts them back.
#include "tspcn/solve.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "exact/branch_and_bound.hpp"
#include "fleet/fleet_search.hpp"
#include "fleet/schedule.hpp"
#include "geometry/dominance.hpp"
#include "geometry/touch_tolerance.hpp"
#include "heuristic/enumeration.hpp"
#include "heuristic/iterated_local_search.hpp"
#include "heuristic/search_parameters.hpp"
#include "seed_models/circle.hpp"
#include "seed_models/paper_methods.hpp"
#include "seed_models/t0_method.hpp"
#include "tour/points_inside.hpp"

namespace tspcn {
namespace {

// Relative gap under which a lower bound proves a tour optimal.
constexpr double kOptimalGap = 1e-6;

// The exact method: an incumbent from the heuristic, then branch and bound.
heuristic::SearchOutcome exact_search(const Instance& instance, const std::vector<int>& kept,
                                      const SolveOptions& options, heuristic::SearchClock& clock) {
  heuristic::SearchOutcome incumbent;
  if (kept.size() > heuristic::kMaxEnumerated) {
    SolveOptions h = options;
    h.on_progress = nullptr;
    // A short run: the search proves the rest and finds better tours itself (measured: on
    // team1_100 and d493_or10 a twentieth of the former 0.05 + 0.01 n seconds proves optimality
    // 4-7x sooner; the skeleton search finds good tours early).
    const double quick = std::min(10.0, 0.05 + 0.0005 * static_cast<double>(kept.size()));
    h.time_limit = options.exact.incumbent_seconds > 0.0 ? options.exact.incumbent_seconds
                   : options.time_limit > 0.0            ? std::min(0.1 * options.time_limit, quick)
                                                         : quick;
    if (options.max_iterations >= 0) {  // deterministic: by iterations only
      h.max_iterations = 20 * static_cast<long>(kept.size());
      h.time_limit = options.time_limit;
    }
    heuristic::SearchClock incumbent_clock(h, heuristic::SearchClock::Clock::now());
    incumbent = heuristic::iterated_local_search(instance, kept, h, incumbent_clock);
    if (options.on_message)
      options.on_message("incumbent from the heuristic: " + std::to_string(incumbent.length));
  }
  exact::ExactOutcome bb =
      exact::branch_and_bound(instance, kept, incumbent.order, incumbent.points, options, clock);
  if (bb.order.empty() && !kept.empty()) {
    // Stopped (a node budget of 1, say) before it had a tour, and none came from the heuristic
    // (a small instance): the heuristic's tour, with the search's bound. Found by
    // tests/mutation/run: the empty tour of length 0 was written as optimal.
    SolveOptions h = options;
    h.on_progress = nullptr;
    h.max_iterations = 20 * static_cast<long>(kept.size());
    heuristic::SearchClock tour_clock(h, heuristic::SearchClock::Clock::now());
    const heuristic::SearchOutcome tour =
        heuristic::iterated_local_search(instance, kept, h, tour_clock);
    bb.order = tour.order;
    bb.points = tour.points;
    bb.length = tour.length;
    bb.lower_bound = std::min(bb.lower_bound, tour.length);
    bb.statistics.optimizer_calls += tour.statistics.optimizer_calls;
    bb.statistics.newton_steps += tour.statistics.newton_steps;
  }
  heuristic::SearchOutcome out;
  out.order = bb.order;
  out.points = bb.points;
  out.length = bb.length;
  out.order_lower_bound = bb.lower_bound;
  out.stop_reason = bb.stop_reason;
  out.statistics = bb.statistics;
  out.statistics.iterations = bb.nodes;
  out.statistics.optimizer_calls += incumbent.statistics.optimizer_calls;
  out.statistics.newton_steps += incumbent.statistics.newton_steps;
  out.statistics.open_nodes = bb.open_nodes;
  out.statistics.depth_first_nodes = bb.depth_first_nodes;
  return out;
}

// The paper's two-phase method starts CBC from a short, deterministic run of the default
// heuristic (its order only).
seed_models::StartOrder heuristic_start(const Instance& instance, const SolveOptions& options) {
  return [&instance, &options](double seconds) {
    SolveOptions h;
    h.method = "heuristic";
    h.seed = options.seed;
    h.max_iterations = 50 * static_cast<long>(instance.size());
    h.time_limit = seconds;
    h.stop = options.stop;
    const SolveResult r = solve(instance, h);
    if (options.on_message)
      options.on_message(fmt::format("start tour: heuristic, length {:.6f}, {:.2f} s",
                                     r.tour.length, r.statistics.seconds));
    return r.tour.order;
  };
}

// A result's method, seed, stop reason and statistics (with the dominated targets counted).
SolveResult result_of(const SolveOptions& options, const std::string& stop_reason,
                      const SolveStatistics& statistics, const Instance& instance,
                      const std::vector<int>& kept) {
  SolveResult result;
  result.method = options.method;
  result.seed = options.seed;
  result.stop_reason = stop_reason;
  result.statistics = statistics;
  result.statistics.dominated_targets = static_cast<long>(instance.size() - kept.size());
  return result;
}

// A route of the fleet as a Tour: from its head (the depot, or the start), the dominated
// targets after the ones serving them, to its tail. The first route also takes the targets that
// hold the depot, start or end (served there).
Tour route_tour(const Instance& instance, const fleet::VehicleRoute& r,
                const std::vector<std::vector<int>>& served, bool first) {
  const Route& route = instance.route();
  Tour tour;
  tour.open = !route.closed();
  auto add = [&](int id, Point p) {
    tour.order.push_back(id), tour.points.push_back(p);
    if (instance[id].is_stop() || first)
      for (int d : served[id]) tour.order.push_back(d), tour.points.push_back(p);
  };
  const int head = instance.has_depot() ? 0 : route.start();
  if (head >= 0) add(head, instance[head].anchor());
  for (std::size_t k = 0; k < r.stops.size(); ++k) add(r.stops[k], r.points[k]);
  if (route.end() >= 0) {
    const Point e = instance[route.end()].anchor();
    if (first)
      for (int d : served[route.end()]) tour.order.push_back(d), tour.points.push_back(e);
    tour.order.push_back(route.end()), tour.points.push_back(e);
  }
  tour::move_points_inside(instance, tour);
  tour.length = tour.open ? path_length(tour.points) : closed_length(tour.points);
  return tour;
}

SolveResult solve_fleet(const Instance& instance, const std::vector<int>& kept,
                        const std::vector<std::vector<int>>& served, const SolveOptions& options,
                        heuristic::SearchClock& clock) {
  fleet::FleetOutcome out = fleet::fleet_search(instance, kept, options, clock);
  SolveResult result = result_of(options, out.stop_reason, out.statistics, instance, kept);
  double total = 0.0, longest = 0.0;
  // A route for the targets served at the depot, start or end when no other route is used.
  bool any = false;
  for (const fleet::VehicleRoute& r : out.plan.routes) any = any || !r.stops.empty();
  for (const fleet::VehicleRoute& r : out.plan.routes) {
    if (r.stops.empty() && (any || !result.routes.empty())) continue;
    result.routes.push_back(route_tour(instance, r, served, result.routes.empty()));
    total += result.routes.back().length;
    longest = std::max(longest, result.routes.back().length);
  }
  result.tour.open = !instance.route().closed();
  result.tour.length = total;
  result.objective = options.fleet.objective == "max" ? longest : total;
  result.lower_bound = std::min(out.lower_bound, result.objective);
  // The routes as written: each within the limit, and on time (the begin times from their
  // final points).
  const fleet::RouteEnds ends(instance);
  const fleet::Schedule schedule(instance, options.fleet.timing, ends);
  bool within_limit = true, on_time = true;
  for (const Tour& t : result.routes) {
    within_limit = within_limit && t.length <= options.fleet.max_route_length;
    if (!schedule.active()) continue;
    std::vector<int> stops;
    std::vector<Point> points;
    for (std::size_t k = 0; k < t.order.size(); ++k)
      if (instance[t.order[k]].is_stop())
        stops.push_back(t.order[k]), points.push_back(t.points[k]);
    on_time = on_time && schedule.lateness(stops, points) == 0.0;
    const std::vector<double> at = schedule.begins(stops, points);
    std::vector<double>& begins = result.begins.emplace_back();
    std::size_t next = 0;
    for (int id : t.order)
      begins.push_back(instance[id].is_stop()  ? at[next++]
                       : id == t.order.front() ? 0.0
                                               : at.back());
  }
  if (!within_limit || !on_time) {
    result.status = "infeasible";
    result.infeasibility = out.infeasibility.empty()
                               ? (within_limit ? "a service begins after its window or a route "
                                                 "ends after the horizon"
                                               : "a route is longer than the route limit")
                               : out.infeasibility;
  } else {
    const bool proven = result.objective - *result.lower_bound <= kOptimalGap * result.objective;
    result.status = proven ? "optimal" : "feasible";
  }
  result.statistics.seconds = clock.seconds();
  return result;
}

}  // namespace

const char* version() {
  return TSPCN_VERSION;
}

SolveResult solve(const Instance& instance, const SolveOptions& options) {
  const auto start = heuristic::SearchClock::Clock::now();
  const bool paper_method =
      options.method == "two-phase" || options.method == "cutting-plane" || options.method == "t0";
  const bool exact = options.method == "exact";
  if (options.method != "heuristic" && !paper_method && !exact)
    throw std::invalid_argument("unknown method '" + options.method +
                                "' (available: heuristic, two-phase, cutting-plane, t0, exact)");
  if (!(options.exact.gap >= 0.0) || std::isnan(options.exact.memory_limit_mb))
    throw std::invalid_argument("the exact method's gap must be a number >= 0");
  // Options another method would ignore are refused (by value: a default is not an option given).
  const MilpMethodOptions milp_default;
  const ExactOptions exact_default;
  if (options.method != "two-phase" &&
      (options.milp.arcs != milp_default.arcs ||
       options.milp.formulation != milp_default.formulation ||
       options.milp.free_points != milp_default.free_points ||
       options.milp.heuristic_start != milp_default.heuristic_start))
    throw std::invalid_argument(
        "--arcs, --formulation, --nn-start and --keep-sectors are the two-phase method's, not "
        "method " +
        options.method + "'s");
  if (options.method != "t0" && options.milp.t0_algorithm != milp_default.t0_algorithm)
    throw std::invalid_argument("--t0-algorithm is method t0's, not method " + options.method +
                                "'s");
  if (!exact && (options.exact.gap != exact_default.gap ||
                 options.exact.incumbent_seconds != exact_default.incumbent_seconds))
    throw std::invalid_argument("--gap and --incumbent-time are the exact method's, not method " +
                                options.method + "'s");
  if (paper_method && (options.threads > 1 || options.starts > 1 ||
                       !options.initial_order.empty() || options.target_length > 0.0))
    throw std::invalid_argument(
        "--threads, --starts, --target-length and an initial tour are for the heuristic and the "
        "exact method, not method " +
        options.method);
  if (options.fleet.active() && options.method != "heuristic")
    throw std::invalid_argument(
        "several vehicles, route limits, time windows and horizons are solved by the "
        "heuristic only (method " +
        options.method + " models one route)");
  if (paper_method && options.max_iterations >= 0)
    throw std::invalid_argument(
        "--max-iterations is the heuristic's and the exact method's budget (iterations, nodes), "
        "not method " +
        options.method + "'s: CBC and Bonmin stop at --time-limit");
  if (options.starts > 1 && !options.initial_order.empty())
    throw std::invalid_argument(
        "--starts builds the first tours; with an initial tour the search starts from that one");
  if (options.fleet.active() && !options.initial_order.empty())
    throw std::invalid_argument("an initial tour is for a single route, not for a fleet");
  if (options.threads < 1) throw std::invalid_argument("threads must be at least 1");
  if (options.starts < 1) throw std::invalid_argument("starts must be at least 1");
  if (options.population < 0) throw std::invalid_argument("population must be at least 0");
  if (options.population > 1 &&
      (options.threads > 1 || options.fleet.active() || options.method != "heuristic"))
    throw std::invalid_argument(
        "a population (more than one search) is for the heuristic on one route with one thread");
  if (std::isnan(options.time_limit) || std::isnan(options.target_length))
    throw std::invalid_argument("time limit and target length must be numbers");
  const Route& route = instance.route();
  if (!options.initial_order.empty()) {
    std::vector<char> seen(instance.size(), 0);
    for (int id : options.initial_order) {
      if (id < 0 || id >= static_cast<int>(instance.size()) || seen[id] || id == route.free_node())
        throw std::invalid_argument("initial order: target " + std::to_string(id) +
                                    " is out of range or repeated");
      seen[id] = 1;
    }
    if (options.initial_order.size() != instance.size() - (route.free_node() >= 0 ? 1 : 0))
      throw std::invalid_argument("initial order: it must visit every target once");
    const std::vector<int>& path = options.initial_order;
    if ((route.start() >= 0 && path.front() != route.start()) ||
        (route.end() >= 0 && path.back() != route.end()))
      throw std::invalid_argument(
          "initial order: an open route's order must begin at its start "
          "and finish at its end");
  }
  heuristic::SearchClock clock(options, start);
  if (paper_method && !seed_models::all_circles(instance))
    throw std::invalid_argument("the paper's methods (" + options.method +
                                ") model circles only: use the heuristic or the exact method for "
                                "cones and polygons");
  if (paper_method && !route.closed())
    throw std::invalid_argument("the paper's methods (" + options.method +
                                ") model closed tours only: use the heuristic or the exact method "
                                "for open routes");
  if (paper_method) {
    SolveResult r = options.method == "two-phase"
                        ? seed_models::solve_two_phase(instance, options, clock,
                                                       heuristic_start(instance, options))
                    : options.method == "t0"
                        ? seed_models::solve_t0(instance, options, clock)
                        : seed_models::solve_cutting_plane(instance, options, clock);
    r.method = options.method;
    r.seed = options.seed;
    // Rounding far from the origin can leave a point outside its circle: moved inside, the tour
    // is measured again, and a proof that no longer holds is dropped.
    if (tour::move_points_inside(instance, r.tour) > 0 && r.status == "optimal" &&
        !(r.lower_bound && r.tour.length - *r.lower_bound <= kOptimalGap * r.tour.length))
      r.status = "feasible";
    r.statistics.seconds = clock.seconds();
    r.statistics.first_tour_seconds = r.statistics.seconds;
    r.routes = {r.tour};
    r.objective = r.tour.length;
    return r;
  }

  // Targets that contain another target are served by that target's point (exact for fleets,
  // route limits and a horizon too: the same point serves both at no extra length or time).
  // Not with windows or service times: the served target would have its own.
  std::vector<int> child = geometry::find_dominating_children(instance);
  if (options.fleet.timing.has_windows_or_service()) child.assign(instance.size(), -1);
  std::vector<int> kept;
  for (std::size_t i = 0; i < instance.size(); ++i)
    if (child[i] < 0) kept.push_back(static_cast<int>(i));
  std::vector<std::vector<int>> served(instance.size());
  for (std::size_t i = 0; i < instance.size(); ++i)
    if (child[i] >= 0) served[child[i]].push_back(static_cast<int>(i));
  if (options.fleet.active()) return solve_fleet(instance, kept, served, options, clock);

  // Tiny instances are enumerated: their optimum is proven. The engines work on the route's
  // cycle (route.hpp); a user's initial path becomes one.
  const bool enumerated = !exact && kept.size() <= heuristic::kMaxEnumerated;
  SolveOptions engine_options = options;
  if (options.population == 0 && !exact)  // the exact method's incumbent: one search
    engine_options.population = options.threads == 1 ? heuristic::params::kDefaultPopulation : 1;
  if (!options.initial_order.empty())
    engine_options.initial_order = route.cycle_of(options.initial_order);
  heuristic::SearchOutcome outcome =
      exact        ? exact_search(instance, kept, engine_options, clock)
      : enumerated ? heuristic::enumerate_orders(instance, kept)
                   : heuristic::iterated_local_search(instance, kept, engine_options, clock);

  SolveResult result = result_of(options, outcome.stop_reason, outcome.statistics, instance, kept);
  Tour& tour = result.tour;
  std::vector<Point> point_of(instance.size());
  for (std::size_t k = 0; k < outcome.order.size(); ++k)
    point_of[outcome.order[k]] = outcome.points[k];
  // An open route's cycle becomes its path; the dominated targets follow the ones serving them.
  for (const int id : route.path_of(outcome.order)) {
    const bool last = id == route.end();  // a fixed end stays last
    if (!last) tour.order.push_back(id), tour.points.push_back(point_of[id]);
    for (int d : served[id]) {
      tour.order.push_back(d);
      tour.points.push_back(point_of[id]);
    }
    if (last) tour.order.push_back(id), tour.points.push_back(point_of[id]);
  }
  tour.open = !route.closed();
  tour.length = tour.open ? path_length(tour.points) : closed_length(tour.points);
  tour::move_points_inside(instance, tour);  // what rounding left outside (the status follows)
  // When every order was tried the smallest certified order bound bounds the optimum (dropping
  // dominated targets does not change the optimum).
  // A certified bound below 0 is rounding: no length is negative.
  if (enumerated || exact)
    result.lower_bound = std::max(0.0, std::min(outcome.order_lower_bound, tour.length));
  const double gap = exact ? options.exact.gap : kOptimalGap;
  // Lengths within the touch tolerance of the bound are equal (a tour of length 1e-14 through
  // disks that share a point is optimal, though no relative gap says so).
  const double slack = geometry::kExactTouch * instance.diameter();
  const bool proven =
      result.lower_bound && tour.length - *result.lower_bound <= gap * tour.length + slack;
  result.status = proven || tour.length == 0.0 ? "optimal" : "feasible";
  if (tour.length == 0.0) result.lower_bound = 0.0;
  result.routes = {tour};
  result.objective = tour.length;
  result.statistics.seconds = clock.seconds();
  return result;
}

}  // namespace tspcn
