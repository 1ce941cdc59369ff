#include "fleet/split.hpp"

#include <algorithm>
#include <limits>

namespace tspcn::fleet {
namespace {

// Above this many stops times vehicles the split is greedy (the exact one is O(K n^2)).
constexpr long kLargestExactSplit = 20000;

Plan plan_of(const std::vector<int>& stops, const std::vector<Point>& points,
             const std::vector<int>& cuts, int vehicles, const auto& piece) {
  Plan plan;
  plan.routes.resize(vehicles);
  for (std::size_t r = 0; r + 1 < cuts.size(); ++r) {
    VehicleRoute& route = plan.routes[r];
    route.stops.assign(stops.begin() + cuts[r], stops.begin() + cuts[r + 1]);
    route.points.assign(points.begin() + cuts[r], points.begin() + cuts[r + 1]);
    route.length = piece(cuts[r], cuts[r + 1] - 1);
  }
  return plan;
}

// Pieces as long as `cap` allows, from the front (a piece's length only grows as it takes more
// stops): the cut points, or empty when more than `vehicles` pieces are needed.
std::vector<int> greedy_cuts(int n, double cap, int vehicles, const auto& piece) {
  std::vector<int> cuts{0};
  int first = 0;
  while (first < n) {
    int last = first;
    while (last + 1 < n && piece(first, last + 1) <= cap) ++last;
    cuts.push_back(last + 1);
    if (static_cast<int>(cuts.size()) - 1 > vehicles) return {};
    first = last + 1;
  }
  return cuts;
}

// For large instances: the least cap (bisection) whose greedy pieces number at most K, and for
// "sum" the route limit itself.
Plan greedy_split(const std::vector<int>& stops, const std::vector<Point>& points,
                  const auto& piece, const Objective& objective) {
  const int n = static_cast<int>(stops.size()), k = objective.vehicles();
  double hi = piece(0, n - 1), lo = 0.0;
  std::vector<int> cuts{0, n};
  if (!objective.is_max()) {
    std::vector<int> c = greedy_cuts(n, objective.limit(), k, piece);
    if (!c.empty()) cuts = std::move(c);
    return plan_of(stops, points, cuts, k, piece);
  }
  for (int step = 0; step < 60 && hi - lo > 1e-9 * hi; ++step) {
    const double mid = 0.5 * (lo + hi);
    std::vector<int> c = greedy_cuts(n, mid, k, piece);
    if (c.empty())
      lo = mid;
    else
      hi = mid, cuts = std::move(c);
  }
  return plan_of(stops, points, cuts, k, piece);
}

// A cell of the split's table: the best score of the first j stops in at most k pieces, and
// where its last piece begins.
struct SplitCell {
  Score score{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
              std::numeric_limits<double>::infinity()};
  int from = -1;
};

// With timing: the same recursion, each piece grown from its first stop (its lateness is
// scheduled as it grows), without the length-only pruning. O(K n^2) schedule steps.
Plan timed_split(const std::vector<int>& stops, const std::vector<Point>& points,
                 const Objective& objective, const Schedule& schedule, const auto& piece) {
  const int n = static_cast<int>(stops.size()), k_max = objective.vehicles();
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<SplitCell>> best(k_max + 1, std::vector<SplitCell>(n + 1));
  for (int k = 0; k <= k_max; ++k) best[k][0].score = Score{};
  for (int k = 1; k <= k_max; ++k) {
    for (int j = 1; j <= n; ++j) best[k][j] = best[k - 1][j];  // fewer pieces
    for (int i = 0; i < n; ++i) {
      const Score& before = best[k - 1][i].score;
      if (before.violation == inf) continue;
      Schedule::Walk walk(schedule);
      for (int j = i + 1; j <= n; ++j) {
        walk.add(stops[j - 1], points[j - 1]);
        const double l = piece(i, j - 1);
        Score s;
        s.violation = before.violation + objective.violation(l, walk.lateness());
        s.objective = objective.is_max() ? std::max(before.objective, l) : before.objective + l;
        s.total = before.total + l;
        if (Objective::better(s, best[k][j].score)) best[k][j] = SplitCell{s, i};
      }
    }
  }
  std::vector<int> cuts{n};
  for (int k = k_max, j = n; k > 0 && j > 0; --k) {
    const int i = best[k][j].from;
    if (i < 0) continue;  // as good with fewer pieces
    cuts.push_back(i);
    j = i;
  }
  std::reverse(cuts.begin(), cuts.end());
  Plan plan = plan_of(stops, points, cuts, k_max, piece);
  for (VehicleRoute& r : plan.routes) r.lateness = schedule.lateness(r.stops, r.points);
  return plan;
}

}  // namespace

Plan split_route(const std::vector<int>& stops, const std::vector<Point>& points,
                 const RouteEnds& ends, const Objective& objective, const Schedule& schedule) {
  const int n = static_cast<int>(stops.size());
  const int k_max = objective.vehicles();
  if (n == 0) return Plan{std::vector<VehicleRoute>(k_max)};
  // along[i]: the length of the path from points[0] to points[i].
  std::vector<double> along(n, 0.0);
  for (int i = 1; i < n; ++i) along[i] = along[i - 1] + distance(points[i - 1], points[i]);
  auto piece = [&](int first, int last) {  // the route through points[first..last]
    double l = along[last] - along[first];
    if (ends.head()) l += distance(*ends.head(), points[first]);
    if (ends.tail()) l += distance(points[last], *ends.tail());
    if (ends.cyclic()) l += distance(points[last], points[first]);  // back to its first stop
    return l;
  };
  const bool exact = static_cast<long>(n) * k_max <= kLargestExactSplit;
  if (schedule.active() && exact) return timed_split(stops, points, objective, schedule, piece);
  if (!exact) {
    Plan plan = greedy_split(stops, points, piece, objective);
    for (VehicleRoute& r : plan.routes) r.lateness = schedule.lateness(r.stops, r.points);
    return plan;
  }
  // best[k][j]: the best score of the first j stops in at most k pieces (lexicographic as
  // Objective::better: violation, then objective, then total).
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double limit = objective.limit();
  struct Cell {
    Score score{inf, inf, inf};
    int from = -1;
  };
  std::vector<std::vector<Cell>> best(k_max + 1, std::vector<Cell>(n + 1));
  best[0][0].score = Score{};
  for (int k = 1; k <= k_max; ++k) {
    best[k][0].score = Score{};
    for (int j = 1; j <= n; ++j) {
      Cell cell = best[k - 1][j];  // fewer pieces
      // Longer pieces (smaller i) are never shorter: once the piece alone is no better than
      // the cell, no longer one is.
      for (int i = j - 1; i >= 0; --i) {
        const double l = piece(i, j - 1);
        if (cell.score.violation == 0.0 &&
            (l > limit || (objective.is_max() && l >= cell.score.objective)))
          break;
        const Score& before = best[k - 1][i].score;
        if (before.violation == inf) continue;
        Score s;
        s.violation = before.violation + (l > limit ? l - limit : 0.0);
        s.objective = objective.is_max() ? std::max(before.objective, l) : before.objective + l;
        s.total = before.total + l;
        if (Objective::better(s, cell.score)) cell = Cell{s, i};
      }
      best[k][j] = cell;
    }
  }
  Plan plan;
  plan.routes.resize(k_max);
  int j = n, r = 0;
  for (int k = k_max; k > 0 && j > 0; --k) {
    const int i = best[k][j].from;
    if (i < 0) continue;  // as good with fewer pieces
    VehicleRoute& route = plan.routes[r++];
    route.stops.assign(stops.begin() + i, stops.begin() + j);
    route.points.assign(points.begin() + i, points.begin() + j);
    route.length = piece(i, j - 1);
    j = i;
  }
  return plan;
}

}  // namespace tspcn::fleet
