// A fleet's plan: which targets each vehicle visits, in which order, at which points; and how
// plans compare under the objective and the route-length limit.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "tspcn/geometry.hpp"
#include "tspcn/solve_types.hpp"

namespace tspcn::fleet {

/// One vehicle's route: its stops (instance ids, the route's own nodes left out) in visiting
/// order, a point in each, the route's length through them (from the head, to the tail), and
/// how late it is (schedule.hpp: time beyond the windows and the horizon).
struct VehicleRoute {
  std::vector<int> stops;
  std::vector<Point> points;
  double length = 0.0;
  double lateness = 0.0;
};

struct Plan {
  std::vector<VehicleRoute> routes;  // one per vehicle, empty ones included
};

/// How good a plan is: the violation first (sum over the routes of the length beyond the route
/// limit and of the lateness times the speed: a length), then the objective, then the total
/// length (ties of "max").
struct Score {
  double violation = 0.0;
  double objective = 0.0;
  double total = 0.0;
};

class Objective {
 public:
  explicit Objective(const FleetOptions& fleet);
  bool is_max() const { return max_; }
  double limit() const { return limit_; }
  int vehicles() const { return vehicles_; }

  /// One route's violation: its length beyond the limit, its lateness times the speed.
  double violation(double length, double lateness) const {
    return (length > limit_ ? length - limit_ : 0.0) + speed_ * lateness;
  }
  /// The score of routes of these lengths and lateness (empty: none late).
  Score score(std::span<const double> lengths, std::span<const double> lateness = {}) const;
  Score score(const Plan& plan) const;
  /// Whether a is better than b by more than `relative` (of the larger value, at least 1): by
  /// default rounding; the moves ask for more than the fixed-order optimizer's accuracy.
  static bool better(const Score& a, const Score& b, double relative = 1e-12);
  /// a within `share` of b (for accepting a worse plan): same violation class and objective at
  /// most (1 + share) b's.
  static bool within(const Score& a, const Score& b, double share);

 private:
  bool max_;
  double limit_;
  int vehicles_;
  double speed_;
};

}  // namespace tspcn::fleet
