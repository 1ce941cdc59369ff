#include "tspcn/target.hpp"

#include "tspcn/shapes.hpp"

namespace tspcn {

Target Target::disk(Point center, double radius) {
  return Target(shapes::disk(center, radius));
}

Target Target::depot(Point at) {
  return Target(shapes::point(at), Role::kDepot);
}

Target Target::start(Point at) {
  return Target(shapes::point(at), Role::kStart);
}

Target Target::end(Point at) {
  return Target(shapes::point(at), Role::kEnd);
}

}  // namespace tspcn
