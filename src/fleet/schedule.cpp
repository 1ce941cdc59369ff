#include "fleet/schedule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tspcn::fleet {
// Service may begin this share (of the limit, at least 1) after a window closes, and a route end
// after the horizon, without being late: rounding (the checker allows 1e-6).
constexpr double kOnTime = 1e-9;

Schedule::Schedule(const Instance& instance, const Timing& timing, const RouteEnds& ends)
    : ends_(&ends),
      active_(timing.active()),
      speed_(timing.speed),
      horizon_(timing.horizon),
      earliest_(timing.earliest),
      latest_(timing.latest),
      service_(timing.service) {
  if (!(speed_ > 0.0) || !std::isfinite(speed_))
    throw std::invalid_argument("the speed must be a finite number > 0");
  if (!(horizon_ >= 0.0)) throw std::invalid_argument("the horizon must be a number >= 0");
  const std::size_t n = earliest_.size();
  if (n != 0 && (n != instance.size() || latest_.size() != n || service_.size() != n))
    throw std::invalid_argument("the windows and service times must be given for every target");
  for (std::size_t i = 0; i < n; ++i)
    if (!(earliest_[i] <= latest_[i]) || std::isnan(earliest_[i]) || !(service_[i] >= 0.0) ||
        !std::isfinite(service_[i]))
      throw std::invalid_argument("target " + std::to_string(i) +
                                  ": a window must have earliest <= latest and a service time "
                                  "must be a finite number >= 0");
}

double Schedule::past(double t, double limit) {
  const double over = t - limit;
  return over > kOnTime * std::max(1.0, std::abs(limit)) ? over : 0.0;
}

double Schedule::latest(int id) const {
  return latest_.empty() ? std::numeric_limits<double>::infinity() : latest_[id];
}

double Schedule::Walk::add(int id, Point p) {
  const std::optional<Point>& from = last_ ? last_ : s_->ends_->head();
  if (from) t_ += distance(*from, p) / s_->speed_;
  last_ = p;
  if (s_->earliest_.empty()) return t_;
  t_ = std::max(t_, s_->earliest_[id]);
  late_ += past(t_, s_->latest_[id]);
  const double begin = t_;
  t_ += s_->service_[id];
  return begin;
}

double Schedule::Walk::end() const {
  const std::optional<Point>& tail = s_->ends_->tail();
  return last_ && tail ? t_ + distance(*last_, *tail) / s_->speed_ : t_;
}

double Schedule::Walk::lateness() const {
  if (!last_) return 0.0;
  return std::isfinite(s_->horizon_) ? late_ + past(end(), s_->horizon_) : late_;
}

double Schedule::lateness(std::span<const int> stops, std::span<const Point> points) const {
  if (!active_) return 0.0;
  Walk walk(*this);
  for (std::size_t k = 0; k < stops.size(); ++k) walk.add(stops[k], points[k]);
  return walk.lateness();
}

std::vector<double> Schedule::begins(std::span<const int> stops,
                                     std::span<const Point> points) const {
  Walk walk(*this);
  std::vector<double> out;
  out.reserve(stops.size() + 1);
  for (std::size_t k = 0; k < stops.size(); ++k) out.push_back(walk.add(stops[k], points[k]));
  out.push_back(walk.end());
  return out;
}

}  // namespace tspcn::fleet
