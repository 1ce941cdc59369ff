#include "heuristic/segment_swap.hpp"

#include <algorithm>

namespace tspcn::heuristic {

void SegmentSwap::apply(TourState& tour, std::mt19937_64& rng, std::vector<int>& touched) {
  const int n = tour.size();
  const int longest = std::max(1, std::min(max_segment_, (n - 2) / 2));
  std::uniform_int_distribution<int> position(0, n - 1), length(1, longest);
  int p0, l1, l2;
  for (int draw = 0;; ++draw) {
    p0 = position(rng);
    l1 = length(rng), l2 = length(rng);
    if (tour.removable(tour.at(p0), tour.at((p0 + 1) % n)) &&
        tour.removable(tour.at((p0 + l1) % n), tour.at((p0 + l1 + 1) % n)) &&
        tour.removable(tour.at((p0 + l1 + l2) % n), tour.at((p0 + l1 + l2 + 1) % n)))
      break;
    if (draw == 8) return;
  }
  const int first = tour.at((p0 + 1) % n), last = tour.at((p0 + l1) % n);
  const int after = tour.at((p0 + l1 + l2) % n);
  const int before = tour.at(p0), next = tour.at((p0 + l1 + l2 + 1) % n);
  const bool reversed = (rng() & 3) == 0;
  tour.move_path(first, last, after, reversed);
  touched.insert(touched.end(), {before, first, last, after, next, tour.succ(after)});
}

}  // namespace tspcn::heuristic
