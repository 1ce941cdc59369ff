// What every route of a fleet shares: where it begins and ends (the instance's route model,
// route.hpp), and how a route's stops become the cycle the fixed-order optimizer solves.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "tspcn/instance.hpp"

namespace tspcn::fleet {

class RouteEnds {
 public:
  explicit RouteEnds(const Instance& instance);

  /// Where each route begins (the depot or fixed start), if fixed.
  const std::optional<Point>& head() const { return head_; }
  /// Where each route ends (the depot or fixed end), if fixed.
  const std::optional<Point>& tail() const { return tail_; }
  /// Whether each route closes on itself (closed routes without a depot: cycles through their
  /// own stops alone).
  bool cyclic() const { return cyclic_; }
  /// Length of a route through these stop points (the legs from the head and to the tail
  /// included; a cyclic route's leg from its last stop back to its first): 0 for no stops.
  double length(std::span<const Point> points) const;
  /// The instance's cycle (route.hpp) of a route visiting `stops` in this order: the route's own
  /// nodes added (depot, start, end, free-end node).
  std::vector<int> cycle(std::span<const int> stops) const;
  /// Ids of the route's own nodes (depot or start, end, free-end node) in the instance.
  const std::vector<int>& own_nodes() const { return own_; }

 private:
  const Instance* instance_;
  std::optional<Point> head_, tail_;
  bool cyclic_ = false;
  std::vector<int> own_;
};

}  // namespace tspcn::fleet
