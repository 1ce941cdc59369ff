#include "heuristic/three_opt.hpp"

#include <algorithm>

namespace tspcn::heuristic {

bool ThreeOpt::improve(TourState& tour, int t1, std::vector<int>& touched) {
  const int n = tour.size();
  if (n < 6) return false;
  for (const bool forward : {true, false}) {
    // Along the path's direction: next() walks from t2 towards t3, away from t1.
    auto next = [&](int x) { return forward ? tour.succ(x) : tour.pred(x); };
    auto offset = [&](int from, int x) {
      const int d = tour.position(x) - tour.position(from);
      return ((forward ? d : -d) % n + n) % n;
    };
    const int t2 = next(t1);
    if (!tour.removable(t1, t2)) continue;
    const double d12 = tour.leg(t1, t2);
    for (const int t5 : ctx_.neighbors.of(t2)) {
      if (t5 == t1 || !tour.contains(t5)) continue;
      const double g1 = d12 - tour.leg(t2, t5);
      if (g1 <= ctx_.min_gain) continue;
      const int off5 = offset(t2, t5);
      for (const bool after5 : {true, false}) {
        const int t6 = after5 ? tour.succ(t5) : tour.pred(t5);
        if (t6 == t2 || !tour.removable(t5, t6)) continue;
        const int off6 = offset(t2, t6);
        // The path t2..t3 must end before both t5 and t6, and t4 = next(t3) must not be t1.
        const int room = std::min(off5, off6);
        const double g2 = g1 + tour.leg(t5, t6);
        for (const int t3 : ctx_.neighbors.of(t6)) {
          if (!tour.contains(t3)) continue;
          const int off3 = offset(t2, t3);
          if (off3 >= room || off3 >= n - 3) continue;
          const double g3 = g2 - tour.leg(t6, t3);
          if (g3 <= ctx_.min_gain) continue;
          const int t4 = next(t3);
          if (t4 == t1 || !tour.removable(t3, t4)) continue;
          const double gain = g3 + tour.leg(t3, t4) - tour.leg(t1, t4);
          if (gain <= ctx_.min_gain) continue;
          // The path in succ order, and the leg (a, succ a) it goes into.
          const int first = forward ? t2 : t3, last = forward ? t3 : t2;
          const int a = after5 ? t5 : t6;
          // a becomes adjacent to t2 (a == t5) or to t3 (a == t6): reversed unless that end is
          // the path's first in succ order.
          const bool reversed = (a == t5) ? first != t2 : first != t3;
          tour.move_path(first, last, a, reversed);
          touched.insert(touched.end(), {t1, t2, t3, t4, t5, t6});
          return true;
        }
      }
    }
  }
  return false;
}

}  // namespace tspcn::heuristic
