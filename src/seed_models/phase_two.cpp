#include "seed_models/phase_two.hpp"

#include <cmath>
#include <numbers>

#include "seed_models/arc_points.hpp"
#include "seed_models/circle.hpp"
#include "tour/barrier_path.hpp"
#include "tour/path_following.hpp"
#include "tspcn/tour.hpp"

namespace tspcn::seed_models {
namespace {

// Barrier terms per free position: 3 (disk and legs, as in the fixed-order optimizer) + 4 (box).
constexpr double kBarrierTermsPerPoint = 8.0;
constexpr double kRelativeGap = 1e-9;

}  // namespace

PhaseTwoResult optimize_in_sectors(const Instance& instance, std::span<const int> order,
                                   std::span<const int> arc, int arcs,
                                   std::span<const Point> t1_points) {
  using Vec = tour::BarrierPath<2>::Vec;
  const int m = static_cast<int>(order.size());
  PhaseTwoResult best{{t1_points.begin(), t1_points.end()}, closed_length(t1_points), 0};
  if (m < 2) return best;
  const Point origin = circle(instance[order[0]]).center;
  auto solve_with = [&](const tour::Schedule& schedule) {
    tour::BarrierPath<2> path;
    path.resize(m);
    for (int k = 0; k < m; ++k) {
      const Circle t = circle(instance[order[k]]);
      const Point c = t.center - origin;
      if (t.radius <= 0.0) {
        path.set_position(k, Vec(c.x, c.y), false, std::vector<tour::BarrierPath<2>::Term>{});
        continue;
      }
      // The disk and the sector's box (four half-planes).
      const SectorBox box = sector_box(t.radius, arcs, arc[k]);
      const std::vector<tour::BarrierPath<2>::Term> terms = {
          {Constraint::kBall, Vec::Zero(), Vec::Zero(), t.radius},
          {Constraint::kHalfSpace, Vec::Zero(), Vec(1, 0), box.x_max},
          {Constraint::kHalfSpace, Vec::Zero(), Vec(-1, 0), -box.x_min},
          {Constraint::kHalfSpace, Vec::Zero(), Vec(0, 1), box.y_max},
          {Constraint::kHalfSpace, Vec::Zero(), Vec(0, -1), -box.y_min}};
      path.set_position(k, Vec(c.x, c.y), true, terms);
      // Start inside the slice: half way out along the arc's middle direction.
      const double angle = 2.0 * std::numbers::pi * (arc[k] + 0.5) / arcs;
      path.y[k] = 0.5 * t.radius * Vec(std::cos(angle), std::sin(angle));
    }
    path.evaluate_legs(0.0);
    const double scale = std::max(path.length, 1e-6 * instance.diameter());
    const double mu_final = kRelativeGap * scale / (kBarrierTermsPerPoint * m);
    const int steps = tour::follow_path<2>(path, scale / m, mu_final, 400, schedule, {});
    std::vector<Point> points(m);
    for (int k = 0; k < m; ++k)
      points[k] = circle(instance[order[k]]).center + Point{path.y[k](0), path.y[k](1), 0.0};
    const double length = closed_length(points);
    best.newton_steps += steps;
    if (std::isfinite(length) && length < best.length) {
      best.points = std::move(points);
      best.length = length;
    }
  };
  solve_with(tour::kFast);
  if (best.length >= closed_length(t1_points)) solve_with(tour::kSafe);
  return best;
}

}  // namespace tspcn::seed_models
