#include "heuristic/route_opening.hpp"

#include <limits>

namespace tspcn::heuristic {

std::vector<int> open_route(const Instance& instance, const std::vector<int>& closed_order) {
  const Route& route = instance.route();
  if (route.closed()) return closed_order;
  std::vector<int> order = closed_order;
  const int m = static_cast<int>(order.size());
  auto at = [&](int k) { return instance[order[((k % m) + m) % m]].anchor(); };
  const int s = route.start(), e = route.end(), f = route.free_node();
  if (m == 0) {
    std::vector<int> nodes;
    for (const int id : {e, s, f})
      if (id >= 0) nodes.push_back(id);
    return nodes;
  }
  double best = std::numeric_limits<double>::infinity();
  int leg = 0;  // the leg from position leg to leg + 1
  bool reversed = false;
  if (s >= 0 && e >= 0) {  // cut a leg a -> b: E after a, S before b, or S after a, E before b
    const Point ps = instance[s].anchor(), pe = instance[e].anchor();
    for (int k = 0; k < m; ++k) {
      const Point a = at(k), b = at(k + 1);
      const double base = distance(a, b);
      const double forward = distance(a, pe) + distance(ps, b) - base;
      const double backward = distance(a, ps) + distance(pe, b) - base;
      if (forward < best) best = forward, leg = k, reversed = false;
      if (backward < best) best = backward, leg = k, reversed = true;
    }
    const std::vector<int> pair = reversed ? std::vector<int>{s, e} : std::vector<int>{e, s};
    order.insert(order.begin() + leg + 1, pair.begin(), pair.end());
    return order;
  }
  if (s < 0 && e < 0) {  // F on the longest leg
    best = -1.0;
    for (int k = 0; k < m; ++k)
      if (const double d = distance(at(k), at(k + 1)); d > best) best = d, leg = k;
    order.insert(order.begin() + leg + 1, f);
    return order;
  }
  const int fixed = s >= 0 ? s : e;
  const Point p = instance[fixed].anchor();
  for (int k = 0; k < m; ++k) {
    const Point a = at(k), b = at(k + 1);
    const double cost = distance(a, p) + distance(p, b) - distance(a, b);
    if (cost < best) best = cost, leg = k;
  }
  // a, fixed, b: the break (F) goes on the longer of the legs a-fixed and fixed-b.
  const bool before = distance(at(leg), p) > distance(p, at(leg + 1));
  const std::vector<int> trio = before ? std::vector<int>{f, fixed} : std::vector<int>{fixed, f};
  order.insert(order.begin() + leg + 1, trio.begin(), trio.end());
  return order;
}

}  // namespace tspcn::heuristic
