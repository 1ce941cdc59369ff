// Or-opt: move a path of 1 to 3 targets elsewhere, either way round. A single target gets the
// best point of its disk for the new place (0 extra length when the tour already crosses it).
#pragma once

#include "heuristic/move_operator.hpp"

namespace tspcn::heuristic {

class OrOpt final : public MoveOperator {
 public:
  explicit OrOpt(const MoveContext& context) : ctx_(context) {}
  bool improve(TourState& tour, int id, std::vector<int>& touched) override;

 private:
  bool try_path(TourState& tour, int first, int last, int length, std::vector<int>& touched);
  MoveContext ctx_;
};

}  // namespace tspcn::heuristic
