#include "geometry/point_between.hpp"

#include <algorithm>
#include <cmath>

namespace tspcn::geometry {

Point closest_on_segment(Point a, Point b, Point q) {
  const Point ab = b - a;
  const double len2 = dot(ab, ab);
  if (len2 <= 0.0) return a;
  const double t = std::clamp(dot(q - a, ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

Detour best_point_between(const Target& target, Point a, Point b) {
  const Point c = target.center;
  const double r = target.radius;
  const double ab = distance(a, b);
  const Point q = closest_on_segment(a, b, c);
  if (distance(q, c) <= r) return {q, 0.0};
  if (r == 0.0) return {c, std::max(distance(a, c) + distance(c, b) - ab, 0.0)};
  // Both a and b lie outside the target. The optimum lies on the boundary, in the plane through
  // a, b and c, on the arc between the directions to a and b: work in that plane's 2D frame.
  const Point ua = a - c;
  const double la = norm(ua);
  const Point e1 = (1.0 / la) * ua;
  const Point ub = b - c;
  const Point perp = ub - dot(ub, e1) * e1;
  const double lp = norm(perp);
  Point e2;
  if (lp > 1e-300) {
    e2 = (1.0 / lp) * perp;
  } else {  // a, b, c collinear, c beyond one end of the segment: the point facing it
    const Point p = c + r * e1;
    return {p, std::max(distance(a, p) + distance(p, b) - ab, 0.0)};
  }
  const double bx = dot(ub, e1), by = dot(ub, e2);  // a is at (la, 0), b at (bx, by), by > 0
  const double theta_b = std::atan2(by, bx);        // in (0, pi)
  // f(t) = |A - r u(t)| + |B - r u(t)|; f'(0) < 0 < f'(theta_b). Safeguarded Newton on f'.
  auto derivs = [&](double t, double& f1, double& f2) {
    const double ct = std::cos(t), st = std::sin(t);
    const double px = r * ct, py = r * st;
    const double dax = px - la, day = py, dbx = px - bx, dby = py - by;
    const double na = std::hypot(dax, day), nb = std::hypot(dbx, dby);
    const double tx = -r * st, ty = r * ct;   // dp/dt
    const double sx = -r * ct, sy = -r * st;  // d2p/dt2
    const double ga = (dax * tx + day * ty) / na, gb = (dbx * tx + dby * ty) / nb;
    f1 = ga + gb;
    f2 = (tx * tx + ty * ty + dax * sx + day * sy - ga * ga) / na +
         (tx * tx + ty * ty + dbx * sx + dby * sy - gb * gb) / nb;
  };
  double lo = 0.0, hi = theta_b, t = 0.5 * theta_b;
  for (int it = 0; it < 100; ++it) {
    double f1, f2;
    derivs(t, f1, f2);
    if (f1 < 0.0)
      lo = t;
    else
      hi = t;
    double next = (f2 > 0.0) ? t - f1 / f2 : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - t) <= 1e-15 * (1.0 + std::abs(t)) || hi - lo <= 1e-15) {
      t = next;
      break;
    }
    t = next;
  }
  const Point p = c + (r * std::cos(t)) * e1 + (r * std::sin(t)) * e2;
  const double cost = distance(a, p) + distance(p, b) - ab;
  return {p, std::max(cost, 0.0)};
}

}  // namespace tspcn::geometry
