#include "fleet/inter_route_descent.hpp"

#include <algorithm>
#include <numeric>

namespace tspcn::fleet {
namespace {

// A move is taken when its estimate improves the score by more than this share: well above the
// fixed-order optimizer's accuracy (1e-9), whose noise could otherwise make a move and its
// reverse both look better. And a descent makes at most this many passes over the targets.
constexpr double kMinGain = 1e-7;
constexpr int kMostPasses = 100;

struct Where {
  int route = -1, position = -1;
};

class Descent {
 public:
  Descent(Plan& plan, const Objective& objective, const PlanLegs& legs,
          const heuristic::NeighborLists& neighbors, RouteOptimizer& optimizer,
          std::size_t target_count)
      : plan_(plan),
        objective_(objective),
        legs_(legs),
        neighbors_(neighbors),
        optimizer_(optimizer),
        where_(target_count),
        along_(plan.routes.size()) {
    for (int r = 0; r < static_cast<int>(plan_.routes.size()); ++r) index(r);
  }

  // One move for target id, the best one found near it, if it improves the plan.
  bool improve(int id) {
    const Where w = where_[id];
    if (w.route < 0) return false;
    lengths_.clear();
    late_.clear();
    for (const VehicleRoute& r : plan_.routes)
      lengths_.push_back(r.length), late_.push_back(r.lateness);
    const Score now = objective_.score(lengths_, late_);
    Move best;
    best.score = now;
    const VehicleRoute& from = plan_.routes[w.route];
    const double saving = legs_.removal_saving(from, w.position);
    // Relocate next to each neighbour in another route, or into an empty route.
    auto try_relocate = [&](int s, int j) {
      const Detour d = legs_.insertion(plan_.routes[s], id, j);
      consider(id, w, Move{Move::kRelocate, {}, s, j, -1, d.point, {}}, from.length - saving,
               plan_.routes[s].length + d.cost, best);
    };
    for (int s = 0; s < static_cast<int>(plan_.routes.size()); ++s)
      if (s != w.route && plan_.routes[s].stops.empty()) {
        try_relocate(s, 0);
        break;  // empty routes are all alike
      }
    for (int nb : neighbors_.of(id)) {
      const Where v = where_[nb];
      if (v.route < 0) continue;
      if (v.route == w.route) {
        for (int j : {v.position, v.position + 1})
          if (j != w.position && j != w.position + 1) try_shift(id, w, j, saving, best);
        const int a = std::min(w.position, v.position), b = std::max(w.position, v.position);
        try_two_opt(id, w, a, b, best);
        try_two_opt(id, w, a - 1, b - 1, best);
        continue;
      }
      try_relocate(v.route, v.position);
      try_relocate(v.route, v.position + 1);
      try_exchange(id, w, nb, v, best);
      try_tail_swap(id, w, v, best);
    }
    if (!Objective::better(best.score, now, kMinGain)) return false;
    apply(id, w, best);
    return true;
  }

  DescentStatistics statistics;

 private:
  struct Move {
    enum Kind { kNone, kRelocate, kExchange, kTailSwap, kShift, kTwoOpt } kind = kNone;
    Score score;
    int route = -1, position = -1, other = -1;  // relocate, shift: into route before position
    Point point{}, other_point{};               // exchange: other = the neighbour's id
  };                                            // 2-opt: reverse position + 1 .. other

  // The route's point at position k: where it comes from for k = -1, where it goes for
  // k = size (PlanLegs::head_of, tail_of; either may be missing: a free end).
  std::optional<Point> at_or_end(const VehicleRoute& r, int k) const {
    if (k < 0) return legs_.head_of(r);
    if (k >= static_cast<int>(r.points.size())) return legs_.tail_of(r);
    return r.points[k];
  }
  static double leg(const std::optional<Point>& a, const std::optional<Point>& b) {
    return a && b ? distance(*a, *b) : 0.0;
  }

  // Within the route: id moved to before position j (a leg that does not touch it).
  void try_shift(int id, Where w, int j, double saving, Move& best) {
    const VehicleRoute& r = plan_.routes[w.route];
    const Detour d = legs_.insertion(r, id, j);
    const double l = r.length - saving + d.cost;
    consider(id, w, Move{Move::kShift, {}, w.route, j, -1, d.point, {}}, l, l, best);
  }

  // Within the route: positions a + 1 .. b reversed (2-opt), the legs a, a + 1 and b, b + 1
  // becoming a, b and a + 1, b + 1.
  void try_two_opt(int id, Where w, int a, int b, Move& best) {
    const int route = w.route;
    const VehicleRoute& r = plan_.routes[route];
    if (a < -1 || b >= static_cast<int>(r.points.size()) || a + 1 >= b) return;
    const double l = r.length - leg(at_or_end(r, a), at_or_end(r, a + 1)) -
                     leg(at_or_end(r, b), at_or_end(r, b + 1)) +
                     leg(at_or_end(r, a), at_or_end(r, b)) +
                     leg(at_or_end(r, a + 1), at_or_end(r, b + 1));
    consider(id, w, Move{Move::kTwoOpt, {}, route, a, b, {}, {}}, l, l, best);
  }

  void index(int r) {
    const VehicleRoute& route = plan_.routes[r];
    along_[r] = path_along(route);
    for (int k = 0; k < static_cast<int>(route.stops.size()); ++k)
      where_[route.stops[k]] = Where{r, k};
  }

  Score score_with(int r, double lr, double xr, int s, double ls, double xs) {
    scratch_ = lengths_;
    scratch_late_ = late_;
    scratch_[r] = lr, scratch_late_[r] = xr;
    scratch_[s] = ls, scratch_late_[s] = xs;
    return objective_.score(scratch_, scratch_late_);
  }

  // The move m of id (at w) making route w.route lr long and route m.route ls: kept as the best
  // if it beats it. The lengths alone decide first (lateness only adds to the violation); with
  // timing the changed routes are then built and scheduled.
  void consider(int id, Where w, Move m, double lr, double ls, Move& best) {
    m.score = score_with(w.route, lr, 0.0, m.route, ls, 0.0);
    if (!Objective::better(m.score, best.score)) return;
    if (legs_.schedule().active()) {
      build(id, w, m, new_r_, new_s_);
      const Schedule& timing = legs_.schedule();
      const double xr = timing.lateness(new_r_.stops, new_r_.points);
      const double xs = m.route == w.route ? xr : timing.lateness(new_s_.stops, new_s_.points);
      m.score = score_with(w.route, lr, xr, m.route, ls, xs);
      if (!Objective::better(m.score, best.score)) return;
    }
    best = m;
  }

  void try_exchange(int id, Where w, int nb, Where v, Move& best) {
    const VehicleRoute& r = plan_.routes[w.route];
    const VehicleRoute& s = plan_.routes[v.route];
    const std::optional<Point> ra = legs_.before(r, w.position), rb = legs_.after(r, w.position);
    const std::optional<Point> sa = legs_.before(s, v.position), sb = legs_.after(s, v.position);
    auto two_legs = [](const std::optional<Point>& a, Point p, const std::optional<Point>& b) {
      return (a ? distance(*a, p) : 0.0) + (b ? distance(p, *b) : 0.0);
    };
    const Detour into_r = legs_.through(nb, ra, rb), into_s = legs_.through(id, sa, sb);
    const double lr = r.length - two_legs(ra, r.points[w.position], rb) + into_r.cost;
    const double ls = s.length - two_legs(sa, s.points[v.position], sb) + into_s.cost;
    consider(id, w, Move{Move::kExchange, {}, v.route, v.position, nb, into_s.point, into_r.point},
             lr, ls, best);
  }

  // Route r keeps its stops up to id and continues with route s's from the neighbour on; s
  // keeps its stops before the neighbour and continues with r's after id.
  void try_tail_swap(int id, Where w, Where v, Move& best) {
    const VehicleRoute& r = plan_.routes[w.route];
    const VehicleRoute& s = plan_.routes[v.route];
    const std::vector<double>& ar = along_[w.route];
    const std::vector<double>& as = along_[v.route];
    const int i = w.position, j = v.position - 1;  // r cut after i, s after j
    auto at = [](const VehicleRoute& x, int k) {
      return k >= 0 && k < static_cast<int>(x.points.size()) ? std::optional<Point>(x.points[k])
                                                             : std::nullopt;
    };
    double lr, ls;
    if (legs_.ends().cyclic()) {
      // Cycles: x's stops up to k, then y's from l on, and back to the first of them.
      auto joined = [&](const VehicleRoute& x, const std::vector<double>& xa, int k,
                        const VehicleRoute& y, const std::vector<double>& ya, int l) {
        const int n = static_cast<int>(y.points.size());
        const std::optional<Point> first = k >= 0 ? at(x, 0) : at(y, l);
        const std::optional<Point> last = l < n ? at(y, n - 1) : at(x, k);
        return (k >= 0 ? xa[k] : 0.0) + legs_.join(at(x, k), at(y, l)) +
               (l < n ? ya[n - 1] - ya[l] : 0.0) + (first && last ? distance(*last, *first) : 0.0);
      };
      lr = joined(r, ar, i, s, as, j + 1);
      ls = joined(s, as, j, r, ar, i + 1);
    } else {
      lr = legs_.prefix(r, i, ar) + legs_.join(at(r, i), at(s, j + 1)) + legs_.suffix(s, j + 1, as);
      ls = legs_.prefix(s, j, as) + legs_.join(at(s, j), at(r, i + 1)) + legs_.suffix(r, i + 1, ar);
    }
    consider(id, w, Move{Move::kTailSwap, {}, v.route, v.position, -1, {}, {}}, lr, ls, best);
  }

  // The routes after move m of id (at w): nr for w.route, ns for m.route (unused when the move
  // stays within w.route). Points held, new ones from the move.
  void build(int id, Where w, const Move& m, VehicleRoute& nr, VehicleRoute& ns) const {
    const VehicleRoute& r = plan_.routes[w.route];
    const VehicleRoute& s = plan_.routes[m.route];
    nr.stops = r.stops, nr.points = r.points;
    if (m.kind == Move::kRelocate) {
      nr.stops.erase(nr.stops.begin() + w.position);
      nr.points.erase(nr.points.begin() + w.position);
      ns.stops = s.stops, ns.points = s.points;
      ns.stops.insert(ns.stops.begin() + m.position, id);
      ns.points.insert(ns.points.begin() + m.position, m.point);
    } else if (m.kind == Move::kExchange) {
      nr.stops[w.position] = m.other;
      nr.points[w.position] = m.other_point;
      ns.stops = s.stops, ns.points = s.points;
      ns.stops[m.position] = id;
      ns.points[m.position] = m.point;
    } else if (m.kind == Move::kShift) {
      nr.stops.erase(nr.stops.begin() + w.position);
      nr.points.erase(nr.points.begin() + w.position);
      const int j = m.position > w.position ? m.position - 1 : m.position;
      nr.stops.insert(nr.stops.begin() + j, id);
      nr.points.insert(nr.points.begin() + j, m.point);
    } else if (m.kind == Move::kTwoOpt) {
      std::reverse(nr.stops.begin() + m.position + 1, nr.stops.begin() + m.other + 1);
      std::reverse(nr.points.begin() + m.position + 1, nr.points.begin() + m.other + 1);
    } else {
      const int i = w.position, j = m.position - 1;
      nr.stops.assign(r.stops.begin(), r.stops.begin() + i + 1);
      nr.points.assign(r.points.begin(), r.points.begin() + i + 1);
      nr.stops.insert(nr.stops.end(), s.stops.begin() + j + 1, s.stops.end());
      nr.points.insert(nr.points.end(), s.points.begin() + j + 1, s.points.end());
      ns.stops.assign(s.stops.begin(), s.stops.begin() + j + 1);
      ns.points.assign(s.points.begin(), s.points.begin() + j + 1);
      ns.stops.insert(ns.stops.end(), r.stops.begin() + i + 1, r.stops.end());
      ns.points.insert(ns.points.end(), r.points.begin() + i + 1, r.points.end());
    }
  }

  void apply(int id, Where w, const Move& m) {
    build(id, w, m, new_r_, new_s_);
    std::swap(plan_.routes[w.route], new_r_);
    if (m.route != w.route) std::swap(plan_.routes[m.route], new_s_);
    switch (m.kind) {
      case Move::kRelocate:
        ++statistics.relocations;
        break;
      case Move::kExchange:
        ++statistics.exchanges;
        break;
      case Move::kShift:
        ++statistics.shifts;
        break;
      case Move::kTwoOpt:
        ++statistics.two_opts;
        break;
      default:
        ++statistics.tail_swaps;
    }
    optimizer_.optimize_points(plan_.routes[w.route]);
    if (m.route != w.route) optimizer_.optimize_points(plan_.routes[m.route]);
    index(w.route);
    index(m.route);
  }

  Plan& plan_;
  const Objective& objective_;
  const PlanLegs& legs_;
  const heuristic::NeighborLists& neighbors_;
  RouteOptimizer& optimizer_;
  std::vector<Where> where_;
  std::vector<std::vector<double>> along_;  // path_along of each route
  std::vector<double> lengths_, scratch_, late_, scratch_late_;
  VehicleRoute new_r_, new_s_;  // the routes a move makes
};

}  // namespace

DescentStatistics inter_route_descent(Plan& plan, const Objective& objective, const PlanLegs& legs,
                                      const heuristic::NeighborLists& neighbors,
                                      RouteOptimizer& optimizer, std::mt19937_64& rng,
                                      const heuristic::SearchClock& clock) {
  std::vector<int> ids;
  for (const VehicleRoute& r : plan.routes) ids.insert(ids.end(), r.stops.begin(), r.stops.end());
  Descent descent(plan, objective, legs, neighbors, optimizer, legs.instance().size());
  bool improved = true;
  for (int pass = 0; improved && pass < kMostPasses && !clock.out_of_time(); ++pass) {
    improved = false;
    std::shuffle(ids.begin(), ids.end(), rng);
    for (int id : ids) {
      if (clock.out_of_time()) break;
      improved = descent.improve(id) || improved;
    }
  }
  return descent.statistics;
}

}  // namespace tspcn::fleet
