#include "fleet/plan.hpp"

#include <algorithm>
#include <cmath>

namespace tspcn::fleet {
namespace {

bool less_by_more_than(double a, double b, double relative) {
  if (std::isinf(a) || std::isinf(b)) return a < b;
  return a < b - relative * std::max({1.0, std::abs(a), std::abs(b)});
}

}  // namespace

Objective::Objective(const FleetOptions& fleet)
    : max_(fleet.objective == "max"),
      limit_(fleet.max_route_length),
      vehicles_(fleet.vehicles),
      speed_(fleet.timing.speed) {}

Score Objective::score(std::span<const double> lengths, std::span<const double> lateness) const {
  Score s;
  for (double l : lengths) {
    s.total += l;
    s.objective = max_ ? std::max(s.objective, l) : s.objective + l;
    if (l > limit_) s.violation += l - limit_;
  }
  for (double late : lateness) s.violation += speed_ * late;
  return s;
}

Score Objective::score(const Plan& plan) const {
  std::vector<double> lengths, lateness;
  lengths.reserve(plan.routes.size());
  lateness.reserve(plan.routes.size());
  for (const VehicleRoute& r : plan.routes)
    lengths.push_back(r.length), lateness.push_back(r.lateness);
  return score(lengths, lateness);
}

bool Objective::better(const Score& a, const Score& b, double relative) {
  if (less_by_more_than(a.violation, b.violation, relative)) return true;
  if (less_by_more_than(b.violation, a.violation, relative)) return false;
  if (less_by_more_than(a.objective, b.objective, relative)) return true;
  if (less_by_more_than(b.objective, a.objective, relative)) return false;
  return less_by_more_than(a.total, b.total, relative);
}

bool Objective::within(const Score& a, const Score& b, double share) {
  if (a.violation > 0.0 || b.violation > 0.0) return !better(b, a);
  return a.objective <= (1.0 + share) * b.objective;
}

}  // namespace tspcn::fleet
