// Sequential 3-opt by segment insertion: a path of any length is taken out and put back elsewhere,
// found from candidate lists as Lin-Kernighan does (each added leg to a near neighbour, each
// partial gain positive). Or-opt moves paths of at most three targets; this one moves any.
#pragma once

#include <vector>

#include "heuristic/move_operator.hpp"

namespace tspcn::heuristic {

class ThreeOpt final : public MoveOperator {
 public:
  explicit ThreeOpt(const MoveContext& context) : ctx_(context) {}
  /// Removes the leg (id, t2) with t2 either neighbour of id, adds (t2, t5) with t5 near t2,
  /// removes a leg (t5, t6), adds (t6, t3) with t3 near t6 on the path that starts at t2, and
  /// closes with (id, t4), t4 next after t3: the path t2..t3 now lies between t5 and t6.
  bool improve(TourState& tour, int id, std::vector<int>& touched) override;

 private:
  MoveContext ctx_;
};

}  // namespace tspcn::heuristic
