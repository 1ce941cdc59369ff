// The search's tour: an array order with positions, and the current point of each target. On an
// open route (route.hpp) it is the route's cycle: the break's legs cost nothing, and no move may
// remove the locked edge (locked()) or a pinned node.
#pragma once

#include <vector>

#include "tspcn/geometry.hpp"
#include "tspcn/route.hpp"

namespace tspcn::heuristic {

class TourState {
 public:
  /// `ids` in visiting order; target_count bounds every id. An open route's cycle must hold its
  /// nodes with the locked edge in place.
  TourState(std::size_t target_count, const std::vector<int>& ids, const Route& route = {});

  int size() const { return static_cast<int>(order_.size()); }
  const std::vector<int>& order() const { return order_; }
  int at(int position) const { return order_[position]; }
  int position(int id) const { return pos_[id]; }
  /// Whether the target is on this tour (a tour may hold a subset of the instance's targets).
  bool contains(int id) const { return pos_[id] >= 0; }
  int succ(int id) const { return order_[pos_[id] + 1 == size() ? 0 : pos_[id] + 1]; }
  int pred(int id) const { return order_[pos_[id] == 0 ? size() - 1 : pos_[id] - 1]; }

  Point& point(int id) { return point_[id]; }
  Point point(int id) const { return point_[id]; }
  /// The length of the leg a -> b with the current points (0 for the break's legs).
  double leg(int a, int b) const {
    return route_.closed() || !route_.no_leg(a, b) ? distance(point_[a], point_[b]) : 0.0;
  }
  const Route& route() const { return route_; }
  /// Whether a move may remove the edge a-b (not the route's locked edge).
  bool removable(int a, int b) const { return !route_.locked(a, b); }

  /// Reverses the path from `from` to `to` (following succ); reverses the complementary path
  /// instead when that is shorter (the same cycle).
  void reverse_path(int from, int to);
  /// Moves the path first..last (following succ) between `after` and succ(after), reversed or
  /// not. `after` must not lie on the path. Up to kRebuildLimit targets the array is rebuilt,
  /// starting right after the path's old place (O(n)); above, only the shorter side is rewritten
  /// in place (O(span)). Both give the same cycle. Measured, not yet understood: the search does
  /// worse when the array's start stays put (Mennell 62, 10 s, 3 seeds: mean 0.61 % against
  /// 0.49 %; team3_300 3.2 % against 0 %), so small tours keep the rebuilding layout.
  void move_path(int first, int last, int after, bool reversed);
  /// move_path by rewriting the shorter side in place (any size; for tests and huge tours).
  void move_path_in_place(int first, int last, int after, bool reversed);
  static constexpr int kRebuildLimit = 50000;
  /// Makes `id` the first position (the same cycle; positions change).
  void rotate_to(int id);
  /// Inserts target `id` (not on the tour) right after `after`.
  void insert_after(int id, int after);
  /// Points in visiting order.
  std::vector<Point> points_in_order() const;
  void set_points_in_order(const std::vector<Point>& points);
  double length() const;

 private:
  std::vector<int> order_, pos_, scratch_;
  std::vector<Point> point_;
  Route route_;
};

}  // namespace tspcn::heuristic
