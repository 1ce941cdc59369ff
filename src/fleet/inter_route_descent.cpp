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
    for (const VehicleRoute& r : plan_.routes) lengths_.push_back(r.length);
    const Score now = objective_.score(lengths_);
    Move best;
    best.score = now;
    const VehicleRoute& from = plan_.routes[w.route];
    const double saving = legs_.removal_saving(from, w.position);
    // Relocate next to each neighbour in another route, or into an empty route.
    auto try_relocate = [&](int s, int j) {
      const Detour d = legs_.insertion(plan_.routes[s], id, j);
      const Score sc =
          score_with(w.route, from.length - saving, s, plan_.routes[s].length + d.cost);
      if (Objective::better(sc, best.score))
        best = Move{Move::kRelocate, sc, s, j, -1, d.point, {}};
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
        try_two_opt(w.route, a, b, best);
        try_two_opt(w.route, a - 1, b - 1, best);
        continue;
      }
      try_relocate(v.route, v.position);
      try_relocate(v.route, v.position + 1);
      try_exchange(id, w, nb, v, best);
      try_tail_swap(w, v, best);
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

  // The route's point at position k: the head for k = -1, the tail for k = size (either may be
  // missing: a free end).
  std::optional<Point> at_or_end(const VehicleRoute& r, int k) const {
    if (k < 0) return legs_.ends().head();
    if (k >= static_cast<int>(r.points.size())) return legs_.ends().tail();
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
    const Score sc = score_with(w.route, l, w.route, l);
    if (Objective::better(sc, best.score))
      best = Move{Move::kShift, sc, w.route, j, -1, d.point, {}};
  }

  // Within the route: positions a + 1 .. b reversed (2-opt), the legs a, a + 1 and b, b + 1
  // becoming a, b and a + 1, b + 1.
  void try_two_opt(int route, int a, int b, Move& best) {
    const VehicleRoute& r = plan_.routes[route];
    if (a < -1 || b >= static_cast<int>(r.points.size()) || a + 1 >= b) return;
    const double l = r.length - leg(at_or_end(r, a), at_or_end(r, a + 1)) -
                     leg(at_or_end(r, b), at_or_end(r, b + 1)) +
                     leg(at_or_end(r, a), at_or_end(r, b)) +
                     leg(at_or_end(r, a + 1), at_or_end(r, b + 1));
    const Score sc = score_with(route, l, route, l);
    if (Objective::better(sc, best.score)) best = Move{Move::kTwoOpt, sc, route, a, b, {}, {}};
  }

  void index(int r) {
    const VehicleRoute& route = plan_.routes[r];
    along_[r] = path_along(route);
    for (int k = 0; k < static_cast<int>(route.stops.size()); ++k)
      where_[route.stops[k]] = Where{r, k};
  }

  Score score_with(int r, double lr, int s, double ls) {
    scratch_ = lengths_;
    scratch_[r] = lr;
    scratch_[s] = ls;
    return objective_.score(scratch_);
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
    const Score sc = score_with(w.route, lr, v.route, ls);
    if (Objective::better(sc, best.score))
      best = Move{Move::kExchange, sc, v.route, v.position, nb, into_s.point, into_r.point};
  }

  // Route r keeps its stops up to id and continues with route s's from the neighbour on; s
  // keeps its stops before the neighbour and continues with r's after id.
  void try_tail_swap(Where w, Where v, Move& best) {
    const VehicleRoute& r = plan_.routes[w.route];
    const VehicleRoute& s = plan_.routes[v.route];
    const std::vector<double>& ar = along_[w.route];
    const std::vector<double>& as = along_[v.route];
    const int i = w.position, j = v.position - 1;  // r cut after i, s after j
    auto at = [](const VehicleRoute& x, int k) {
      return k >= 0 && k < static_cast<int>(x.points.size()) ? std::optional<Point>(x.points[k])
                                                             : std::nullopt;
    };
    const double lr =
        legs_.prefix(r, i, ar) + legs_.join(at(r, i), at(s, j + 1)) + legs_.suffix(s, j + 1, as);
    const double ls =
        legs_.prefix(s, j, as) + legs_.join(at(s, j), at(r, i + 1)) + legs_.suffix(r, i + 1, ar);
    const Score sc = score_with(w.route, lr, v.route, ls);
    if (Objective::better(sc, best.score))
      best = Move{Move::kTailSwap, sc, v.route, v.position, -1, {}, {}};
  }

  void apply(int id, Where w, const Move& m) {
    VehicleRoute& r = plan_.routes[w.route];
    VehicleRoute& s = plan_.routes[m.route];
    if (m.kind == Move::kRelocate) {
      r.stops.erase(r.stops.begin() + w.position);
      r.points.erase(r.points.begin() + w.position);
      s.stops.insert(s.stops.begin() + m.position, id);
      s.points.insert(s.points.begin() + m.position, m.point);
      ++statistics.relocations;
    } else if (m.kind == Move::kExchange) {
      r.stops[w.position] = m.other;
      r.points[w.position] = m.other_point;
      s.stops[m.position] = id;
      s.points[m.position] = m.point;
      ++statistics.exchanges;
    } else if (m.kind == Move::kShift) {
      r.stops.erase(r.stops.begin() + w.position);
      r.points.erase(r.points.begin() + w.position);
      const int j = m.position > w.position ? m.position - 1 : m.position;
      r.stops.insert(r.stops.begin() + j, id);
      r.points.insert(r.points.begin() + j, m.point);
      ++statistics.shifts;
    } else if (m.kind == Move::kTwoOpt) {
      std::reverse(r.stops.begin() + m.position + 1, r.stops.begin() + m.other + 1);
      std::reverse(r.points.begin() + m.position + 1, r.points.begin() + m.other + 1);
      ++statistics.two_opts;
    } else {
      const int i = w.position, j = m.position - 1;
      VehicleRoute nr, ns;
      nr.stops.assign(r.stops.begin(), r.stops.begin() + i + 1);
      nr.points.assign(r.points.begin(), r.points.begin() + i + 1);
      nr.stops.insert(nr.stops.end(), s.stops.begin() + j + 1, s.stops.end());
      nr.points.insert(nr.points.end(), s.points.begin() + j + 1, s.points.end());
      ns.stops.assign(s.stops.begin(), s.stops.begin() + j + 1);
      ns.points.assign(s.points.begin(), s.points.begin() + j + 1);
      ns.stops.insert(ns.stops.end(), r.stops.begin() + i + 1, r.stops.end());
      ns.points.insert(ns.points.end(), r.points.begin() + i + 1, r.points.end());
      r = std::move(nr);
      s = std::move(ns);
      ++statistics.tail_swaps;
    }
    optimizer_.optimize_points(r);
    if (m.route != w.route) optimizer_.optimize_points(s);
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
  std::vector<double> lengths_, scratch_;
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
