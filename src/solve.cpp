// The solve call: removes dominated targets, runs the chosen method, puts them back.
#include "tspcn/solve.hpp"

#include <cmath>
#include <stdexcept>

#include "geometry/dominance.hpp"
#include "heuristic/enumeration.hpp"
#include "heuristic/iterated_local_search.hpp"
#include "seed_models/paper_methods.hpp"

namespace tspcn {
namespace {

// Relative gap under which a lower bound proves a tour optimal.
constexpr double kOptimalGap = 1e-6;

}  // namespace

const char* version() {
  return TSPCN_VERSION;
}

SolveResult solve(const Instance& instance, const SolveOptions& options) {
  const auto start = heuristic::SearchClock::Clock::now();
  const bool paper_method = options.method == "two-phase" || options.method == "cutting-plane";
  if (options.method != "heuristic" && !paper_method)
    throw std::invalid_argument("unknown method '" + options.method +
                                "' (available: heuristic, two-phase, cutting-plane)");
  if (std::isnan(options.time_limit) || std::isnan(options.target_length))
    throw std::invalid_argument("time limit and target length must be numbers");
  heuristic::SearchClock clock(options, start);
  if (paper_method) {
    SolveResult r = options.method == "two-phase"
                        ? seed_models::solve_two_phase(instance, options, clock)
                        : seed_models::solve_cutting_plane(instance, options, clock);
    r.method = options.method;
    r.seed = options.seed;
    r.statistics.seconds = clock.seconds();
    r.statistics.first_tour_seconds = r.statistics.seconds;
    return r;
  }

  // Targets that contain another target are served by that target's point.
  const std::vector<int> child = geometry::find_dominating_children(instance);
  std::vector<int> kept;
  for (std::size_t i = 0; i < instance.size(); ++i)
    if (child[i] < 0) kept.push_back(static_cast<int>(i));
  std::vector<std::vector<int>> served(instance.size());
  for (std::size_t i = 0; i < instance.size(); ++i)
    if (child[i] >= 0) served[child[i]].push_back(static_cast<int>(i));

  // Tiny instances are enumerated: their optimum is proven.
  const bool enumerated = kept.size() <= heuristic::kMaxEnumerated;
  heuristic::SearchOutcome outcome =
      enumerated ? heuristic::enumerate_orders(instance, kept)
                 : heuristic::iterated_local_search(instance, kept, options, clock);

  SolveResult result;
  result.method = options.method;
  result.seed = options.seed;
  result.stop_reason = outcome.stop_reason;
  result.statistics = outcome.statistics;
  result.statistics.dominated_targets = static_cast<long>(instance.size() - kept.size());
  Tour& tour = result.tour;
  for (std::size_t k = 0; k < outcome.order.size(); ++k) {
    const int id = outcome.order[k];
    tour.order.push_back(id);
    tour.points.push_back(outcome.points[k]);
    for (int d : served[id]) {
      tour.order.push_back(d);
      tour.points.push_back(outcome.points[k]);
    }
  }
  tour.length = closed_length(tour.points);
  // When every order was tried the smallest certified order bound bounds the optimum (dropping
  // dominated targets does not change the optimum).
  if (enumerated) result.lower_bound = std::min(outcome.order_lower_bound, tour.length);
  const bool proven =
      result.lower_bound && tour.length - *result.lower_bound <= kOptimalGap * tour.length;
  result.status = proven || tour.length == 0.0 ? "optimal" : "feasible";
  if (tour.length == 0.0) result.lower_bound = 0.0;
  result.statistics.seconds = clock.seconds();
  return result;
}

}  // namespace tspcn
