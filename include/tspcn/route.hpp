// The route model: a closed cycle, or an open path with a fixed or free start and end.
//
// Inside the solver every route is a cycle of instance ids. An open path is the cycle with one
// break, where it has no leg:
//   - a fixed start S and a free end: the cycle holds the free-end node F, with no legs to it,
//     and the edge S-F locked (no move removes it): the path runs S, ..., the node before F;
//   - a free start and a fixed end E: F with E-F locked;
//   - both fixed: no F; the locked edge E-S is the break;
//   - both free: F alone, nothing locked.
// F is a target of the instance (the last, Target::Role::kFree) that no route visits.
#pragma once

#include <span>
#include <vector>

#include "tspcn/geometry.hpp"

namespace tspcn {

class Route {
 public:
  /// A closed cycle (through the depot when there is one).
  Route() = default;
  /// An open path: start and end are the ids of the fixed ends (-1: free), free_node the id of
  /// F (-1 when both ends are fixed).
  static Route path(int start, int end, int free_node);

  bool closed() const { return !open_; }
  int start() const { return start_; }
  int end() const { return end_; }
  /// F's id, or -1.
  int free_node() const { return free_; }

  /// Whether consecutive ids a, b of the cycle have no leg between them (the break).
  bool no_leg(int a, int b) const { return open_ && (a == free_ || b == free_ || locked(a, b)); }
  /// Whether a-b is the locked edge, which no move may remove.
  bool locked(int a, int b) const {
    return lock_a_ >= 0 && ((a == lock_a_ && b == lock_b_) || (a == lock_b_ && b == lock_a_));
  }
  /// Whether the id is one of the route's own nodes (fixed ends, F): never removed by a move.
  bool pinned(int id) const { return open_ && (id == start_ || id == end_ || id == free_); }
  /// Whether `id`, between `pred` and `succ` in the cycle, is one of the route's own nodes or an
  /// end of the path: a corner that a tour's skeleton always keeps.
  bool always_corner(int pred, int id, int succ) const {
    return pinned(id) || no_leg(pred, id) || no_leg(id, succ);
  }

  /// The path (start first when fixed, else in the cycle's direction from the break) of a cycle
  /// holding the route's nodes with the locked edge in place; F left out. A closed route's
  /// cycle is returned as it is.
  std::vector<int> path_of(std::span<const int> cycle) const;
  /// The internal cycle of a path from path_of (F appended; the break closes it).
  std::vector<int> cycle_of(std::span<const int> path) const;
  /// Whether the cycle holds every node of the route with the locked edge in place.
  bool fits(std::span<const int> cycle) const;
  /// Length of the route through points[k] for cycle[k]: the cycle's legs but the break.
  double length(std::span<const int> cycle, std::span<const Point> points) const;
  /// The position in the cycle after which the break lies (its leg from there to the next
  /// position is missing; with F, the break is F's two legs and this is F's position); -1 for a
  /// closed route.
  int break_at(std::span<const int> cycle) const;

 private:
  bool open_ = false;
  int start_ = -1, end_ = -1, free_ = -1;
  int lock_a_ = -1, lock_b_ = -1;
};

}  // namespace tspcn
