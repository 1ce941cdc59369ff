#include "heuristic/cheapest_insertion.hpp"

#include <algorithm>
#include <limits>
#include <queue>

#include "geometry/point_between.hpp"

namespace tspcn::heuristic {
namespace {

double cross(Point o, Point a, Point b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// The convex hull of the ids' centres (x, y), counter-clockwise (Andrew's monotone chain); one id
// per distinct hull corner, collinear points left out.
std::vector<int> convex_hull(const Instance& instance, std::vector<int> ids) {
  auto c = [&](int id) { return instance[id].anchor(); };
  std::sort(ids.begin(), ids.end(), [&](int a, int b) {
    const Point p = c(a), q = c(b);
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    return a < b;
  });
  std::vector<int> hull(2 * ids.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < ids.size(); ++i) {  // lower chain
    while (k >= 2 && cross(c(hull[k - 2]), c(hull[k - 1]), c(ids[i])) <= 0) --k;
    hull[k++] = ids[i];
  }
  for (std::size_t i = ids.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && cross(c(hull[k - 2]), c(hull[k - 1]), c(ids[i])) <= 0) --k;
    hull[k++] = ids[i];
  }
  hull.resize(k > 1 ? k - 1 : k);  // the last point repeats the first
  return hull;
}

}  // namespace

std::vector<int> cheapest_insertion_order(const Instance& instance, const std::vector<int>& ids,
                                          const NeighborLists& neighbors) {
  if (ids.size() < 4) return ids;
  const std::vector<int> hull = convex_hull(instance, ids);
  if (hull.size() < 2) return ids;  // every centre coincides: any order is as good
  const std::size_t size = instance.size();
  constexpr int kNone = -1;
  std::vector<int> succ(size, kNone), pred(size, kNone);
  for (std::size_t k = 0; k < hull.size(); ++k) {
    succ[hull[k]] = hull[(k + 1) % hull.size()];
    pred[hull[(k + 1) % hull.size()]] = hull[k];
  }
  std::vector<int> tour = hull;       // the ids on the tour; each names its leg id -> succ[id]
  std::vector<char> member(size, 0);  // the lists may name targets that are not to be ordered
  for (int id : ids) member[id] = 1;
  std::vector<std::vector<int>> near(size);  // a target's neighbours and those it neighbours
  for (int id : ids)
    for (int nb : neighbors.of(id))
      if (member[nb]) near[id].push_back(nb), near[nb].push_back(id);
  for (int id : ids) {  // mutual neighbours appear twice
    std::sort(near[id].begin(), near[id].end());
    near[id].erase(std::unique(near[id].begin(), near[id].end()), near[id].end());
  }
  auto detour = [&](int id, int a) {
    return geometry::best_point_between(instance[id], instance[a].anchor(),
                                        instance[succ[a]].anchor())
        .cost;
  };
  // Each pending target's cheapest known leg a -> end[id] and its detour; entries of the queue
  // are checked when taken (the target may be on the tour, its leg gone, or a cheaper one known).
  std::vector<double> cost(size, std::numeric_limits<double>::infinity());
  std::vector<int> leg(size, kNone), end(size, kNone);
  struct Entry {
    double cost;
    int id, a, b;
    bool operator>(const Entry& o) const { return cost != o.cost ? cost > o.cost : id > o.id; }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  auto consider = [&](int id, int a) {
    // The detour's cheap lower bound first: above the cost known, the leg cannot win (nor tie).
    if (instance[id].shape().detour_at_least(instance[a].anchor(), instance[succ[a]].anchor()) >
        cost[id])
      return;
    const double d = detour(id, a);
    if (d < cost[id] || (d == cost[id] && a < leg[id])) cost[id] = d, leg[id] = a;
  };
  // The legs next to the target's neighbours on the tour; every leg when none is on it.
  auto rescan = [&](int id) {
    cost[id] = std::numeric_limits<double>::infinity();
    leg[id] = kNone;
    for (int nb : neighbors.of(id))
      if (succ[nb] != kNone) consider(id, nb), consider(id, pred[nb]);
    if (leg[id] == kNone)
      for (int a : tour) consider(id, a);
    end[id] = succ[leg[id]];
    queue.push({cost[id], id, leg[id], end[id]});
  };
  for (int id : ids)
    if (succ[id] == kNone) rescan(id);
  while (!queue.empty()) {
    const Entry e = queue.top();
    queue.pop();
    if (succ[e.id] != kNone || e.a != leg[e.id] || e.b != end[e.id] || e.cost != cost[e.id])
      continue;              // on the tour already, or a newer entry stands for it
    if (succ[e.a] != e.b) {  // its leg was split by an insertion: look again
      rescan(e.id);
      continue;
    }
    succ[e.id] = e.b, pred[e.id] = e.a;
    succ[e.a] = e.id, pred[e.b] = e.id;
    tour.push_back(e.id);
    // The new legs a -> id and id -> b, for the targets near id still off the tour.
    for (int other : near[e.id]) {
      if (succ[other] != kNone) continue;
      const int leg_before = leg[other];
      const double before = cost[other];
      consider(other, e.a);
      consider(other, e.id);
      if (leg[other] != leg_before || cost[other] != before) {
        end[other] = succ[leg[other]];
        queue.push({cost[other], other, leg[other], end[other]});
      }
    }
  }
  std::vector<int> order;
  order.reserve(ids.size());
  int id = hull.front();
  do {
    order.push_back(id);
    id = succ[id];
  } while (id != hull.front());
  return order;
}

}  // namespace tspcn::heuristic
