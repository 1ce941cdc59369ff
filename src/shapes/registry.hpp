// The shape types the problem JSON names, and how each is read (internal). Adding a shape: its
// file in src/shapes/ (a Shape subclass and a *_from_json function) and one row in registry.cpp.
#pragma once

#include <string>
#include <vector>

#include "tspcn/shape.hpp"

namespace tspcn::shapes {

/// A target's keys in a problem file, read with errors that name the file and the target.
class ShapeJson {
 public:
  virtual ~ShapeJson() = default;
  virtual double number(const std::string& key) const = 0;
  /// A coordinate array of exactly `dimension` numbers (z = 0 for 2).
  virtual Point point(const std::string& key, int dimension) const = 0;
  virtual std::vector<Point> points(const std::string& key, int dimension) const = 0;
  /// "FILE: target K: ", the prefix of every message about this target.
  virtual std::string where() const = 0;
};

struct ShapeType {
  std::string name;
  int dimension;                  ///< the problem dimension it belongs to (0: either)
  std::vector<std::string> keys;  ///< the keys it reads (any other key is an error)
  ShapePtr (*read)(const ShapeJson&);
};

const std::vector<ShapeType>& shape_types();

ShapePtr disk_from_json(const ShapeJson& j);
ShapePtr ball_from_json(const ShapeJson& j);
ShapePtr point_from_json(const ShapeJson& j);
ShapePtr cone_cap_from_json(const ShapeJson& j);
ShapePtr polygon_from_json(const ShapeJson& j);

}  // namespace tspcn::shapes
