// A perturbation: two adjacent random segments swapped (a double bridge kept local), sometimes
// one reversed.
#pragma once

#include "heuristic/perturbation.hpp"

namespace tspcn::heuristic {

class SegmentSwap final : public Perturbation {
 public:
  /// Segments of 1 .. max_segment targets (at most (n - 2) / 2).
  explicit SegmentSwap(int max_segment) : max_segment_(max_segment) {}
  /// On an open route a draw that would remove the locked edge is drawn again (up to 8 times,
  /// then the tour is left as it is).
  void apply(TourState& tour, std::mt19937_64& rng, std::vector<int>& touched) override;

 private:
  int max_segment_;
};

}  // namespace tspcn::heuristic
