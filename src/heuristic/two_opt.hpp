// 2-opt: replace legs (a, succ a) and (b, succ b) by (a, b) and (succ a, succ b).
#pragma once

#include "heuristic/move_operator.hpp"

namespace tspcn::heuristic {

class TwoOpt final : public MoveOperator {
 public:
  explicit TwoOpt(const MoveContext& context) : ctx_(context) {}
  bool improve(TourState& tour, int id, std::vector<int>& touched) override;

 private:
  MoveContext ctx_;
};

}  // namespace tspcn::heuristic
