#include "exact/branch_and_bound.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>

#include "exact/coverage.hpp"
#include "exact/greedy_completion.hpp"
#include "exact/insertion_bound.hpp"
#include "exact/open_node.hpp"
#include "exact/worker_team.hpp"
#include "geometry/touch_tolerance.hpp"
#include "tspcn/fixed_order_optimizer.hpp"
#include "tspcn/tour.hpp"

namespace tspcn::exact {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Share of the search's work given to completing open nodes' tours into incumbents.
constexpr double kCompletionShare = 0.1;
// The open nodes' memory (their points and order links) beyond --memory-limit: the search goes
// depth first until it is back below kResume of the limit; beyond kGiveUp of it, it stops.
constexpr double kResume = 0.9;
constexpr double kGiveUp = 2.0;
// Seconds to free one open node (and reckon the bound over it) when the search stops: 0.52-0.57 us
// measured here (concentricCircles4 at 20 s: 0.23 s past the limit with 0.44 million open nodes,
// 0.64 s with 1.12 million).
constexpr double kFreeSeconds = 0.6e-6;
// With several threads the search takes this many open nodes a thread off the heap at a time.
// Two threads, d493rdmRad proven in 18.7 s with 256, 20.1 s with 64 (31.7 s with one thread);
// with a budget of 3 million nodes 7.5-8.2 s with 256, 8.3-8.6 s with 64, 8.5-8.8 s with 16.
constexpr std::size_t kBatchPerThread = 256;
// Depth first (the open nodes' memory full), this many a thread off the stack: each expansion
// solves its children. d493rdmRad at --memory-limit 20, two threads: proven in 14.6 s with 32
// (peak 46 MB), 14.2 s with 128 (62 MB), 15.4-16.1 s with 8 (42 MB), 17.6 s with 2; one thread
// 21.9 s, and 20.5 s with two threads whose depth-first expansions were not shared out.
constexpr std::size_t kDepthFirstBatchPerThread = 32;

// A child of a node expanded depth first, solved on the node's thread: what it came to.
struct ChildSolve {
  enum class Kind {
    cut,       // pruned by its insertion bound, unsolved
    pruned,    // its solve reached the pruning level before the optimum
    closed,    // solved, its bound at the pruning level
    complete,  // solved, its tour touches every target: `order` and `points` are the full tour
    open       // solved, to go on the stack: `points` are its optimum
  };
  Kind kind = Kind::cut;
  int position = 0;  // it inserts the branching target after this position
  double bound = 0.0;
  int steps = 0;         // Newton steps of its solve
  std::size_t size = 0;  // its order's size
  std::vector<int> order;
  std::vector<Point> points;
  std::unique_ptr<Node> node;  // open: the node made for the stack (its serial set when applied)
};

// One node's work in a batch, done on one thread from the search's state at the batch's start;
// what it found is applied after the batch, in the order the nodes came off the heap.
struct Slot {
  enum class Kind { closed, complete, requeue, expand };
  std::unique_ptr<Node> node;
  Kind kind = Kind::closed;
  double bound = 0.0;      // closed, complete: the bound it is closed at
  std::vector<int> order;  // the node's order and points (complete, expand)
  std::vector<Point> points;
  InsertionBounds insertion;  // expand: its children's bounds and points
  int branch = -1;            // expand: the target its children insert
  bool fresh = false;         // requeue, expand: `points` is its optimum, found now
  // Work counted: node solves (Newton steps times points), optimizer calls, Newton steps.
  double solve_work = 0.0;
  long calls = 0, steps = 0;
  // expand: the primal heuristic's tour, when its share of the work allowed one.
  bool completed = false;
  std::vector<int> full_order;
  std::vector<Point> full_points;
  double completion_work = 0.0;
  // expand, depth first: its children, solved (the first `solved_children` of the vector).
  std::vector<ChildSolve> children;
  std::size_t solved_children = 0;
  // expand, best first: its children made for the heap (unsolved; serials set when applied) and
  // their insertion bounds (one that reaches the pruning level by then is closed instead); `cut`
  // counts those whose insertion bound reached the batch's pruning level, `cut_lower` their least.
  std::vector<std::unique_ptr<Node>> made;
  std::vector<double> made_insertion;
  long cut = 0;
  double cut_lower = 0.0;
};

// What a batch's nodes are judged by: the search's state when they came off the heap.
struct BatchStart {
  double upper;       // the incumbent's length (the pruning level is upper (1 - gap))
  double next_bound;  // the smallest bound left open (infinity: none)
  bool from_stack;
  bool depth_first;  // children are solved as they are made (on the node's thread)
  double node_work, completion_work;
};

// A thread's own tools (the optimizer and the scan keep buffers and state between calls).
struct Worker {
  FixedOrderOptimizer optimizer;
  CoverageScan coverage;
  int scan_start = 0;  // where the last coverage scan found an untouched target
  std::vector<char> in;
  std::vector<int> rest;
  std::vector<const OrderLink*> chain;

  Worker(const Instance& inst, const FixedOrderOptions& options)
      : optimizer(inst, options), coverage(inst), in(inst.size(), 0) {}
  // rest = the targets of ids that `order` leaves out.
  void collect_rest(const std::vector<int>& ids, const std::vector<int>& order) {
    std::fill(in.begin(), in.end(), 0);
    for (int id : order) in[id] = 1;
    rest.clear();
    for (int id : ids)
      if (!in[id]) rest.push_back(id);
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
  const Route& route = inst.route();
  if (!route.closed() &&
      std::all_of(ids.begin(), ids.end(), [&](int id) { return route.pinned(id); })) {
    // Every target is served by the route's own nodes (they all contain a fixed end): the path
    // through those alone is the optimum. (Their cycle of two has the locked pair as both legs.)
    out.order = ids;
    for (int id : ids) out.points.push_back(inst[id].anchor());
    std::vector<Point> path;
    for (int id : route.path_of(ids))
      if (id != route.free_node()) path.push_back(inst[id].anchor());
    out.length = out.lower_bound = path_length(path);
    out.stop_reason = "complete";
    return out;
  }
  const double gap = options.exact.gap;
  FixedOrderOptions node_options;
  node_options.warm_mu_factor = 0.1;  // children start close to their parent's optimum
  // Children first through the active-set phase (warm from the parent's optimum: 5 Newton steps
  // a child on kroD100rdmRad where the barrier takes 22; gated where it seldom succeeds):
  // d493rdmRad proven in 92 s instead of 137 s, kroD100rdmRad 13.3 s instead of 19.7 s, side by
  // side (bench/results/exact-active-set-96dc3b3.md).
  node_options.active_set = true;
  // A node's bound needs to be exact only well within the gap (1e-7: 22 % fewer Newton steps
  // on concentricCircles2 than the default 1e-9).
  node_options.relative_gap = std::clamp(0.1 * gap, 1e-9, 1e-7);
  // One worker a thread; the first also serves the search's own thread between batches.
  WorkerTeam team(options.threads);
  std::vector<std::unique_ptr<Worker>> workers;
  for (int t = 0; t < team.size(); ++t)
    workers.push_back(std::make_unique<Worker>(inst, node_options));
  Worker& first = *workers.front();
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

  // Open nodes: a heap (best first) and, once their memory has reached the limit, a stack (depth
  // first) that takes every child until it is empty and the memory back below kResume of it.
  const int dimension = inst.dimension();
  // Live order links and the bytes of the live point blocks (declared first: the nodes count down
  // on them; atomic: nodes are made and freed on the workers too).
  std::atomic<std::size_t> links{0}, blocks{0};
  std::vector<OpenEntry> heap;
  std::vector<std::unique_ptr<Node>> stack;
  bool depth_first = false;
  std::size_t bytes = 0;
  auto open_bytes = [&] {
    return static_cast<double>(bytes + links.load(std::memory_order_relaxed) * kLinkBytes +
                               blocks.load(std::memory_order_relaxed));
  };
  auto block_of = [&](const std::vector<Point>& points) {
    return std::make_shared<const PointBlock>(packed(points, dimension), &blocks);
  };
  long serial = 0;
  double closed_lower = kInf;  // smallest bound of the nodes discarded (pruned or complete)
  std::vector<int> full_order;
  std::vector<Point> full_points;

  // Work in Newton steps times points: of the node solves, and of the primal heuristic, which
  // gets a tenth of it (counted, not timed, so that a node budget gives the same result).
  double node_work = 0.0, completion_work = 0.0;

  auto open = [&](std::unique_ptr<Node> node) {  // on the heap
    bytes += node->bytes();
    heap.push_back(OpenEntry{node->bound, node->size(), node->serial, std::move(node)});
    std::push_heap(heap.begin(), heap.end(), LaterFirst{});
  };
  auto count_solve = [&](std::size_t size, int newton_steps) {
    node_work += static_cast<double>(newton_steps) * static_cast<double>(size);
    ++out.statistics.optimizer_calls;
    out.statistics.newton_steps += newton_steps;
  };
  // A node whose tour touches every other target: the tour, with them inserted on their nearest
  // legs, may replace the incumbent, and the node is closed at its bound.
  auto complete = [&](const std::vector<int>& order, const std::vector<Point>& points,
                      double bound) {
    full_order = order;
    full_points = points;
    insert_on_nearest_legs(inst, ids, full_order, full_points);
    take_tour(full_order, full_points);
    closed_lower = std::min(closed_lower, bound);
  };
  // The root, solved as it is made: closed (complete: it updates the incumbent; or pruned by
  // its bound) or on the heap. Best first, children go on the heap unsolved (at their insertion
  // bounds) and are solved when they come off it: those still open when the search stops are
  // never solved. Depth first they are solved as they are made, on their parent's thread.
  auto consider_root = [&](const std::vector<int>& order, const OrderOptimum& r) {
    count_solve(order.size(), r.newton_steps);
    ++out.nodes;
    first.collect_rest(ids, order);
    if (first.coverage.touches_all(first.rest, order, r.points, tolerance, first.scan_start)) {
      complete(order, r.points, r.lower_bound);
      return;
    }
    if (r.lower_bound >= prune_level()) {
      closed_lower = std::min(closed_lower, r.lower_bound);
      return;
    }
    open(std::make_unique<Node>(Node{r.lower_bound, serial++,
                                     std::make_shared<const OrderLink>(order, &links),
                                     block_of(r.points)}));
  };
  auto smallest_open = [&] {
    double b = heap.empty() ? kInf : heap.front().bound;
    for (const auto& node : stack) b = std::min(b, node->bound);
    return b;
  };

  // A node taken off the heap or the stack, on thread `w`, judged by the batch's start `at`:
  // closed, complete, back on the heap (its bound raised above the next one's) or expanded.
  auto process = [&](Worker& w, Slot& s, const BatchStart& at) {
    Node& node = *s.node;
    s.solve_work = 0.0;
    s.calls = s.steps = 0;
    s.completed = false;
    s.fresh = false;
    s.made.clear();
    s.made_insertion.clear();
    s.cut = 0;
    s.cut_lower = kInf;
    auto count = [&](std::size_t size, const OrderOptimum& r) {
      s.solve_work += static_cast<double>(r.newton_steps) * static_cast<double>(size);
      ++s.calls;
      s.steps += r.newton_steps;
    };
    auto finish = [&](Slot::Kind kind, double bound) {
      s.kind = kind;
      s.bound = bound;
    };
    const double prune_level = at.upper * (1.0 - gap);
    if (node.bound >= prune_level)  // off the stack, pruned since it went on
      return finish(Slot::Kind::closed, node.bound);
    node.order->order(s.order, w.chain);
    node.points_into(dimension, s.points);
    bool solved_now = false;  // s.points is then its optimum, not yet in node.points
    if (!node.solved) {       // solved now that it is the first open node
      OrderOptimum r = w.optimizer.solve_or_prune(s.order, s.points, prune_level);
      count(s.order.size(), r);
      if (r.pruned) return finish(Slot::Kind::closed, r.lower_bound);
      s.points = std::move(r.points);
      w.collect_rest(ids, s.order);
      if (w.coverage.touches_all(w.rest, s.order, s.points, tolerance, w.scan_start))
        return finish(Slot::Kind::complete, r.lower_bound);
      if (r.lower_bound >= prune_level) return finish(Slot::Kind::closed, r.lower_bound);
      node.solved = true;
      node.bound = std::max(node.bound, r.lower_bound);
      solved_now = true;
      if (!at.from_stack && node.bound > at.next_bound) {
        s.fresh = true;
        return finish(Slot::Kind::requeue, node.bound);
      }
    }
    if (!node.looked_ahead) {
      w.collect_rest(ids, s.order);
      const std::pair<int, int> far =
          w.coverage.farthest_two_untouched(w.rest, s.order, s.points, tolerance);
      node.farthest = far.first;
      node.second = far.second;
    }
    s.branch = node.farthest;
    if (s.branch < 0)  // touches every target (tested when these points were found: not expected)
      return finish(Slot::Kind::complete, node.bound);
    // Look ahead: every completion inserts `branch` somewhere, so the smallest of the children's
    // insertion bounds is a bound for the node. A node it raises above the next one goes back
    // on the heap (once), and one it raises to the pruning level is closed unexpanded.
    // The second farthest raises them: every completion inserts it too (InsertionBounds).
    s.insertion.compute(inst, s.order, s.points, s.branch, prune_level);
    s.insertion.raise_with(inst, s.order, s.points, node.second);
    const std::vector<double>& child_bounds = s.insertion.bounds();
    const double ahead = *std::min_element(child_bounds.begin(), child_bounds.end());
    if (ahead > node.bound) node.bound = ahead;
    if (node.bound >= prune_level) return finish(Slot::Kind::closed, node.bound);
    if (!at.from_stack && !node.looked_ahead && node.bound > at.next_bound) {
      node.looked_ahead = true;
      // Expanded later from its own optimum (the warm start it was made with is not one).
      s.fresh = solved_now;
      return finish(Slot::Kind::requeue, node.bound);
    }
    finish(Slot::Kind::expand, node.bound);
    s.fresh = solved_now;
    if (at.completion_work <= kCompletionShare * (at.node_work + s.solve_work)) {
      // Primal heuristic: the node's tour completed by cheapest insertion, points re-optimised.
      s.full_order = s.order;
      s.full_points = s.points;
      complete_greedily(inst, ids, s.full_order, s.full_points, tolerance);
      OrderOptimum r = w.optimizer.solve(s.full_order, s.full_points);
      ++s.calls;
      s.steps += r.newton_steps;
      s.completion_work = static_cast<double>(r.newton_steps + 10) * s.full_order.size();
      s.full_points = std::move(r.points);
      s.completed = true;
    }
    s.solved_children = 0;
    if (!at.depth_first) {  // its children, unsolved, for the heap
      const std::vector<Point>& child_points = s.insertion.points();
      // Their warm start: these points, each with its target's insertion point.
      const std::shared_ptr<const PointBlock> points = s.fresh ? block_of(s.points) : node.points;
      for (std::size_t p = 0; p < s.order.size(); ++p) {
        if (std::isinf(child_bounds[p])) continue;  // an open route's locked edge: no child
        if (child_bounds[p] >= prune_level) {       // pruned by its insertion bound, unsolved
          ++s.cut;
          s.cut_lower = std::min(s.cut_lower, child_bounds[p]);
          continue;
        }
        s.made.push_back(std::make_unique<Node>(
            Node{std::max(child_bounds[p], node.bound), 0,
                 std::make_shared<const OrderLink>(node.order, static_cast<int>(p), s.branch),
                 points, child_points[p], false}));
        s.made_insertion.push_back(child_bounds[p]);
      }
      return;
    }
    // Depth first: each child solved now, warm from these points, against the pruning level of
    // the incumbent as it will be when the children are applied in this order (the primal
    // heuristic's tour and the tours of complete children before it count).
    double upper = at.upper;
    if (s.completed) upper = std::min(upper, inst.route().length(s.full_order, s.full_points));
    for (std::size_t p = 0; p < s.order.size(); ++p) {
      if (std::isinf(child_bounds[p])) continue;  // an open route's locked edge: no child
      if (s.children.size() <= s.solved_children) s.children.emplace_back();
      ChildSolve& c = s.children[s.solved_children++];
      c.position = static_cast<int>(p);
      const double level = upper * (1.0 - gap);
      if (child_bounds[p] >= level) {
        c.kind = ChildSolve::Kind::cut;
        c.bound = child_bounds[p];
        continue;
      }
      c.points = s.points;
      c.points.insert(c.points.begin() + p + 1, s.insertion.points()[p]);
      c.order = s.order;
      c.order.insert(c.order.begin() + p + 1, s.branch);
      OrderOptimum r = w.optimizer.solve_or_prune(c.order, c.points, level);
      c.steps = r.newton_steps;
      c.size = c.order.size();
      c.bound = r.lower_bound;
      if (r.pruned) {
        c.kind = ChildSolve::Kind::pruned;
        continue;
      }
      c.points = std::move(r.points);
      w.collect_rest(ids, c.order);
      if (w.coverage.touches_all(w.rest, c.order, c.points, tolerance, w.scan_start)) {
        c.kind = ChildSolve::Kind::complete;
        insert_on_nearest_legs(inst, ids, c.order, c.points);
        upper = std::min(upper, inst.route().length(c.order, c.points));
      } else {
        c.kind = r.lower_bound >= level ? ChildSolve::Kind::closed : ChildSolve::Kind::open;
        if (c.kind == ChildSolve::Kind::open)
          c.node = std::make_unique<Node>(
              Node{c.bound, 0, std::make_shared<const OrderLink>(node.order, c.position, s.branch),
                   block_of(c.points)});
      }
    }
  };
  // A processed node is freed on its thread, unless it goes back on the heap (its children share
  // its order and points).
  auto process_and_free = [&](Worker& w, Slot& s, const BatchStart& at) {
    process(w, s, at);
    if (s.kind != Slot::Kind::requeue) s.node.reset();
  };

  // What a processed node found, applied on the search's thread: the incumbent, the bounds and
  // the open nodes change only here. Its children, made on its thread, go on the heap (best
  // first, unsolved) or the stack (depth first, solved there).
  auto apply = [&](Slot& s) {
    node_work += s.solve_work;
    out.statistics.optimizer_calls += s.calls;
    out.statistics.newton_steps += s.steps;
    switch (s.kind) {
      case Slot::Kind::closed:
        closed_lower = std::min(closed_lower, s.bound);
        return;
      case Slot::Kind::complete:
        complete(s.order, s.points, s.bound);
        return;
      case Slot::Kind::requeue:
        if (s.fresh) s.node->points = block_of(s.points);
        open(std::move(s.node));
        return;
      case Slot::Kind::expand:
        break;
    }
    if (s.completed) {
      completion_work += s.completion_work;
      take_tour(s.full_order, s.full_points);
    }
    if (depth_first) {  // its children, solved on its thread: closed, or on the stack
      const std::size_t stacked = stack.size();
      for (std::size_t k = 0; k < s.solved_children; ++k) {
        ChildSolve& c = s.children[k];
        ++out.nodes;
        if (c.kind == ChildSolve::Kind::pruned) {  // a solve, not counted as a node's work
          ++out.statistics.optimizer_calls;
          out.statistics.newton_steps += c.steps;
        } else if (c.kind != ChildSolve::Kind::cut) {
          count_solve(c.size, c.steps);
          ++out.depth_first_nodes;
        }
        if (c.kind != ChildSolve::Kind::open) {
          if (c.kind == ChildSolve::Kind::complete)
            take_tour(std::move(c.order), std::move(c.points));
          closed_lower = std::min(closed_lower, c.bound);
          continue;
        }
        c.node->serial = serial++;
        bytes += c.node->bytes();
        stack.push_back(std::move(c.node));
      }
      // The child with the smallest bound is expanded next (the stack's top).
      std::sort(stack.begin() + static_cast<std::ptrdiff_t>(stacked), stack.end(),
                [](const auto& a, const auto& b) { return a->bound > b->bound; });
      return;
    }
    // Best first: its children go on the heap unsolved (at their insertion bounds, or its own),
    // closed instead where the incumbent found since the batch began prunes them.
    out.nodes += s.cut;
    closed_lower = std::min(closed_lower, s.cut_lower);
    for (std::size_t k = 0; k < s.made.size(); ++k) {
      ++out.nodes;
      if (s.made_insertion[k] >= prune_level()) {
        closed_lower = std::min(closed_lower, s.made_insertion[k]);
        continue;
      }
      s.made[k]->serial = serial++;
      open(std::move(s.made[k]));
    }
    s.made.clear();
  };

  const std::vector<int> root = root_order(inst, ids);
  consider_root(root, first.optimizer.solve(root));
  // With several threads a batch of nodes comes off the heap (or, depth first, the stack) at a
  // time and each thread processes its share of them (node k on thread k mod threads: the same
  // seed, threads and node budget give the same result); one thread, one node at a time.
  const int threads = team.size();
  std::vector<Slot> slots(threads == 1 ? 1 : kBatchPerThread * threads);
  const std::size_t depth_first_batch = threads == 1 ? 1 : kDepthFirstBatchPerThread * threads;
  std::string reason;
  double next_report = options.progress_interval;
  while (!heap.empty() || !stack.empty()) {
    if (options.on_progress && options.progress_interval > 0.0 && clock.seconds() >= next_report) {
      next_report = clock.seconds() + options.progress_interval;
      options.on_progress(Progress{clock.seconds(), upper, out.nodes,
                                   std::min({closed_lower, smallest_open(), upper}),
                                   static_cast<long>(heap.size() + stack.size())});
    }
    // Every open node is pruned (the stack's nodes are closed one by one as they come off it).
    if (stack.empty() && heap.front().bound >= prune_level()) break;
    // Also a tour as short as --target-length: the bound so far goes with it.
    reason = clock.should_stop(out.nodes, upper);
    if (!reason.empty()) break;
    // The open nodes are freed after the search stops: their time is kept from the limit.
    const double freeing = kFreeSeconds * static_cast<double>(heap.size() + stack.size());
    if (options.time_limit > 0.0 && clock.seconds() + freeing >= options.time_limit) {
      reason = "time limit";
      break;
    }
    if (memory_limit > 0.0) {
      if (open_bytes() > kGiveUp * memory_limit) {  // even depth first: stop
        reason = "memory limit";
        break;
      }
      if (open_bytes() > memory_limit) depth_first = true;
      if (stack.empty() && open_bytes() <= kResume * memory_limit) depth_first = false;
    }
    const bool from_stack = !stack.empty();
    const std::size_t batch = depth_first || from_stack ? depth_first_batch : slots.size();
    std::size_t taken = 0;
    while (taken < batch && !stack.empty()) {
      slots[taken++].node = std::move(stack.back());
      stack.pop_back();
    }
    while (!from_stack && taken < batch && !heap.empty()) {
      std::pop_heap(heap.begin(), heap.end(), LaterFirst{});
      slots[taken++].node = std::move(heap.back().node);
      heap.pop_back();
    }
    for (std::size_t k = 0; k < taken; ++k) bytes -= slots[k].node->bytes();
    const BatchStart at{upper,      heap.empty() ? kInf : heap.front().bound,
                        from_stack, depth_first,
                        node_work,  completion_work};
    if (taken == 1) {
      process_and_free(first, slots[0], at);
    } else {
      team.run([&](int t) {
        for (std::size_t k = static_cast<std::size_t>(t); k < taken; k += threads)
          process_and_free(*workers[t], slots[k], at);
      });
    }
    if (depth_first) {  // the first node's children last: on the stack's top
      for (std::size_t k = taken; k-- > 0;) apply(slots[k]);
    } else {
      for (std::size_t k = 0; k < taken; ++k) apply(slots[k]);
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
  for (const auto& entry : heap) open_lower = std::min(open_lower, entry.bound);
  for (const auto& node : stack) open_lower = std::min(open_lower, node->bound);
  out.open_nodes = static_cast<long>(heap.size() + stack.size());
  out.lower_bound = std::min({closed_lower, open_lower, upper});
  out.stop_reason = reason.empty() ? "complete" : reason;
  return out;
}

}  // namespace tspcn::exact
