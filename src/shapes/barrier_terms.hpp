// The barrier terms of a shape's constraints (internal): -log g for each Constraint, with its
// gradient and Hessian, its change along a step and the longest step that stays inside. Written
// for D = 2 or 3 coordinates (Eigen), for the fixed-order optimizer and the shapes' own solves.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "tspcn/shape.hpp"

namespace tspcn::shapes {

template <int D>
struct Term {
  using Vec = Eigen::Matrix<double, D, 1>;
  using Mat = Eigen::Matrix<double, D, D>;
  Constraint::Kind kind;
  Vec c, a;
  double r;
};

template <int D>
typename Term<D>::Vec to_vec(Point p) {
  typename Term<D>::Vec v;
  v(0) = p.x;
  v(1) = p.y;
  if constexpr (D == 3) v(2) = p.z;
  return v;
}

template <int D>
Point to_point(const typename Term<D>::Vec& v) {
  return {v(0), v(1), D == 3 ? v(D - 1) : 0.0};
}

template <int D>
Term<D> to_term(const Constraint& k) {
  return {k.kind, to_vec<D>(k.c), to_vec<D>(k.a), k.r};
}

/// g(y) (> 0 strictly inside).
template <int D>
double slack(const Term<D>& t, const typename Term<D>::Vec& y) {
  switch (t.kind) {
    case Constraint::kBall:
      return t.r * t.r - (y - t.c).squaredNorm();
    case Constraint::kHalfSpace:
      return t.r - t.a.dot(y);
    case Constraint::kCone: {
      const auto x = (y - t.c).eval();
      const double s = t.a.dot(x);
      return s > 0.0 ? t.r * s * s - x.squaredNorm() : -x.squaredNorm();
    }
  }
  return -1.0;
}

/// Adds mu times the gradient and Hessian of -log g at y.
template <int D>
void add_barrier(const Term<D>& t, const typename Term<D>::Vec& y, double mu,
                 typename Term<D>::Vec& grad, typename Term<D>::Mat& hess) {
  using Mat = typename Term<D>::Mat;
  switch (t.kind) {
    case Constraint::kBall: {
      const auto x = (y - t.c).eval();
      const double q = t.r * t.r - x.squaredNorm();
      grad += (2.0 * mu / q) * x;
      hess += (2.0 * mu / q) * Mat::Identity() + (4.0 * mu / (q * q)) * (x * x.transpose());
      return;
    }
    case Constraint::kHalfSpace: {
      const double g = t.r - t.a.dot(y);
      grad += (mu / g) * t.a;
      hess += (mu / (g * g)) * (t.a * t.a.transpose());
      return;
    }
    case Constraint::kCone: {
      const auto x = (y - t.c).eval();
      const double s = t.a.dot(x);
      const double g = t.r * s * s - x.squaredNorm();
      const auto dg = (2.0 * t.r * s * t.a - 2.0 * x).eval();
      grad -= (mu / g) * dg;
      hess += (mu / (g * g)) * (dg * dg.transpose()) -
              (mu / g) * (2.0 * t.r * (t.a * t.a.transpose()) - 2.0 * Mat::Identity());
      return;
    }
  }
}

/// g(y + dy) - g(y), from differences (accurate when g is small).
template <int D>
double slack_change(const Term<D>& t, const typename Term<D>::Vec& y,
                    const typename Term<D>::Vec& dy) {
  switch (t.kind) {
    case Constraint::kBall:
      return -dy.dot(2.0 * (y - t.c) + dy);
    case Constraint::kHalfSpace:
      return -t.a.dot(dy);
    case Constraint::kCone: {
      const auto x = (y - t.c).eval();
      const double s = t.a.dot(x), ds = t.a.dot(dy);
      if (s + ds <= 0.0) return -1e300;
      return t.r * ds * (2.0 * s + ds) - dy.dot(2.0 * x + dy);
    }
  }
  return -1e300;
}

/// The largest alpha > 0 with g(y + alpha d) > 0 for all smaller steps (1e300: unbounded).
template <int D>
double longest_step(const Term<D>& t, const typename Term<D>::Vec& y,
                    const typename Term<D>::Vec& d) {
  constexpr double kNone = 1e300;
  if (t.kind == Constraint::kBall) {  // the disk barrier's own stable form
    const double a = d.squaredNorm();
    if (a <= 0.0) return kNone;
    const auto x = (y - t.c).eval();
    const double b = 2.0 * x.dot(d);
    const double cc = x.squaredNorm() - t.r * t.r;  // < 0
    const double disc = std::sqrt(std::max(b * b - 4.0 * a * cc, 0.0));
    return b >= 0.0 ? -2.0 * cc / (b + disc) : (-b + disc) / (2.0 * a);
  }
  if (t.kind == Constraint::kHalfSpace) {
    const double g1 = t.a.dot(d);
    return g1 > 0.0 ? (t.r - t.a.dot(y)) / g1 : kNone;
  }
  // Cone: g(y + alpha d) = g0 + g1 alpha + g2 alpha^2.
  const auto x = (y - t.c).eval();
  const double s = t.a.dot(x), sd = t.a.dot(d);
  const double g0 = t.r * s * s - x.squaredNorm();
  const double g1 = 2.0 * t.r * s * sd - 2.0 * x.dot(d);
  const double g2 = t.r * sd * sd - d.squaredNorm();
  double best = sd < 0.0 ? -s / sd : kNone;  // the other nappe lies beyond s = 0
  if (g2 == 0.0) {
    if (g1 < 0.0) best = std::min(best, -g0 / g1);
    return best;
  }
  const double disc = g1 * g1 - 4.0 * g2 * g0;
  if (disc < 0.0) return best;
  const double q = -0.5 * (g1 + std::copysign(std::sqrt(disc), g1));
  for (double root : {q / g2, q != 0.0 ? g0 / q : kNone})
    if (root > 0.0) best = std::min(best, root);
  return best;
}

/// Whether y lies strictly inside every term.
template <int D>
bool strictly_inside(std::span<const Term<D>> terms, const typename Term<D>::Vec& y) {
  for (const Term<D>& t : terms)
    if (!(slack(t, y) > 0.0)) return false;
  return true;
}

}  // namespace tspcn::shapes
