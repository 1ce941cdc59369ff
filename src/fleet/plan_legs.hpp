// Estimates on a plan with its points held: what taking a stop out saves, what putting a target
// on a leg costs, the length of a route's beginning and end. The inter-route moves and the
// regrouping perturbation price their changes with these (the fixed-order optimizer then only
// shortens the routes they change).
#pragma once

#include <optional>

#include "fleet/plan.hpp"
#include "fleet/route_ends.hpp"
#include "fleet/schedule.hpp"
#include "tspcn/instance.hpp"

namespace tspcn::fleet {

class PlanLegs {
 public:
  PlanLegs(const Instance& instance, const RouteEnds& ends, const Schedule& schedule)
      : instance_(&instance), ends_(&ends), schedule_(&schedule) {}

  const Instance& instance() const { return *instance_; }
  const RouteEnds& ends() const { return *ends_; }
  /// The routes' timing: a changed route's lateness (0 without windows and horizon).
  const Schedule& schedule() const { return *schedule_; }
  /// Where the route comes from before its first stop: the head, or on a cyclic route its last
  /// stop (none for a free start or an empty route).
  std::optional<Point> head_of(const VehicleRoute& r) const {
    if (!ends_->cyclic() || r.points.empty()) return ends_->head();
    return r.points.back();
  }
  /// Where the route goes after its last stop: the tail, or on a cyclic route its first stop.
  std::optional<Point> tail_of(const VehicleRoute& r) const {
    if (!ends_->cyclic() || r.points.empty()) return ends_->tail();
    return r.points.front();
  }
  /// The point before position k of the route (head_of for k = 0), if any: a cyclic route's
  /// only stop has no other point beside it.
  std::optional<Point> before(const VehicleRoute& r, int k) const {
    if (k > 0) return r.points[k - 1];
    return ends_->cyclic() && r.points.size() < 2 ? std::nullopt : head_of(r);
  }
  /// The point after position k (tail_of after the last), if any (the same for a cyclic route's
  /// only stop: none).
  std::optional<Point> after(const VehicleRoute& r, int k) const {
    if (k + 1 < static_cast<int>(r.points.size())) return r.points[k + 1];
    return ends_->cyclic() && r.points.size() < 2 ? std::nullopt : tail_of(r);
  }
  /// What the route saves without its stop at position k (the rest held; all of it for its
  /// only stop: a route without stops is not driven, even between a fixed start and end).
  double removal_saving(const VehicleRoute& r, int k) const;
  /// The cheapest way through `id`'s target from a to b (either may be missing: a free end):
  /// its point and the length of the two legs.
  Detour through(int id, const std::optional<Point>& a, const std::optional<Point>& b) const;
  /// Putting `id` on the route before position j (0..size: size = after the last stop): its
  /// point and the extra length (on an empty route, the whole route's).
  Detour insertion(const VehicleRoute& r, int id, int j) const;
  /// Length from the head through points[0..i] (0 for i = -1 without a head). Not for cyclic
  /// routes (their length closes on their first stop).
  double prefix(const VehicleRoute& r, int i, const std::vector<double>& along) const;
  /// Length from points[i] through the last point to the tail (0 for i = size without a tail).
  double suffix(const VehicleRoute& r, int i, const std::vector<double>& along) const;
  /// The leg from x (or the head) to y (or the tail); missing ends cost nothing.
  double join(const std::optional<Point>& x, const std::optional<Point>& y) const;

 private:
  const Instance* instance_;
  const RouteEnds* ends_;
  const Schedule* schedule_;
};

/// along[i]: the length of the route's path from points[0] to points[i].
std::vector<double> path_along(const VehicleRoute& r);

}  // namespace tspcn::fleet
