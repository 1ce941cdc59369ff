#include "fleet/plan_legs.hpp"

namespace tspcn::fleet {

double PlanLegs::removal_saving(const VehicleRoute& r, int k) const {
  if (r.points.size() == 1) return ends_->length(r.points);  // an empty route is not driven
  const Point p = r.points[k];
  const std::optional<Point> a = before(r, k), b = after(r, k);
  double s = 0.0;
  if (a) s += distance(*a, p);
  if (b) s += distance(p, *b);
  if (a && b) s -= distance(*a, *b);
  return s;
}

Detour PlanLegs::through(int id, const std::optional<Point>& a,
                         const std::optional<Point>& b) const {
  const Target& t = (*instance_)[id];
  if (a && b) {
    Detour d = t.shape().best_point_between(*a, *b);
    d.cost += distance(*a, *b);
    return d;
  }
  if (a || b) {
    const Point q = t.shape().project(a ? *a : *b);
    return Detour{q, distance(q, a ? *a : *b)};
  }
  return Detour{t.anchor(), 0.0};
}

Detour PlanLegs::insertion(const VehicleRoute& r, int id, int j) const {
  const int m = static_cast<int>(r.points.size());
  const std::optional<Point> a = j > 0 ? std::optional<Point>(r.points[j - 1]) : head_of(r);
  const std::optional<Point> b = j < m ? std::optional<Point>(r.points[j]) : tail_of(r);
  Detour d = through(id, a, b);
  if (a && b && m > 0) d.cost -= distance(*a, *b);  // an empty route is not driven: all of it
  return d;
}

double PlanLegs::prefix(const VehicleRoute& r, int i, const std::vector<double>& along) const {
  if (i < 0) return 0.0;
  return (ends_->head() ? distance(*ends_->head(), r.points[0]) : 0.0) + along[i];
}

double PlanLegs::suffix(const VehicleRoute& r, int i, const std::vector<double>& along) const {
  const int m = static_cast<int>(r.points.size());
  if (i >= m) return 0.0;
  return along[m - 1] - along[i] +
         (ends_->tail() ? distance(r.points[m - 1], *ends_->tail()) : 0.0);
}

double PlanLegs::join(const std::optional<Point>& x, const std::optional<Point>& y) const {
  const std::optional<Point> a = x ? x : ends_->head();
  const std::optional<Point> b = y ? y : ends_->tail();
  if (!x && !y) return 0.0;  // an empty route
  return a && b ? distance(*a, *b) : 0.0;
}

std::vector<double> path_along(const VehicleRoute& r) {
  std::vector<double> along(r.points.size(), 0.0);
  for (std::size_t i = 1; i < r.points.size(); ++i)
    along[i] = along[i - 1] + distance(r.points[i - 1], r.points[i]);
  return along;
}

}  // namespace tspcn::fleet
