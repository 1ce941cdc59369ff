#include "exact/greedy_completion.hpp"

#include <algorithm>
#include <limits>

#include "exact/coverage.hpp"
#include "tour/route_legs.hpp"

namespace tspcn::exact {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

// Each missing target is inserted on the leg nearest to it, at the point of the target closest to
// that leg, in the order of those points along the leg (an open route's break has no legs; when
// no leg is left, the target goes where its detour is least).
void insert_on_nearest_legs(const Instance& inst, const std::vector<int>& ids,
                            std::vector<int>& order, std::vector<Point>& points) {
  const std::vector<int> node_order = order;
  const std::vector<Point> node_points = points;
  const std::size_t m = node_order.size();
  std::vector<char> in(inst.size(), 0);
  for (int id : node_order) in[id] = 1;
  struct Insert {
    double t;
    int id;
    Point p;
  };
  std::vector<std::vector<Insert>> on_leg(m);
  const Route& route = inst.route();
  for (int id : ids) {
    if (in[id]) continue;
    const Target& t = inst[id];
    double best = kInf;
    std::size_t leg = 0;
    Point at;
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t j = (k + 1) % m;
      if (route.no_leg(node_order[k], node_order[j])) continue;
      const Point q = t.shape().closest_on_segment_to(node_points[k], node_points[j]);
      const double d = t.distance_to(q);
      if (d < best) best = d, leg = k, at = q;
    }
    if (!(best < kInf)) {  // no leg: the cheapest detour (next to F)
      for (std::size_t k = 0; k < m; ++k) {
        const std::size_t j = (k + 1) % m;
        const Detour d = tour::detour_on_leg(route, t, node_order[k], node_points[k], node_order[j],
                                             node_points[j]);
        if (d.cost < best) best = d.cost, leg = k, at = d.point;
      }
    }
    const Point p = t.shape().project(at);
    const Point a = node_points[leg], b = node_points[(leg + 1) % m];
    const double len2 = dot(b - a, b - a);
    on_leg[leg].push_back({len2 > 0.0 ? dot(at - a, b - a) / len2 : 0.0, id, p});
  }
  order.clear();
  points.clear();
  for (std::size_t k = 0; k < m; ++k) {
    order.push_back(node_order[k]);
    points.push_back(node_points[k]);
    auto& list = on_leg[k];
    std::sort(list.begin(), list.end(), [](const Insert& x, const Insert& y) {
      return x.t != y.t ? x.t < y.t : x.id < y.id;
    });
    for (const Insert& e : list) {
      order.push_back(e.id);
      points.push_back(e.p);
    }
  }
}

void complete_greedily(const Instance& inst, const std::vector<int>& ids, std::vector<int>& order,
                       std::vector<Point>& points, double tolerance) {
  std::vector<char> in(inst.size(), 0);
  for (int id : order) in[id] = 1;
  std::vector<std::pair<double, int>> missing;
  for (int id : ids)
    if (!in[id]) {
      const double d = distance_to_tour(inst, inst[id], order, points);
      if (d > tolerance) missing.push_back({-d, id});
    }
  std::sort(missing.begin(), missing.end());
  for (const auto& [neg_distance, id] : missing) {
    (void)neg_distance;
    const std::size_t m = points.size();
    double best = kInf;
    std::size_t at = 0;
    Point p;
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t j = (k + 1) % m;
      const auto d = tour::detour_on_leg_below(inst.route(), inst[id], order[k], points[k],
                                               order[j], points[j], best);
      if (d.cost < best) best = d.cost, at = k, p = d.point;
      if (best <= tolerance) break;  // already touched
    }
    if (best <= tolerance) continue;  // left to insert_on_nearest_legs
    order.insert(order.begin() + at + 1, id);
    points.insert(points.begin() + at + 1, p);
  }
  insert_on_nearest_legs(inst, ids, order, points);
}

}  // namespace tspcn::exact
