#include "heuristic/or_opt.hpp"

#include "tour/route_legs.hpp"

namespace tspcn::heuristic {

bool OrOpt::improve(TourState& tour, int id, std::vector<int>& touched) {
  if (tour.size() < 4) return false;
  constexpr int kMaxLength = 3;
  for (int len = 1; len <= kMaxLength && len + 2 <= tour.size(); ++len) {
    // Paths that start at id and paths that end at id.
    int last = id;
    for (int s = 1; s < len; ++s) last = tour.succ(last);
    if (try_path(tour, id, last, len, touched)) return true;
    if (len > 1) {
      int first = id;
      for (int s = 1; s < len; ++s) first = tour.pred(first);
      if (try_path(tour, first, id, len, touched)) return true;
    }
  }
  return false;
}

bool OrOpt::try_path(TourState& tour, int first, int last, int length, std::vector<int>& touched) {
  const int p = tour.pred(first), q = tour.succ(last);
  if (!tour.removable(p, first) || !tour.removable(last, q)) return false;
  const double removal = tour.leg(p, first) + tour.leg(last, q) - tour.leg(p, q);
  if (removal <= ctx_.min_gain) return false;
  auto on_path = [&](int t) {
    const int n = tour.size();
    const int offset = (tour.position(t) - tour.position(first) + n) % n;
    return offset < length;
  };
  for (const int end : {first, last}) {
    for (const int c : ctx_.neighbors.of(end)) {
      if (!tour.contains(c) || on_path(c)) continue;
      for (const bool after_c : {true, false}) {
        const int x = after_c ? c : tour.pred(c);
        const int y = after_c ? tour.succ(c) : c;
        if (on_path(x) || on_path(y) || (x == p && y == q) || x == last || y == first ||
            !tour.removable(x, y))
          continue;
        const double base = tour.leg(x, y);
        const double forward = tour.leg(x, first) + tour.leg(last, y) - base;
        const double backward = tour.leg(x, last) + tour.leg(first, y) - base;
        double insertion = std::min(forward, backward);
        bool reversed = backward < forward;
        Point new_point{};
        bool repoint = false;
        // A single target may move to its best point on the new leg (not solved for where the
        // detour's lower bound already leaves no gain: the move could not pay).
        if (length == 1) {
          const auto detour =
              tour::detour_on_leg_below(tour.route(), ctx_.instance[first], x, tour.point(x), y,
                                        tour.point(y), removal - ctx_.min_gain);
          if (detour.cost < insertion) insertion = detour.cost, repoint = true;
          new_point = detour.point;
          reversed = false;
        }
        if (removal - insertion <= ctx_.min_gain) continue;
        tour.move_path(first, last, x, reversed);
        if (repoint) tour.point(first) = new_point;
        touched.insert(touched.end(), {p, q, first, last, x, y});
        return true;
      }
    }
  }
  return false;
}

}  // namespace tspcn::heuristic
