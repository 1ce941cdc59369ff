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
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    Target& t = targets_[i];
    if (!std::isfinite(t.center.x) || !std::isfinite(t.center.y) || !std::isfinite(t.center.z) ||
        !std::isfinite(t.radius))
      throw InputError(name_ + ": target " + std::to_string(i) + " has a non-finite value");
    if (t.radius < 0.0)
      throw InputError(name_ + ": target " + std::to_string(i) + " has a negative radius");
    if (dimension_ == 2) t.center.z = 0.0;
    if (t.is_depot) {
      if (i != 0) throw InputError(name_ + ": the depot must be target 0");
      if (t.radius != 0.0) throw InputError(name_ + ": the depot must have radius 0");
      has_depot_ = true;
    }
  }
  if (disk_count() == 0) throw InputError(name_ + ": no disks");
  const double inf = std::numeric_limits<double>::infinity();
  Point lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  for (const Target& t : targets_) {
    lo = {std::min(lo.x, t.center.x - t.radius), std::min(lo.y, t.center.y - t.radius),
          std::min(lo.z, t.center.z - (dimension_ == 3 ? t.radius : 0.0))};
    hi = {std::max(hi.x, t.center.x + t.radius), std::max(hi.y, t.center.y + t.radius),
          std::max(hi.z, t.center.z + (dimension_ == 3 ? t.radius : 0.0))};
  }
  diameter_ = distance(lo, hi);
}

}  // namespace tspcn
