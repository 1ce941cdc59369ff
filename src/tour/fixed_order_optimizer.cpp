#include "tspcn/fixed_order_optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "tour/barrier_path.hpp"
#include "tour/boundary_newton.hpp"
#include "tour/changed_arcs.hpp"
#include "tour/order_certificate.hpp"
#include "tour/path_following.hpp"
#include "tspcn/tour.hpp"

namespace tspcn {
namespace {

// Targets reaching at most this fraction of the instance's diameter are treated as points.
constexpr double kPointRadius = 1e-13;
// solve_local: positions its windows reach beyond each position they are built around, the most
// rounds of windows, and the smallest order it does not solve whole.
constexpr int kLocalMargin = 4;
constexpr int kLocalRounds = 12;
constexpr int kLocalMinimum = 16;

using shapes::to_point;
using shapes::to_vec;

// Every target's barrier terms, converted once: terms[first[id] .. first[id + 1]).
template <int D>
struct TermTable {
  std::vector<shapes::Term<D>> terms;
  std::vector<int> first;

  void build(const Instance& inst) {
    std::vector<Constraint> raw;
    first.assign(inst.size() + 1, 0);
    for (std::size_t id = 0; id < inst.size(); ++id) {
      raw.clear();
      inst[id].shape().constraints(raw);
      first[id] = static_cast<int>(terms.size());
      for (const Constraint& k : raw) terms.push_back(shapes::to_term<D>(k));
    }
    first[inst.size()] = static_cast<int>(terms.size());
  }
  std::span<const shapes::Term<D>> of(int id) const {
    return {terms.data() + first[id], terms.data() + first[id + 1]};
  }
};

}  // namespace

struct FixedOrderOptimizer::Workspace {
  tour::BarrierPath<2> path2;
  tour::BarrierPath<3> path3;
  TermTable<2> terms2;
  TermTable<3> terms3;
  std::vector<char> is_point;  // per target: fixed at its anchor
  std::vector<const Shape*> shapes;
  std::vector<Point> directions;
  std::vector<int> path_order;  // an open route's cycle as its path (solve_route)
  std::vector<Point> path_warm;
  std::vector<int> local_positions;  // solve_local's changed positions
  std::vector<double> local_gap;     // ... and the gap by position
  std::vector<int> local_order;      // ... positions by decreasing gap
  tour::BoundaryNewton boundary;     // a window's active-set phase (2D disks)
  std::vector<tour::ChainNode> chain_nodes;
  std::vector<Point> chain_points;
  double whole_success = 1.0;  // moving share of whole-route active-set solves that succeeded
  long whole_skipped = 0;      // whole-route solves since the last active-set attempt

  template <int D>
  const TermTable<D>& table() const {
    if constexpr (D == 2)
      return terms2;
    else
      return terms3;
  }
};

FixedOrderOptimizer::FixedOrderOptimizer(const Instance& instance, FixedOrderOptions options)
    : instance_(&instance), options_(options), work_(std::make_unique<Workspace>()) {
  if (instance.dimension() == 3)
    work_->terms3.build(instance);
  else
    work_->terms2.build(instance);
  const double point_radius = kPointRadius * instance.diameter();
  for (const Target& t : instance.targets()) work_->is_point.push_back(t.reach() <= point_radius);
}
FixedOrderOptimizer::~FixedOrderOptimizer() = default;
FixedOrderOptimizer::FixedOrderOptimizer(FixedOrderOptimizer&&) noexcept = default;
FixedOrderOptimizer& FixedOrderOptimizer::operator=(FixedOrderOptimizer&&) noexcept = default;

namespace {

template <int D>
void load(tour::BarrierPath<D>& path, const Instance& inst,
          const FixedOrderOptimizer::Workspace& ws, std::span<const int> order, Point origin) {
  const int m = static_cast<int>(order.size());
  path.resize(m);
  for (int k = 0; k < m; ++k) {
    const int id = order[k];
    path.set_position(k, to_vec<D>(inst[id].anchor() - origin), !ws.is_point[id],
                      ws.template table<D>().of(id));
  }
}

// Moves a warm point strictly inside its target, `margin` (relative to its reach, at most half)
// from the boundary: for a disk along the radius, for other shapes towards the anchor.
template <int D>
void set_warm(tour::BarrierPath<D>& path, int k, Point offset, double margin, double reach) {
  auto y = to_vec<D>(offset);
  const auto terms = path.terms_of(k);
  if (terms.size() == 1 && terms[0].kind == Constraint::kBall && terms[0].c.isZero()) {
    const double r = terms[0].r;
    const double n = y.norm();
    const double limit = r - std::min(0.5 * r, margin);
    if (n > limit) y *= limit / n;
  } else {
    y *= 1.0 - std::min(0.5, margin / reach);
    for (int i = 0; i < 60 && !shapes::strictly_inside<D>(terms, y); ++i) y *= 0.5;
  }
  path.y[k] = y;
}

// Target id as a free node of BoundaryNewton: false unless its one barrier term is a disk around
// its anchor.
bool as_disk(const Instance& inst, const FixedOrderOptimizer::Workspace& ws, int id,
             tour::ChainNode& node) {
  const auto terms = ws.terms2.of(id);
  if (terms.size() != 1 || terms[0].kind != Constraint::kBall || !terms[0].c.isZero()) return false;
  node.centre = inst[id].anchor();
  node.radius = terms[0].r;
  return true;
}

// The active-set phase of a warm solve of a closed route (2D, its free targets disks around
// their anchors): BoundaryNewton on the whole cycle from the warm points, kept where the
// certificate of its leg directions closes the gap. Returns false where it does not.
bool boundary_solve(const Instance& inst, const FixedOrderOptions& opt,
                    FixedOrderOptimizer::Workspace& ws, std::span<const int> order,
                    std::span<const Point> warm, OrderOptimum& out) {
  const int m = static_cast<int>(order.size());
  ws.chain_nodes.resize(m);
  ws.chain_points.assign(warm.begin(), warm.end());
  for (int k = 0; k < m; ++k) {
    const int id = order[k];
    tour::ChainNode& node = ws.chain_nodes[k];
    node.fixed = ws.is_point[id];
    if (node.fixed) {
      node.centre = inst[id].anchor();
      ws.chain_points[k] = node.centre;
      continue;
    }
    if (!as_disk(inst, ws, id, node)) return false;
  }
  if (!ws.boundary.solve(ws.chain_nodes, ws.chain_points, true)) return false;
  ws.shapes.resize(m);
  for (int k = 0; k < m; ++k) ws.shapes[k] = &inst[order[k]].shape();
  const auto directions = ws.boundary.directions();
  ws.directions.assign(directions.begin(), directions.end());
  const double length = closed_length(ws.chain_points);
  const double lower =
      tour::certified_bound(ws.shapes, ws.directions, inst[order.front()].anchor());
  if (length - lower > opt.relative_gap * std::max(length, 1e-6 * inst.diameter())) return false;
  out.points = ws.chain_points;
  out.length = length;
  out.lower_bound = std::min(lower, length);
  out.converged = true;
  out.newton_steps = ws.boundary.steps();
  out.directions = ws.directions;
  return true;
}

// Whole-route active-set solves are tried while their moving success share (weight 1/64) stays
// at least kGateShare, else on every kProbeEvery-th solve only: a failed attempt costs about as
// much as the barrier solve after it (branch and bound, per child: dsj1000_or10 30 % successes,
// 34 Newton steps a failure, 15.6 -> 72 s tried always; kroD100rdmRad 99 %, 5 steps a success).
// With the gate at 0.8 and probes every 128 dsj1000_or10 and lin318_or10 are back at their times
// without the phase (bench/results/exact-active-set-96dc3b3.md).
constexpr double kSuccessWeight = 1.0 / 64.0;
constexpr double kGateShare = 0.8;
constexpr long kProbeEvery = 128;

bool gate_open(FixedOrderOptimizer::Workspace& ws) {
  if (ws.whole_success >= kGateShare || ++ws.whole_skipped >= kProbeEvery) {
    ws.whole_skipped = 0;
    return true;
  }
  return false;
}

template <int D>
OrderOptimum solve_impl(const Instance& inst, const FixedOrderOptions& opt,
                        FixedOrderOptimizer::Workspace& ws, tour::BarrierPath<D>& path,
                        std::span<const int> order, std::span<const Point> warm, double prune_level,
                        bool closed = true) {
  const int m = static_cast<int>(order.size());
  OrderOptimum out;
  if (m == 0) throw std::invalid_argument("FixedOrderOptimizer: empty order");
  if constexpr (D == 2)
    if (opt.active_set && closed && m >= 3 && !warm.empty() && gate_open(ws)) {
      const bool ok = boundary_solve(inst, opt, ws, order, warm, out);
      ws.whole_success += kSuccessWeight * ((ok ? 1.0 : 0.0) - ws.whole_success);
      if (ok) return out;  // else `out` is untouched
    }
  const Point origin = inst[order.front()].anchor();
  load(path, inst, ws, order, origin);
  if (!closed) path.missing_leg = m - 1;  // a path: no leg back to the first target
  ws.shapes.resize(m);
  ws.directions.resize(m);
  for (int k = 0; k < m; ++k) ws.shapes[k] = &inst[order[k]].shape();
  // Scale: length of the tour through the anchors.
  path.evaluate_legs(0.0);
  const double scale = std::max(path.length, 1e-6 * inst.diameter());
  double lower = 0.0;
  bool converged = false;
  auto certified = [&]() {
    for (int k = 0; k < m; ++k) ws.directions[k] = to_point<D>(path.dual[k]);
    lower = tour::certified_bound(ws.shapes, ws.directions, origin);
    const double tol = opt.relative_gap * std::max(path.length, 1e-6 * inst.diameter());
    converged = path.length - lower <= tol;
    return converged;
  };
  // At the centre for weight mu the gap is at most 3 mu per free position.
  const double mu_final = opt.relative_gap * scale / (4.0 * m);
  // Pruning: the certificate at the current (centred) iterate already reaches the level.
  std::function<bool()> give_up;
  if (std::isfinite(prune_level))
    give_up = [&]() {
      for (int k = 0; k < m; ++k) ws.directions[k] = to_point<D>(path.dual[k]);
      const double b = tour::certified_bound(ws.shapes, ws.directions, origin);
      if (b < prune_level) return false;
      lower = std::max(lower, b);
      out.pruned = true;
      return true;
    };
  auto attempt = [&](const tour::Schedule& schedule, bool use_warm) {
    double mu = scale / m;
    for (int k = 0; k < m; ++k) path.y[k].setZero();
    if (use_warm) {
      mu *= opt.warm_mu_factor;
      for (int k = 0; k < m; ++k)
        if (path.is_free[k])
          set_warm(path, k, warm[k] - inst[order[k]].anchor(), mu, inst[order[k]].reach());
    }
    out.newton_steps += tour::follow_path<D>(path, mu, mu_final, opt.max_newton_steps, schedule,
                                             certified, give_up);
    if (out.pruned) return;
    if (!converged) certified();
  };
  if (m == 1) {
    converged = true;
    path.length = 0.0;
  } else {
    attempt(warm.empty() ? tour::kFast : tour::kFastWarm, !warm.empty());
    if (!converged && !out.pruned) attempt(tour::kSafe, false);
  }
  out.points.resize(m);
  for (int k = 0; k < m; ++k) out.points[k] = inst[order[k]].anchor() + to_point<D>(path.y[k]);
  out.length = closed ? closed_length(out.points) : path_length(out.points);
  out.lower_bound = std::min(lower, out.length);
  out.converged = converged;
  if (closed && m > 1) out.directions = ws.directions;
  return out;
}

// The active-set phase of a window (2D, its free targets disks around their anchors): the chain
// from position `start` over `len` positions, both ends fixed, solved by BoundaryNewton. Returns
// false (points untouched) where it does not apply or does not reach the chain's optimum.
bool boundary_window(const Instance& inst, FixedOrderOptimizer::Workspace& ws,
                     std::span<const int> order, std::span<Point> points, int start, int len,
                     std::span<Point> directions) {
  const int m = static_cast<int>(order.size());
  ws.chain_nodes.resize(len);
  ws.chain_points.resize(len);
  for (int s = 0; s < len; ++s) {
    const int k = (start + s) % m;
    const int id = order[k];
    tour::ChainNode& node = ws.chain_nodes[s];
    ws.chain_points[s] = points[k];
    node.fixed = s == 0 || s + 1 == len || ws.is_point[id];
    if (node.fixed) {
      node.centre = points[k];
      continue;
    }
    if (!as_disk(inst, ws, id, node)) return false;
  }
  if (!ws.boundary.solve(ws.chain_nodes, ws.chain_points)) return false;
  for (int s = 1; s + 1 < len; ++s) points[(start + s) % m] = ws.chain_points[s];
  if (!directions.empty())
    for (int s = 0; s + 1 < len; ++s) directions[(start + s) % m] = ws.boundary.directions()[s];
  return true;
}

// Re-optimises points[first .. first+count-1] (cyclically) with the others fixed, down to the
// barrier weight `accuracy` times the chain's length per position / 3, or to `min_mu` when that
// is positive. With `directions` given (solve_local), the window's legs' directions (from the
// fixed point before it to the fixed point after it) are written there, a failed path is tried
// once more with the safe schedule, and a second failure leaves the points and returns NaN.
template <int D>
double window_impl(const Instance& inst, const FixedOrderOptions& opt,
                   FixedOrderOptimizer::Workspace& ws, tour::BarrierPath<D>& path,
                   std::span<const int> order, std::span<Point> points, int first, int count,
                   double accuracy, double min_mu = 0.0, std::span<Point> directions = {}) {
  const int m = static_cast<int>(order.size());
  count = std::min(count, m);
  if (m < 2 || count <= 0) return inst.route().length(order, points);
  // The window plus its two fixed neighbours, as an open chain closed by a fixed leg.
  const int len = std::min(count + 2, m);
  const int start = ((first - 1) % m + m) % m;
  if constexpr (D == 2)
    if (opt.active_set && len < m &&
        boundary_window(inst, ws, order, points, start, len, directions))
      return inst.route().length(order, points);
  path.resize(len);
  const Point origin = points[start];
  const auto& table = ws.template table<D>();
  for (int s = 0; s < len; ++s) {
    const int k = (start + s) % m;
    const int id = order[k];
    const bool inside = len < m ? (s >= 1 && s <= count) : true;
    if (inside && !ws.is_point[id]) {
      path.set_position(s, to_vec<D>(inst[id].anchor() - origin), true, table.of(id));
      path.y[s] = to_vec<D>(points[k] - inst[id].anchor());  // the current points give the scale
    } else  // fixed positions sit at their current point
      path.set_position(s, to_vec<D>(points[k] - origin), false, table.of(id));
  }
  path.evaluate_legs(0.0);
  const double chain_length = path.length;
  const double mu0 = 1e-3 * std::max(chain_length, 1e-12 * inst.diameter()) / len;
  auto start_at_points = [&] {  // the free positions at the current points, moved inside
    for (int s = 0; s < len; ++s) {
      const int k = (start + s) % m;
      if (path.is_free[s])
        set_warm(path, s, points[k] - inst[order[k]].anchor(), mu0, inst[order[k]].reach());
    }
  };
  start_at_points();
  // When the window does not cover the tour, the leg closing the chain (last -> first) is not
  // part of it: both ends are fixed, so its constant length does not affect the optimum.
  if (min_mu <= 0.0)
    min_mu = accuracy * std::max(chain_length, 1e-12 * inst.diameter()) / (3.0 * len);
  bool arrived = false;
  tour::follow_path<D>(path, std::max(mu0, min_mu), min_mu, 200, tour::kWindow, {}, {}, &arrived);
  if (!arrived && !directions.empty()) {  // solve_local: once more, safely, from where it was
    start_at_points();
    tour::follow_path<D>(path, std::max(mu0, min_mu), min_mu, 400, tour::kSafe, {}, {}, &arrived);
    if (!arrived) return std::numeric_limits<double>::quiet_NaN();
  }
  for (int s = 0; s < len; ++s) {
    const int k = (start + s) % m;
    if (path.is_free[s]) points[k] = inst[order[k]].anchor() + to_point<D>(path.y[s]);
  }
  if (!directions.empty() && len < m)  // the legs but the one closing the chain
    for (int s = 0; s + 1 < len; ++s) directions[(start + s) % m] = to_point<D>(path.dual[s]);
  return inst.route().length(order, points);
}

}  // namespace

OrderOptimum FixedOrderOptimizer::solve(std::span<const int> order) {
  return solve(order, {});
}

OrderOptimum FixedOrderOptimizer::solve(std::span<const int> order, std::span<const Point> warm) {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  return solve_route(order, warm, kNever);
}

OrderOptimum FixedOrderOptimizer::solve_path(std::span<const int> order,
                                             std::span<const Point> warm) {
  if (!warm.empty() && warm.size() != order.size())
    throw std::invalid_argument("FixedOrderOptimizer: warm points do not match the order");
  constexpr double kNever = std::numeric_limits<double>::infinity();
  if (instance_->dimension() == 3)
    return solve_impl<3>(*instance_, options_, *work_, work_->path3, order, warm, kNever, false);
  return solve_impl<2>(*instance_, options_, *work_, work_->path2, order, warm, kNever, false);
}

OrderOptimum FixedOrderOptimizer::solve_or_prune(std::span<const int> order,
                                                 std::span<const Point> warm, double level) {
  return solve_route(order, warm, level);
}

// A closed route's cycle as it is; an open route's cycle as its path, from the position after
// the break to the one before it (F left out, its point set to its anchor).
OrderOptimum FixedOrderOptimizer::solve_route(std::span<const int> order,
                                              std::span<const Point> warm, double level) {
  if (!warm.empty() && warm.size() != order.size())
    throw std::invalid_argument("FixedOrderOptimizer: warm points do not match the order");
  auto run = [&](std::span<const int> o, std::span<const Point> w, bool closed) {
    if (instance_->dimension() == 3)
      return solve_impl<3>(*instance_, options_, *work_, work_->path3, o, w, level, closed);
    return solve_impl<2>(*instance_, options_, *work_, work_->path2, o, w, level, closed);
  };
  const Route& route = instance_->route();
  if (route.closed()) return run(order, warm, true);
  const int m = static_cast<int>(order.size());
  const int b = route.break_at(order);
  const bool with_free = order[b] == route.free_node();
  const int count = with_free ? m - 1 : m;
  if (count == 0) {  // F alone
    OrderOptimum out;
    out.points = {(*instance_)[order[0]].anchor()};
    out.converged = true;
    return out;
  }
  Workspace& ws = *work_;
  ws.path_order.resize(count);
  ws.path_warm.resize(warm.empty() ? 0 : count);
  for (int s = 0; s < count; ++s) {
    const int k = (b + 1 + s) % m;
    ws.path_order[s] = order[k];
    if (!warm.empty()) ws.path_warm[s] = warm[k];
  }
  OrderOptimum r = run(ws.path_order, ws.path_warm, false);
  std::vector<Point> points(m);
  for (int s = 0; s < count; ++s) points[(b + 1 + s) % m] = r.points[s];
  if (with_free) points[b] = (*instance_)[order[b]].anchor();
  r.points = std::move(points);
  return r;
}

OrderOptimum FixedOrderOptimizer::solve_local(std::span<const int> order,
                                              std::span<const Point> points,
                                              std::span<const Point> directions,
                                              std::span<const int> changed) {
  const int m = static_cast<int>(order.size());
  if (points.size() != order.size() || directions.size() != order.size())
    throw std::invalid_argument("FixedOrderOptimizer: points or directions do not match the order");
  Workspace& ws = *work_;
  std::vector<int>& positions = ws.local_positions;
  positions.clear();
  for (int k : changed) {
    if (k < 0 || k >= m) throw std::invalid_argument("FixedOrderOptimizer: no such position");
    positions.push_back(k);
  }
  std::sort(positions.begin(), positions.end());
  positions.erase(std::unique(positions.begin(), positions.end()), positions.end());
  auto whole = [&](std::span<const Point> warm) {
    OrderOptimum r = solve(order, warm);
    r.window_points = m;
    return r;
  };
  if (!instance_->route().closed() || m < kLocalMinimum || positions.empty()) return whole(points);
  OrderOptimum out;
  out.points.assign(points.begin(), points.end());
  out.directions.assign(directions.begin(), directions.end());
  ws.shapes.resize(m);
  for (int k = 0; k < m; ++k) ws.shapes[k] = &(*instance_)[order[k]].shape();
  const Point origin = (*instance_)[order.front()].anchor();
  const double floor = 1e-6 * instance_->diameter();
  // The barrier weight of solve()'s last iterate: the same gap per position.
  const double min_mu = options_.relative_gap * std::max(closed_length(out.points), floor) /
                        (4.0 * static_cast<double>(m));
  // Windows around the changed positions, then around the positions where the certificate's
  // gap still lies (the windows' borders, where fixed points meet the new directions), until the
  // gap closes, or until the windows would have cost a whole solve.
  std::vector<double>& gap = ws.local_gap;
  for (int round = 0; round < kLocalRounds; ++round) {
    const auto arcs = tour::changed_arcs(positions, m, 2 * kLocalMargin + 1,
                                         [](int, int) { return kLocalMargin; });
    const int count = tour::total_count(arcs);
    if (2 * count >= m || out.window_points + count > m) break;
    bool failed = false;
    for (const tour::Arc& arc : arcs) {
      const double length =
          instance_->dimension() == 3
              ? window_impl<3>(*instance_, options_, ws, ws.path3, order, out.points, arc.first,
                               arc.count, 0.0, min_mu, out.directions)
              : window_impl<2>(*instance_, options_, ws, ws.path2, order, out.points, arc.first,
                               arc.count, 0.0, min_mu, out.directions);
      failed = failed || std::isnan(length);
    }
    out.window_points += count;
    if (failed) break;  // a window's path went wrong: the whole solve
    out.length = closed_length(out.points);
    out.lower_bound =
        std::min(tour::certified_bound(ws.shapes, out.directions, origin), out.length);
    const double tolerance = options_.relative_gap * std::max(out.length, floor);
    if (out.length - out.lower_bound <= tolerance) {
      out.converged = true;
      return out;
    }
    // The next windows: around the positions holding the largest parts of the gap (more than
    // their share of the tolerance), as many as leave less than half the tolerance to the others.
    tour::gap_by_position(ws.shapes, out.directions, out.points, gap);
    double rest = std::accumulate(gap.begin(), gap.end(), 0.0);
    ws.local_order.clear();
    for (int k = 0; k < m; ++k)
      if (gap[k] > tolerance / m) ws.local_order.push_back(k);
    std::sort(ws.local_order.begin(), ws.local_order.end(),
              [&](int a, int b) { return gap[a] > gap[b]; });
    positions.clear();
    for (int k : ws.local_order) {
      if (rest <= 0.5 * tolerance) break;
      positions.push_back(k);
      rest -= gap[k];
    }
    std::sort(positions.begin(), positions.end());
    if (positions.empty()) break;  // rounding: the whole solve decides
  }
  OrderOptimum r = whole(out.points);
  r.window_points += out.window_points;
  return r;
}

double FixedOrderOptimizer::optimize_window(std::span<const int> order, std::span<Point> points,
                                            int first, int count, double relative_accuracy) {
  if (points.size() != order.size())
    throw std::invalid_argument("FixedOrderOptimizer: points do not match the order");
  const Route& route = instance_->route();
  if (!route.closed()) {
    // A window over F's legs (or the whole route) is solved whole: its chain would count them.
    const int m = static_cast<int>(order.size());
    const int f = route.free_node() >= 0 ? route.break_at(order) : -1;
    const int len = std::min(count + 2, m);
    const int offset = ((f - first + 1) % m + m) % m;  // F's place in the chain from first - 1
    if (len >= m || (f >= 0 && offset < len)) {
      const OrderOptimum r = solve(order, points);
      std::copy(r.points.begin(), r.points.end(), points.begin());
      return r.length;
    }
  }
  if (instance_->dimension() == 3)
    return window_impl<3>(*instance_, options_, *work_, work_->path3, order, points, first, count,
                          relative_accuracy);
  return window_impl<2>(*instance_, options_, *work_, work_->path2, order, points, first, count,
                        relative_accuracy);
}

CarriedOver carry_over(const Instance& instance, std::span<const int> previous_order,
                       const OrderOptimum& previous, std::span<const int> order) {
  const std::size_t old_m = previous_order.size(), m = order.size();
  if (previous.points.size() != old_m || previous.directions.size() != old_m)
    throw std::invalid_argument("carry_over: the optimum does not match its order");
  std::vector<int> old_position(instance.size(), -1);
  for (std::size_t k = 0; k < old_m; ++k) old_position[previous_order[k]] = static_cast<int>(k);
  CarriedOver out;
  out.points.resize(m);
  out.directions.assign(m, Point{});
  for (std::size_t k = 0; k < m; ++k) {
    const int at = old_position[order[k]];
    out.points[k] = at >= 0 ? previous.points[at] : instance[order[k]].anchor();
  }
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t j = k + 1 == m ? 0 : k + 1;
    const int a = old_position[order[k]], b = old_position[order[j]];
    const bool both = a >= 0 && b >= 0;
    if (both && static_cast<std::size_t>(b) == (a + 1) % old_m) {
      out.directions[k] = previous.directions[a];
    } else if (both && static_cast<std::size_t>(a) == (b + 1) % old_m) {
      out.directions[k] = -1.0 * previous.directions[b];
    } else {
      out.changed.push_back(static_cast<int>(k));
      out.changed.push_back(static_cast<int>(j));
    }
  }
  return out;
}

}  // namespace tspcn
