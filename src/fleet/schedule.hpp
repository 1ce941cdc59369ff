// When a route serves its stops: the problem's timing (Timing, solve_types.hpp) applied to a
// route's stops and points, and by how much the route misses its windows and the horizon. The
// fleet search counts that lateness in a plan's violation (plan.hpp), so that it can pass through
// late plans and returns a late one only when it finds nothing else.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "fleet/route_ends.hpp"
#include "tspcn/solve_types.hpp"

namespace tspcn::fleet {

class Schedule {
 public:
  Schedule(const Instance& instance, const Timing& timing, const RouteEnds& ends);

  /// Whether there are windows, service times or a horizon (otherwise every lateness is 0).
  bool active() const { return active_; }
  double speed() const { return speed_; }
  double horizon() const { return horizon_; }
  double earliest(int id) const { return earliest_.empty() ? 0.0 : earliest_[id]; }
  double latest(int id) const;
  double service(int id) const { return service_.empty() ? 0.0 : service_[id]; }

  /// A route scheduled stop by stop, from its head (the split grows pieces this way).
  class Walk {
   public:
    explicit Walk(const Schedule& schedule) : s_(&schedule) {}
    /// Drives on to the next stop, `id` at p: returns when its service begins.
    double add(int id, Point p);
    /// When the route would end after the stops added so far (at its tail, if fixed).
    double end() const;
    /// How late the route would be (windows and horizon) if it ended now: 0 for no stops.
    double lateness() const;

   private:
    const Schedule* s_;
    double t_ = 0.0, late_ = 0.0;
    std::optional<Point> last_;
  };

  /// How far time t is past `limit` (a window's latest, the horizon): 0 up to 1e-9 of the limit
  /// (at least 1e-9), which is rounding.
  static double past(double t, double limit);

  /// Time by which the route through these stops and points is late: the sum over its stops of
  /// how far service begins after the window's latest, plus how far the route ends after the
  /// horizon (0 for no stops; each measured by past()).
  double lateness(std::span<const int> stops, std::span<const Point> points) const;
  /// The time each stop's service begins (as early as possible), then the time the route ends.
  std::vector<double> begins(std::span<const int> stops, std::span<const Point> points) const;

 private:
  const RouteEnds* ends_;
  bool active_;
  double speed_, horizon_;
  std::vector<double> earliest_, latest_, service_;
};

}  // namespace tspcn::fleet
