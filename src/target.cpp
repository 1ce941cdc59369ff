#include "tspcn/target.hpp"

#include "tspcn/shapes.hpp"

namespace tspcn {

Target Target::disk(Point center, double radius) {
  return Target(shapes::disk(center, radius));
}

Target Target::depot(Point at) {
  return Target(shapes::point(at), true);
}

}  // namespace tspcn
