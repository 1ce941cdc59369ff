#include "exact/branch_and_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "exact/coverage.hpp"
#include "exact/greedy_completion.hpp"
#include "exact/insertion_bound.hpp"
#include "geometry/touch_tolerance.hpp"
#include "tspcn/fixed_order_optimizer.hpp"
#include "tspcn/tour.hpp"

namespace tspcn::exact {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Share of the search's work given to completing open nodes' tours into incumbents.
constexpr double kCompletionShare = 0.1;

struct Node {
  double bound;  // its own, or the smallest of its children's insertion bounds once looked ahead
  long serial;
  bool looked_ahead = false;
  std::vector<int> order;
  std::vector<Point> points;
  std::size_t bytes() const {
    return sizeof(Node) + order.capacity() * sizeof(int) + points.capacity() * sizeof(Point);
  }
};

// Heap order: smallest bound first; among equal bounds the deeper node, then the older.
struct LaterFirst {
  bool operator()(const std::unique_ptr<Node>& a, const std::unique_ptr<Node>& b) const {
    if (a->bound != b->bound) return a->bound > b->bound;
    if (a->order.size() != b->order.size()) return a->order.size() < b->order.size();
    return a->serial > b->serial;
  }
};

// Three targets spread out: one, the farthest from it, the farthest from both.
std::vector<int> spread_targets(const Instance& inst, const std::vector<int>& ids) {
  if (ids.size() <= 3) return ids;
  const int a = ids[0];
  int b = ids[1];
  for (int id : ids)
    if (gap_between(inst[id], inst[a]) > gap_between(inst[b], inst[a])) b = id;
  int c = -1;
  double best = -1.0;
  for (int id : ids) {
    if (id == a || id == b) continue;
    const double g = std::min(gap_between(inst[id], inst[a]), gap_between(inst[id], inst[b]));
    if (g > best) best = g, c = id;
  }
  return {a, b, c};
}

// The root's order: one whose cyclic order every route shares. For a closed route three targets
// spread out. An open route's own nodes first (its locked edge in place): with a locked edge they
// act as one node, so one target joins them (the farthest from them); with F alone, two.
std::vector<int> root_order(const Instance& inst, const std::vector<int>& ids) {
  const Route& route = inst.route();
  if (route.closed()) return spread_targets(inst, ids);
  std::vector<int> root, stops;
  for (const int id : {route.end(), route.start(), route.free_node()})
    if (id >= 0) root.push_back(id);
  for (int id : ids)
    if (!route.pinned(id)) stops.push_back(id);
  std::vector<int> spread = spread_targets(inst, stops);
  if (route.start() < 0 && route.end() < 0) {
    spread.resize(std::min<std::size_t>(spread.size(), 2));
  } else {
    const Target& fixed = inst[route.start() >= 0 ? route.start() : route.end()];
    int far = stops.front();
    for (int id : stops)
      if (gap_between(inst[id], fixed) > gap_between(inst[far], fixed)) far = id;
    spread = {far};
  }
  root.insert(root.end(), spread.begin(), spread.end());
  return root;
}

}  // namespace

ExactOutcome branch_and_bound(const Instance& inst, const std::vector<int>& ids,
                              const std::vector<int>& incumbent_order,
                              const std::vector<Point>& incumbent_points,
                              const SolveOptions& options, heuristic::SearchClock& clock) {
  ExactOutcome out;
  const double gap = options.exact.gap;
  FixedOrderOptions node_options;
  node_options.warm_mu_factor = 0.1;  // children start close to their parent's optimum
  // A node's bound needs to be exact only well within the gap (1e-7: 22 % fewer Newton steps
  // on concentricCircles2 than the default 1e-9).
  node_options.relative_gap = std::clamp(0.1 * gap, 1e-9, 1e-7);
  FixedOrderOptimizer optimizer(inst, node_options);
  const double memory_limit = options.exact.memory_limit_mb * 1024.0 * 1024.0;
  const double tolerance = geometry::kExactTouch * std::max(inst.diameter(), 1e-300);
  double upper = kInf;
  auto take_tour = [&](std::vector<int> order, std::vector<Point> points) {
    const double len = inst.route().length(order, points);
    if (len < upper) {
      upper = len;
      out.order = std::move(order);
      out.points = std::move(points);
      out.length = len;
    }
  };
  if (!incumbent_order.empty()) take_tour(incumbent_order, incumbent_points);
  auto prune_level = [&] { return upper * (1.0 - gap); };

  std::vector<std::unique_ptr<Node>> heap;
  std::size_t bytes = 0;
  long serial = 0;
  double closed_lower = kInf;  // smallest bound of the nodes discarded (pruned or complete)
  std::vector<char> in(inst.size(), 0);
  std::vector<int> rest;
  std::vector<int> full_order;
  std::vector<Point> full_points;

  // Work in Newton steps times points: of the node solves, and of the primal heuristic, which
  // gets a tenth of it (counted, not timed, so that a node budget gives the same result).
  double node_work = 0.0, completion_work = 0.0;
  int scan_start = 0;  // where the last coverage scan found an untouched target

  // rest = the targets of ids that the node's order leaves out.
  auto collect_rest = [&](const Node& node) {
    std::fill(in.begin(), in.end(), 0);
    for (int id : node.order) in[id] = 1;
    rest.clear();
    for (int id : ids)
      if (!in[id]) rest.push_back(id);
  };

  // Evaluates a node: complete ones update the incumbent, the others go on the heap.
  auto consider = [&](std::vector<int> order, const OrderOptimum& r) {
    node_work += static_cast<double>(r.newton_steps) * static_cast<double>(order.size());
    ++out.nodes;
    ++out.statistics.optimizer_calls;
    out.statistics.newton_steps += r.newton_steps;
    auto node =
        std::make_unique<Node>(Node{r.lower_bound, serial++, false, std::move(order), r.points});
    collect_rest(*node);
    if (touches_all(inst, rest, node->order, node->points, tolerance, scan_start)) {
      full_order = node->order;
      full_points = node->points;
      insert_on_nearest_legs(inst, ids, full_order, full_points);
      take_tour(full_order, full_points);
      closed_lower = std::min(closed_lower, node->bound);
      return;
    }
    if (node->bound >= prune_level()) {
      closed_lower = std::min(closed_lower, node->bound);
      return;
    }
    bytes += node->bytes();
    heap.push_back(std::move(node));
    std::push_heap(heap.begin(), heap.end(), LaterFirst{});
  };

  InsertionBounds insertion;
  const std::vector<int> root = root_order(inst, ids);
  consider(root, optimizer.solve(root));
  std::string reason;
  double next_report = options.progress_interval;
  while (!heap.empty()) {
    const double best_open = heap.front()->bound;
    if (options.on_progress && options.progress_interval > 0.0 && clock.seconds() >= next_report) {
      next_report = clock.seconds() + options.progress_interval;
      options.on_progress(Progress{clock.seconds(), upper, out.nodes,
                                   std::min({closed_lower, best_open, upper}),
                                   static_cast<long>(heap.size())});
    }
    if (best_open >= prune_level()) break;  // every open node is pruned
    reason = clock.should_stop(out.nodes, upper);
    if (reason == "target length") reason.clear();  // the exact method goes on to prove it
    if (!reason.empty()) break;
    if (memory_limit > 0.0 && static_cast<double>(bytes) > memory_limit) {
      reason = "memory limit";
      break;
    }
    std::pop_heap(heap.begin(), heap.end(), LaterFirst{});
    std::unique_ptr<Node> node = std::move(heap.back());
    heap.pop_back();
    bytes -= node->bytes();
    collect_rest(*node);
    const int branch = farthest_untouched(inst, rest, node->order, node->points, tolerance);
    // Look ahead: every completion inserts `branch` somewhere, so the smallest of the children's
    // insertion bounds is a bound for the node. A node it raises above the next one goes back
    // on the heap (once), and one it raises to the pruning level is closed unexpanded.
    insertion.compute(inst, node->order, node->points, branch);
    const std::vector<double>& child_bounds = insertion.bounds();
    const double ahead = *std::min_element(child_bounds.begin(), child_bounds.end());
    if (ahead > node->bound) node->bound = ahead;
    if (node->bound >= prune_level()) {
      closed_lower = std::min(closed_lower, node->bound);
      continue;
    }
    if (!node->looked_ahead && !heap.empty() && node->bound > heap.front()->bound) {
      node->looked_ahead = true;
      bytes += node->bytes();
      heap.push_back(std::move(node));
      std::push_heap(heap.begin(), heap.end(), LaterFirst{});
      continue;
    }
    if (completion_work <= kCompletionShare * node_work) {
      // Primal heuristic: the node's tour completed by cheapest insertion, points re-optimised.
      full_order = node->order;
      full_points = node->points;
      complete_greedily(inst, ids, full_order, full_points, tolerance);
      const OrderOptimum r = optimizer.solve(full_order, full_points);
      ++out.statistics.optimizer_calls;
      out.statistics.newton_steps += r.newton_steps;
      completion_work += static_cast<double>(r.newton_steps + 10) * full_order.size();
      take_tour(full_order, r.points);
    }
    const std::size_t m = node->order.size();
    for (std::size_t p = 0; p < m; ++p) {
      if (std::isinf(child_bounds[p])) continue;  // an open route's locked edge: no child
      if (child_bounds[p] >= prune_level()) {     // pruned by its insertion bound, unsolved
        ++out.nodes;
        closed_lower = std::min(closed_lower, child_bounds[p]);
        continue;
      }
      std::vector<int> order(node->order);
      std::vector<Point> warm(node->points);
      order.insert(order.begin() + p + 1, branch);
      warm.insert(warm.begin() + p + 1, insertion.points()[p]);
      const OrderOptimum r = optimizer.solve_or_prune(order, warm, prune_level());
      if (r.pruned) {  // its bound reached the pruning level before the optimum
        ++out.nodes;
        ++out.statistics.optimizer_calls;
        out.statistics.newton_steps += r.newton_steps;
        closed_lower = std::min(closed_lower, r.lower_bound);
        continue;
      }
      consider(std::move(order), r);
    }
  }
  if (!out.order.empty()) {  // polish the incumbent's points for its order, to the default gap
    const OrderOptimum r = FixedOrderOptimizer(inst).solve(out.order, out.points);
    if (r.length < out.length) {
      out.points = r.points;
      out.length = inst.route().length(out.order, r.points);
      upper = out.length;
    }
  }
  double open_lower = kInf;
  for (const auto& node : heap) open_lower = std::min(open_lower, node->bound);
  out.open_nodes = static_cast<long>(heap.size());
  out.lower_bound = std::min({closed_lower, open_lower, upper});
  out.stop_reason = reason.empty() ? "complete" : reason;
  return out;
}

}  // namespace tspcn::exact
