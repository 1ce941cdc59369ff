#include "tspcn/instance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tspcn {

Instance::Instance(std::vector<Target> targets, int dimension, std::string name)
    : targets_(std::move(targets)),
      dimension_(dimension),
      has_depot_(false),
      name_(std::move(name)) {
  if (dimension_ != 2 && dimension_ != 3) throw InputError(name_ + ": dimension must be 2 or 3");
  const double inf = std::numeric_limits<double>::infinity();
  Point lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    const Target& t = targets_[i];
    const Shape& s = t.shape();
    if (s.dimension() != 0 && s.dimension() != dimension_)
      throw InputError(name_ + ": target " + std::to_string(i) + " is a " + s.type() +
                       ", which a problem of dimension " + std::to_string(dimension_) +
                       " cannot hold");
    const Box b = s.bounds();
    if (dimension_ == 2 && (b.lo.z != 0.0 || b.hi.z != 0.0))
      throw InputError(name_ + ": target " + std::to_string(i) + " leaves the plane z = 0");
    if (t.is_depot) {
      if (i != 0) throw InputError(name_ + ": the depot must be target 0");
      if (s.reach() != 0.0) throw InputError(name_ + ": the depot must be a point");
      has_depot_ = true;
    }
    lo = {std::min(lo.x, b.lo.x), std::min(lo.y, b.lo.y), std::min(lo.z, b.lo.z)};
    hi = {std::max(hi.x, b.hi.x), std::max(hi.y, b.hi.y), std::max(hi.z, b.hi.z)};
  }
  if (disk_count() == 0) throw InputError(name_ + ": no disks");
  diameter_ = distance(lo, hi);
}

}  // namespace tspcn
