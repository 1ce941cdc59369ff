// Evaluation of the dual certificate of an order with its rounding error bounded.
#include "tour/order_certificate.hpp"

#include <cmath>
#include <limits>

#include "tspcn/fixed_order_optimizer.hpp"

namespace tspcn {
namespace tour {

double certified_bound(std::span<const Point> centers, std::span<const double> radii,
                       std::span<const Point> directions, Point origin) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  const std::size_t m = centers.size();
  if (m < 2) return 0.0;
  // Directions scaled into the unit ball with room for the rounding of their norm.
  auto unit_ball = [&](Point w) {
    const double n = norm(w);
    const double cap = 1.0 - 8.0 * eps;
    return n > cap ? (cap / n) * w : w;
  };
  double sum = 0.0, abs_sum = 0.0, err = 0.0;
  Point w_prev = unit_ball(directions[m - 1]);
  for (std::size_t i = 0; i < m; ++i) {
    const Point w_i = unit_ball(directions[i]);
    const Point v = w_prev - w_i;
    const Point c = centers[i] - origin;
    const double cv = c.x * v.x + c.y * v.y + c.z * v.z;
    const double rv = radii[i] * norm(v);
    const double term = cv - rv;
    // Rounding of v, of c - origin, of the dot product and of the norm: at most 6 eps of the
    // magnitudes involved each; doubled for margin.
    const double mag = std::abs(c.x * v.x) + std::abs(c.y * v.y) + std::abs(c.z * v.z) + rv;
    err += 12.0 * eps * mag;
    sum += term;
    abs_sum += std::abs(term) + std::abs(sum);
    w_prev = w_i;
  }
  err += 2.0 * eps * abs_sum;  // naive summation: each partial sum rounded once
  return sum - err - std::numeric_limits<double>::denorm_min();
}

}  // namespace tour

double certified_order_bound(const Instance& instance, std::span<const int> order,
                             std::span<const Point> directions) {
  std::vector<Point> centers;
  std::vector<double> radii;
  centers.reserve(order.size());
  radii.reserve(order.size());
  for (int id : order) {
    centers.push_back(instance[id].center);
    radii.push_back(instance[id].radius);
  }
  const Point origin = order.empty() ? Point{} : instance[order.front()].center;
  return tour::certified_bound(centers, radii, directions, origin);
}

}  // namespace tspcn
