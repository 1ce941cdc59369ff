#include "tspcn/instance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tspcn/shapes.hpp"

namespace tspcn {

Instance::Instance(std::vector<Target> targets, int dimension, std::string name, bool open)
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
    using Role = Target::Role;
    const std::string which = t.role == Role::kDepot   ? "the depot"
                              : t.role == Role::kStart ? "the start"
                                                       : "the end";
    switch (t.role) {
      case Role::kStop:
        ++stop_count_;
        break;
      case Role::kFree:
        throw InputError(name_ + ": target " + std::to_string(i) +
                         " is a free-end node, which only the instance makes");
      case Role::kDepot:
      case Role::kStart:
      case Role::kEnd:
        if (t.role == Role::kEnd ? i + 1 != targets_.size() : i != 0)
          throw InputError(name_ + ": " + which + " must be the " +
                           (t.role == Role::kEnd ? "last target" : "target 0"));
        if (s.reach() != 0.0) throw InputError(name_ + ": " + which + " must be a point");
        if (open == (t.role == Role::kDepot))
          throw InputError(name_ + ": " + which +
                           (open ? " on an open route (use a start)" : " on a closed route"));
        has_depot_ = has_depot_ || t.role == Role::kDepot;
        break;
    }
    lo = {std::min(lo.x, b.lo.x), std::min(lo.y, b.lo.y), std::min(lo.z, b.lo.z)};
    hi = {std::max(hi.x, b.hi.x), std::max(hi.y, b.hi.y), std::max(hi.z, b.hi.z)};
  }
  if (disk_count() == 0) throw InputError(name_ + ": no disks");
  diameter_ = distance(lo, hi);
  if (open) {
    const bool has_start = targets_.front().role == Target::Role::kStart;
    const bool has_end = targets_.back().role == Target::Role::kEnd;
    const int start = has_start ? 0 : -1;
    const int end = has_end ? static_cast<int>(targets_.size()) - 1 : -1;
    int free_node = -1;
    if (!has_start || !has_end) {  // F sits at a fixed end, else at the first stop's anchor
      const Point at = has_start ? targets_.front().anchor()
                       : has_end ? targets_.back().anchor()
                                 : targets_.front().anchor();
      free_node = static_cast<int>(targets_.size());
      targets_.emplace_back(shapes::point(at), Target::Role::kFree);
    }
    route_ = Route::path(start, end, free_node);
  }
}

}  // namespace tspcn
