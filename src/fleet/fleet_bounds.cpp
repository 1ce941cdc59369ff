#include "fleet/fleet_bounds.hpp"

#include <algorithm>
#include <limits>

namespace tspcn::fleet {

double lone_route_length(const PlanLegs& legs, int id) {
  return legs.through(id, legs.ends().head(), legs.ends().tail()).cost;
}

double shared_route_bound(const PlanLegs& legs, const std::vector<int>& stops, int k) {
  const std::size_t n = stops.size();
  if (k < 1 || n <= static_cast<std::size_t>(k) || n > kLargestForest) return 0.0;
  const Instance& instance = legs.instance();
  const RouteEnds& ends = legs.ends();
  // Each target's anchor and reach, and its distance from the head and to the tail (0 where
  // free) as gap_between has them: exact for disks and balls, a lower bound for every shape.
  std::vector<double> from(n, 0.0), to(n, 0.0), reach(n);
  std::vector<Point> at(n);
  double magnitude = instance.diameter();
  for (std::size_t i = 0; i < n; ++i) {
    const Target& t = instance[stops[i]];
    at[i] = t.anchor(), reach[i] = t.reach();
    if (ends.head()) from[i] = gap_between(*ends.head(), 0.0, at[i], reach[i]);
    if (ends.tail()) to[i] = gap_between(*ends.tail(), 0.0, at[i], reach[i]);
    magnitude = std::max({magnitude, from[i], to[i], reach[i]});
  }
  const auto gap = [&](std::size_t i, std::size_t j) {
    return gap_between(at[i], reach[i], at[j], reach[j]);
  };
  // The shortest a route through i and j can be, and through i, j and l (every order).
  const auto pair = [&](std::size_t i, std::size_t j) {
    if (ends.cyclic()) return 2.0 * gap(i, j);
    return gap(i, j) + std::min(from[i] + to[j], from[j] + to[i]);
  };
  const auto triple = [&](std::size_t i, std::size_t j, std::size_t l) {
    if (ends.cyclic()) return gap(i, j) + gap(j, l) + gap(l, i);
    double least = std::numeric_limits<double>::infinity();
    std::size_t v[3] = {i, j, l};
    std::sort(v, v + 3);
    do {
      least = std::min(least, from[v[0]] + gap(v[0], v[1]) + gap(v[1], v[2]) + to[v[2]]);
    } while (std::next_permutation(v, v + 3));
    return least;
  };
  // 2k + 1 targets far apart, greedily: the longest pair, then each time the target whose least
  // pair with those chosen is longest.
  const std::size_t wanted = std::min(n, 2 * static_cast<std::size_t>(k) + 1);
  double longest = -1.0;
  std::size_t bi = 0, bj = 1;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (const double v = pair(i, j); v > longest) longest = v, bi = i, bj = j;
  std::vector<std::size_t> chosen{bi, bj};
  std::vector<double> least(n, std::numeric_limits<double>::infinity());
  std::vector<char> in(n, 0);
  in[bi] = in[bj] = 1;
  while (chosen.size() < wanted) {
    std::size_t next = n;
    for (std::size_t x = 0; x < n; ++x) {
      if (in[x]) continue;
      least[x] = std::min(least[x], pair(x, chosen.back()));
      if (chosen.size() == 2) least[x] = std::min(least[x], pair(x, chosen.front()));
      if (next == n || least[x] > least[next]) next = x;
    }
    in[next] = 1;
    chosen.push_back(next);
  }
  // Of the first k + 1 two share a route; of all 2k + 1 three do.
  double two = std::numeric_limits<double>::infinity(), three = two;
  for (std::size_t a = 0; a < chosen.size(); ++a)
    for (std::size_t b = a + 1; b < chosen.size(); ++b) {
      if (b <= static_cast<std::size_t>(k)) two = std::min(two, pair(chosen[a], chosen[b]));
      for (std::size_t c = b + 1; c < chosen.size(); ++c)
        three = std::min(three, triple(chosen[a], chosen[b], chosen[c]));
    }
  if (chosen.size() < 2 * static_cast<std::size_t>(k) + 1) three = 0.0;
  // Each bound is a few roundings of distances up to the magnitude.
  constexpr double eps = std::numeric_limits<double>::epsilon();
  return std::max(0.0, std::max(two, three) - 32.0 * eps * magnitude);
}

double fleet_lower_bound(const PlanLegs& legs, const std::vector<int>& stops,
                         const Objective& objective, double single, double upper) {
  double lone = 0.0;
  for (int id : stops) lone = std::max(lone, lone_route_length(legs, id));
  const int k = objective.vehicles();
  const RouteEnds& ends = legs.ends();
  double sum = single;  // a depot's (or one vehicle's)
  const Instance& instance = legs.instance();
  const bool depot = ends.head() && ends.tail() && *ends.head() == *ends.tail();
  if (k > 1 && !depot) {
    if (ends.head() && ends.tail()) {
      sum = std::max(single - (k - 1) * distance(*ends.head(), *ends.tail()),
                     gap_forest_bound(instance, stops, {*ends.head(), *ends.tail()}, 1, upper));
    } else if (ends.head() || ends.tail()) {
      const Point fixed = ends.head() ? *ends.head() : *ends.tail();
      sum = std::max(0.5 * single, gap_forest_bound(instance, stops, {fixed}, 1, upper));
    } else {  // paths free at both ends, or cycles without a depot (each at least a path)
      sum = gap_forest_bound(instance, stops, {}, k, upper);
    }
  }
  sum = std::max(sum, lone);
  if (!objective.is_max()) return sum;
  return std::max({sum / k, lone, k > 1 ? shared_route_bound(legs, stops, k) : 0.0});
}

}  // namespace tspcn::fleet
