// The factories of the shapes (their types stay inside src/shapes/). Each validates its data and
// throws InputError (tspcn/instance.hpp) with `where` in the message when it is not a shape.
#pragma once

#include <string>
#include <vector>

#include "tspcn/shape.hpp"

namespace tspcn::shapes {

/// A disk (z = 0) of radius >= 0.
ShapePtr disk(Point center, double radius, const std::string& where = "");
/// A ball of radius >= 0.
ShapePtr ball(Point center, double radius, const std::string& where = "");
/// One point.
ShapePtr point(Point at);
/// {p : |p - apex| <= range, angle(p - apex, axis) <= half_angle}: half_angle in degrees,
/// in (0, 90); axis of any length > 0; range > 0.
ShapePtr cone_cap(Point apex, Point axis, double half_angle_degrees, double range,
                  const std::string& where = "");
/// A convex polygon in the plane (z = 0), vertices in either orientation, at least 3.
ShapePtr polygon(std::vector<Point> vertices, const std::string& where = "");
/// `shape` cut by the working envelope z_min <= z <= z_max (either may be infinite). Throws when
/// the cut leaves no interior.
ShapePtr clip_to_envelope(ShapePtr shape, double z_min, double z_max,
                          const std::string& where = "");

}  // namespace tspcn::shapes
