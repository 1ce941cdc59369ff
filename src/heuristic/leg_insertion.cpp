#include "heuristic/leg_insertion.hpp"

#include <algorithm>

#include "tour/route_legs.hpp"

namespace tspcn::heuristic {
namespace {

// Keeps the leg after `a` in `best` when the detour through target `id` is shorter there.
void try_leg(const Instance& instance, const TourState& tour, int id, int a, LegChoice& best) {
  const int b = tour.succ(a);
  const auto d = tour::detour_on_leg_below(tour.route(), instance[id], a, tour.point(a), b,
                                           tour.point(b), best.cost);
  if (d.cost < best.cost) best = {a, d.cost, d.point};
}

}  // namespace

LegChoice cheapest_leg_near(const Instance& instance, const NeighborLists& neighbors,
                            const TourState& tour, int id) {
  LegChoice best;
  for (int nb : neighbors.of(id))
    if (tour.contains(nb))
      try_leg(instance, tour, id, nb, best), try_leg(instance, tour, id, tour.pred(nb), best);
  return best;
}

void insert_cheapest(const Instance& instance, const NeighborLists& neighbors, TourState& tour,
                     int id) {
  LegChoice best = cheapest_leg_near(instance, neighbors, tour, id);
  if (best.after < 0)
    for (int a : tour.order()) try_leg(instance, tour, id, a, best);
  if (best.after < 0 && tour.size() == 2) {
    // Only the route's two own nodes (a ruin took every target out): both legs join the locked
    // pair, so neither passed; the target goes between them (found by tests/stress/run).
    const int a = tour.at(0), b = tour.succ(a);
    const Detour d =
        tour::detour_on_path_leg(tour.route(), instance[id], a, tour.point(a), b, tour.point(b));
    best = {a, d.cost, d.point};
  }
  tour.insert_after(id, best.after);
  tour.point(id) = best.point;
}

void insert_all_cheapest(const Instance& instance, const NeighborLists& neighbors, TourState& tour,
                         std::vector<int> ids) {
  struct Pending {
    int after;
    double along;
    int id;
    Point point;
  };
  std::vector<Pending> pending;
  std::vector<int> alone, order;
  while (!ids.empty()) {
    pending.clear();
    alone.clear();
    for (int id : ids) {
      const LegChoice leg = cheapest_leg_near(instance, neighbors, tour, id);
      if (leg.after < 0) {
        alone.push_back(id);
        continue;
      }
      const Point pa = tour.point(leg.after), pb = tour.point(tour.succ(leg.after));
      const double len2 = dot(pb - pa, pb - pa);
      const double along = len2 > 0.0 ? dot(leg.point - pa, pb - pa) / len2 : 0.0;
      pending.push_back({leg.after, along, id, leg.point});
    }
    if (pending.empty()) {  // no neighbour on the tour: one is put on its best leg of all,
      insert_cheapest(instance, neighbors, tour, alone.back());  // which gives the next wave
      alone.pop_back();                                          // its neighbours
      ids.swap(alone);
      continue;
    }
    std::sort(pending.begin(), pending.end(), [&](const Pending& x, const Pending& y) {
      if (x.after != y.after) return tour.position(x.after) < tour.position(y.after);
      return x.along != y.along ? x.along < y.along : x.id < y.id;
    });
    order.clear();
    std::size_t next = 0;
    for (int id : tour.order()) {
      order.push_back(id);
      for (; next < pending.size() && pending[next].after == id; ++next)
        order.push_back(pending[next].id);
    }
    TourState grown(instance.size(), order, tour.route());
    for (int id : tour.order()) grown.point(id) = tour.point(id);
    for (const Pending& p : pending) grown.point(p.id) = p.point;
    tour = std::move(grown);
    ids.swap(alone);
  }
}

}  // namespace tspcn::heuristic
