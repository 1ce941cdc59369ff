#include "seed_models/t0_method.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "milp/bonmin_solver.hpp"
#include "seed_models/circle.hpp"
#include "seed_models/paper_models.hpp"
#include "tspcn/fixed_order_optimizer.hpp"
#include "tspcn/tour.hpp"

namespace tspcn::seed_models {

SolveResult solve_t0(const Instance& instance, const SolveOptions& options,
                     const heuristic::SearchClock& clock) {
  const int n = static_cast<int>(instance.size());
  if (instance.size() > kMaxT0Targets)
    throw std::invalid_argument(fmt::format(
        "the paper's model T0 through Bonmin is for at most {} targets ({} here: it has "
        "N(N-1) binaries and cones); use --method exact, which proves such instances faster",
        kMaxT0Targets, n));
  SolveResult result;
  result.stop_reason = "complete";
  if (n == 1) {
    result.tour = {{0}, {circle(instance[0]).center}, 0.0};
    result.lower_bound = 0.0;
    result.status = "optimal";
    return result;
  }
  const milp::Model model = build_t0(instance);
  // Where the order and the points are: p_i_j, and u_i, v_i, w_i.
  std::vector<int> arc_of(static_cast<std::size_t>(n) * n, -1), coord(3 * n, -1);
  for (std::size_t v = 0; v < model.variables().size(); ++v) {
    const std::string& name = model.variables()[v].name;
    int i = 0, j = 0;
    char axis = 0;
    if (std::sscanf(name.c_str(), "p_%d_%d", &i, &j) == 2)
      arc_of[i * n + j] = static_cast<int>(v);
    else if (std::sscanf(name.c_str(), "%c_%d", &axis, &i) == 2 && name.find('_') == 1 &&
             name.find('_', 2) == std::string::npos && (axis == 'u' || axis == 'v' || axis == 'w'))
      coord[3 * i + (axis - 'u')] = static_cast<int>(v);
  }
  milp::MinlpOptions mo;
  mo.algorithm = options.milp.t0_algorithm;
  mo.log = options.milp.solver_log;
  mo.cone_epsilon = 1e-9 * instance.diameter();
  mo.stop = options.stop;
  mo.memory_mb = options.exact.memory_limit_mb;
  if (options.time_limit > 0.0)
    mo.time_limit = std::max(0.01, options.time_limit - clock.seconds());
  if (options.on_message)
    options.on_message(fmt::format("T0: {} targets, {} binaries, {} cones; Bonmin {}", n,
                                   model.binary_count(), n * (n - 1), mo.algorithm));
  const double started = clock.seconds();
  milp::MinlpResult r = milp::solve_minlp(model, mo);
  const bool stopped = options.stop && options.stop->load();
  if (stopped && r.status != "none") r.status = "feasible";  // an interrupted search proves nothing
  result.statistics.milp_solves = 1;
  result.statistics.milp_nodes = r.nodes;
  const std::string detail = fmt::format("{} nodes, Bonmin's bound {:.9g}", r.nodes, r.bound);
  result.phases.push_back({"T0 through Bonmin (" + mo.algorithm + ")", r.objective, r.status,
                           clock.seconds() - started, detail});
  if (r.x.empty())
    throw std::runtime_error(stopped ? "T0: stopped before Bonmin found a tour"
                             : r.status == "infeasible"
                                 ? "T0: Bonmin reports the model infeasible"
                                 : "T0: Bonmin found no tour within the time limit");
  // The tour: from target 0 along the arcs taken.
  std::vector<int> order{0};
  std::vector<char> seen(n, 0);
  seen[0] = 1;
  for (int k = 1; k < n; ++k) {
    int next = -1;
    for (int j = 0; j < n; ++j)
      if (j != order.back() && r.x[arc_of[order.back() * n + j]] > 0.5) next = j;
    if (next < 0 || seen[next]) throw std::runtime_error("T0: Bonmin's arcs do not form one tour");
    seen[next] = 1;
    order.push_back(next);
  }
  // Its points re-optimised for the order (the optimum of that order: never longer).
  const double points_start = clock.seconds();
  FixedOrderOptimizer optimizer(instance);
  const OrderOptimum opt = optimizer.solve(order);
  result.statistics.newton_steps += opt.newton_steps;
  ++result.statistics.optimizer_calls;
  std::vector<Point> bonmin_points;
  for (int id : order) {
    const Point c = circle(instance[id]).center;
    const double p[3] = {coord[3 * id] >= 0 ? r.x[coord[3 * id]] : c.x,
                         coord[3 * id + 1] >= 0 ? r.x[coord[3 * id + 1]] : c.y,
                         coord[3 * id + 2] >= 0 ? r.x[coord[3 * id + 2]] : c.z};
    bonmin_points.push_back({p[0], p[1], p[2]});
  }
  result.phases.push_back({"points for that order (fixed-order optimizer)", opt.length,
                           opt.converged ? "optimal" : "not converged",
                           clock.seconds() - points_start,
                           fmt::format("Bonmin's points: {:.9g}", closed_length(bonmin_points))});
  result.tour.order = order;
  result.tour.points = opt.points;
  result.tour.length = closed_length(opt.points);
  result.status = r.status == "optimal" ? "optimal" : "feasible";
  if (r.status == "optimal") result.lower_bound = std::min(r.bound, result.tour.length);
  // Bonmin's Cbc catches Ctrl-C itself and ends its search: an unproven result before the time
  // limit was interrupted.
  const bool out_of_time = options.time_limit > 0.0 && clock.seconds() >= options.time_limit;
  result.stop_reason = r.status == "optimal"     ? "complete"
                       : stopped || !out_of_time ? "interrupted"
                                                 : "time limit";
  return result;
}

}  // namespace tspcn::seed_models
