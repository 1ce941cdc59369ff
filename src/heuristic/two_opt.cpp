#include "heuristic/two_opt.hpp"

namespace tspcn::heuristic {

bool TwoOpt::improve(TourState& tour, int t1, std::vector<int>& touched) {
  if (tour.size() < 4) return false;
  for (const bool forward : {true, false}) {
    const int t2 = forward ? tour.succ(t1) : tour.pred(t1);
    if (!tour.removable(t1, t2)) continue;
    const double d12 = tour.leg(t1, t2);
    for (const int t3 : ctx_.neighbors.of(t1)) {
      if (!tour.contains(t3)) continue;
      const double g1 = d12 - tour.leg(t1, t3);
      if (g1 <= ctx_.min_gain) continue;
      const int t4 = forward ? tour.succ(t3) : tour.pred(t3);
      if (t3 == t2 || t4 == t1 || !tour.removable(t3, t4)) continue;
      const double gain = g1 + tour.leg(t3, t4) - tour.leg(t2, t4);
      if (gain <= ctx_.min_gain) continue;
      if (forward) {
        tour.reverse_path(t2, t3);  // t1 t2 ... t3 t4  ->  t1 t3 ... t2 t4
      } else {
        tour.reverse_path(t1, t4);  // t2 t1 ... t4 t3  ->  t2 t4 ... t1 t3
      }
      touched.insert(touched.end(), {t1, t2, t3, t4});
      return true;
    }
  }
  return false;
}

}  // namespace tspcn::heuristic
