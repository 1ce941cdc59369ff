// The paper's models are written for circles: a target's center and radius (internal).
#pragma once

#include "tspcn/instance.hpp"

namespace tspcn::seed_models {

struct Circle {
  Point center;
  double radius = 0.0;
};

/// The target as a circle (a point: radius 0). Throws InputError for any other shape: the
/// paper's methods (solve.cpp refuses such instances before they start) model circles only.
inline Circle circle(const Target& t) {
  Circle c;
  if (t.shape().as_circle(c.center, c.radius)) return c;
  if (t.reach() == 0.0) return {t.anchor(), 0.0};
  throw InputError("the paper's methods model circles only, not a " + t.shape().type());
}

/// Whether every target is a circle or a point.
inline bool all_circles(const Instance& instance) {
  Circle c;
  for (const Target& t : instance.targets())
    if (!t.shape().as_circle(c.center, c.radius) && t.reach() != 0.0) return false;
  return true;
}

}  // namespace tspcn::seed_models
