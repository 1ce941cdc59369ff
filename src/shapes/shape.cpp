// The shape interface's general methods: what a shape without a closed form gets.
#include "tspcn/shape.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <vector>

#include "geometry/point_between.hpp"
#include "shapes/barrier_terms.hpp"

namespace tspcn {
namespace {

// Golden-section search for the minimum of a convex function on [lo, hi]; returns the argument.
template <class F>
double golden_minimum(F&& f, double lo, double hi, int iterations) {
  constexpr double kRatio = 0.6180339887498949;
  double x1 = hi - kRatio * (hi - lo), x2 = lo + kRatio * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < iterations && hi - lo > 0.0; ++i) {
    if (f1 <= f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = hi - kRatio * (hi - lo), f1 = f(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = lo + kRatio * (hi - lo), f2 = f(x2);
    }
  }
  return f1 <= f2 ? x1 : x2;
}

// The parameter t in [0, 1] of the point of segment ab nearest to the shape.
double nearest_parameter(const Shape& s, Point a, Point b) {
  if (s.distance_to(a) == 0.0) return 0.0;
  return golden_minimum([&](double t) { return s.distance_to(a + t * (b - a)); }, 0.0, 1.0, 90);
}

}  // namespace

// Out of line: the key function, so that the vtable and type information exist once.
Shape::~Shape() = default;

namespace {

std::atomic<std::uint64_t> next_serial{1};

// The last detours each thread solved by the barrier, direct-mapped by shape and end points: the
// searches ask for the same leg again and again (over half of the calls on the cone-cap cells),
// and the answer is a function of those alone.
struct Memo {
  std::uint64_t serial = 0;  // 0: empty
  Point a, b;
  Detour detour;
};
constexpr std::size_t kMemoSize = 4096;  // a power of 2

std::uint64_t bits(double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

bool same_bits(Point p, Point q) {
  return bits(p.x) == bits(q.x) && bits(p.y) == bits(q.y) && bits(p.z) == bits(q.z);
}

std::size_t memo_slot(std::uint64_t serial, Point a, Point b) {
  std::uint64_t h = serial * 0x9E3779B97F4A7C15ull;
  for (double v : {a.x, a.y, a.z, b.x, b.y, b.z}) h = (h ^ bits(v)) * 0xBF58476D1CE4E5B9ull;
  return static_cast<std::size_t>(h ^ (h >> 31)) & (kMemoSize - 1);
}

}  // namespace

Shape::Shape() : serial_(next_serial.fetch_add(1, std::memory_order_relaxed)) {}
Shape::Shape(const Shape&) : Shape() {}

Point Shape::closest_on_segment_to(Point a, Point b) const {
  return a + nearest_parameter(*this, a, b) * (b - a);
}

double Shape::detour_at_least(Point a, Point b) const {
  return geometry::detour_past_ball(a, b, anchor(), reach());
}

double Shape::distance_to_segment(Point a, Point b) const {
  return distance_to(closest_on_segment_to(a, b));
}

Detour Shape::best_point_between(Point a, Point b) const {
  thread_local std::vector<Memo> memo(kMemoSize);
  Memo& m = memo[memo_slot(serial_, a, b)];
  if (m.serial == serial_ && same_bits(m.a, a) && same_bits(m.b, b)) return m.detour;
  const Detour d = barrier_point_between(a, b);
  m = {serial_, a, b, d};
  return d;
}

// min |a - p| + |p - b| + mu * barrier(p) by damped Newton steps, mu falling to ~1e-12 of the
// detour's scale; the convex problem has one minimiser, on the boundary when ab misses the shape.
Detour Shape::barrier_point_between(Point a, Point b) const {
  const Point on_segment = closest_on_segment_to(a, b);
  if (distance_to(on_segment) == 0.0) return {on_segment, 0.0};
  using T = shapes::Term<3>;
  using Vec = T::Vec;
  using Mat = T::Mat;
  std::vector<Constraint> raw;
  constraints(raw);
  std::vector<T> terms;
  for (const Constraint& k : raw) terms.push_back(shapes::to_term<3>(k));
  const Point origin = anchor();
  const Vec va = shapes::to_vec<3>(a - origin), vb = shapes::to_vec<3>(b - origin);
  auto objective = [&](const Vec& y, double mu) {
    double f = (y - va).norm() + (y - vb).norm();
    for (const T& t : terms) f -= mu * std::log(shapes::slack(t, y));
    return f;
  };
  Vec y = Vec::Zero();
  const double scale = va.norm() + vb.norm() + reach() + 1e-300;
  double mu = 0.1 * scale;
  const double mu_final = 1e-13 * scale / (1.0 + static_cast<double>(terms.size()));
  for (int step = 0; step < 400 && !terms.empty(); ++step) {
    Vec grad = Vec::Zero();
    Mat hess = Mat::Zero();
    for (const Vec& e : {va, vb}) {
      const Vec d = y - e;
      const double n = std::max(d.norm(), 1e-300);
      grad += d / n;
      hess += (Mat::Identity() - (d * d.transpose()) / (n * n)) / n;
    }
    for (const T& t : terms) shapes::add_barrier<3>(t, y, mu, grad, hess);
    hess += 1e-14 * hess.trace() * Mat::Identity();
    const Vec dir = -hess.ldlt().solve(grad);
    const double decrement = -grad.dot(dir);
    double alpha = 1.0;
    for (const T& t : terms) alpha = std::min(alpha, 0.9 * shapes::longest_step<3>(t, y, dir));
    const double f0 = objective(y, mu);
    for (int trial = 0; trial < 50; ++trial, alpha *= 0.5)
      if (objective(y + alpha * dir, mu) <= f0 - 0.1 * alpha * decrement) break;
    y += alpha * dir;
    if (decrement < 1e-3 * mu) {
      if (mu <= mu_final) break;
      mu = std::max(0.2 * mu, mu_final);
    }
  }
  const Point p = project(origin + shapes::to_point<3>(y));
  return {p, std::max(distance(a, p) + distance(p, b) - distance(a, b), 0.0)};
}

bool Shape::contains_shape(const Shape& other) const {
  const double margin = 1e-12 * (1.0 + size());
  if (other.reach() == 0.0) return depth(other.anchor()) >= margin;
  const std::vector<Point> corners = other.vertices();
  if (corners.empty()) return false;
  for (Point v : corners)
    if (depth(v) < margin) return false;
  return true;
}

}  // namespace tspcn
