// The paper's discretisation of a circle: the midpoints of K equal arcs, and the sector around
// each (internal).
#pragma once

#include <vector>

#include "tspcn/target.hpp"

namespace tspcn::seed_models {

/// Arc a of K spans the angles [2 pi a / K, 2 pi (a + 1) / K]; its midpoint is at angle
/// 2 pi (a + 1/2) / K (K = 4: 45, 135, 225, 315 degrees, as in the paper). A target of radius 0
/// (a point, or the depot) has the one candidate point: its center.
std::vector<Point> arc_midpoints(const Target& target, int arcs);

/// The bounding box of the sector (pie slice) of arc `arc`, as offsets from the center:
/// the bounds Umin..Umax, Vmin..Vmax of model T2.
struct SectorBox {
  double x_min, x_max, y_min, y_max;
};
SectorBox sector_box(double radius, int arcs, int arc);

}  // namespace tspcn::seed_models
