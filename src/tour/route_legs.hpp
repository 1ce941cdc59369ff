// Targets and the legs of a route: where a target goes on a leg and whether a leg touches it.
// The one place that knows what the break of an open route means for an insertion: a target put
// next to the free-end node F costs only its distance from the leg's other end (F's legs are not
// there), a target cannot go on the locked edge, and the break's legs touch nothing.
#pragma once

#include <algorithm>
#include <cmath>

#include "tspcn/route.hpp"
#include "tspcn/target.hpp"

namespace tspcn::tour {

/// The cheapest point of `target` for a detour on the leg a -> b (ids a, b of the route's
/// cycle, at points pa, pb) and its extra length: infinite on the locked edge.
Detour detour_on_leg(const Route& route, const Target& target, int a, Point pa, int b, Point pb);

/// detour_on_leg without the locked edge's refusal: for a cycle of the route's two own nodes
/// alone, whose two legs join the locked pair, one of them the break and the other the path's
/// only leg (which of the two does not matter: either insertion keeps the pair adjacent).
Detour detour_on_path_leg(const Route& route, const Target& target, int a, Point pa, int b,
                          Point pb);

/// A lower bound on detour_on_leg(...).cost, cheap to compute (Shape::detour_at_least): a
/// search skips the exact detour where the bound rules the leg out.
double detour_at_least(const Route& route, const Target& target, int a, Point pa, int b, Point pb);

/// detour_on_leg where its lower bound is below `limit`; else an infinite cost (no point solved
/// for): for searches that keep the cheapest leg.
Detour detour_on_leg_below(const Route& route, const Target& target, int a, Point pa, int b,
                           Point pb, double limit);

/// The distance from `target` to the leg a -> b: infinite for the break's legs.
double distance_to_leg(const Route& route, const Target& target, int a, Point pa, int b, Point pb);

/// A lower bound on distance_to_leg(..., pa, ..., pb) for a target inside `bounds` (its shape's
/// bounds()): the distance from that box to the leg's bounding box. A few operations, no virtual
/// call: scans over many legs compute the exact distance only where this bound lets it matter.
inline double distance_to_leg_at_least(const Box& bounds, Point pa, Point pb) {
  auto gap = [](double lo, double hi, double a, double b) {
    return std::max({0.0, lo - std::max(a, b), std::min(a, b) - hi});
  };
  const double dx = gap(bounds.lo.x, bounds.hi.x, pa.x, pb.x);
  const double dy = gap(bounds.lo.y, bounds.hi.y, pa.y, pb.y);
  const double dz = gap(bounds.lo.z, bounds.hi.z, pa.z, pb.z);
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace tspcn::tour
