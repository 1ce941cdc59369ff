#include "shapes/registry.hpp"

namespace tspcn::shapes {

const std::vector<ShapeType>& shape_types() {
  static const std::vector<ShapeType> types = {
      {"point", 0, {"at"}, point_from_json},
      {"disk", 2, {"center", "radius"}, disk_from_json},
      {"ball", 3, {"center", "radius"}, ball_from_json},
      {"cone", 3, {"apex", "axis", "half_angle", "range"}, cone_cap_from_json},
      {"polygon", 2, {"vertices"}, polygon_from_json},
  };
  return types;
}

}  // namespace tspcn::shapes
