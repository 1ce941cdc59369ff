// Local search over the order: the operators applied from a queue of targets (don't-look bits)
// until none improves, with the points held fixed except where an operator re-chooses them.
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <vector>

#include "heuristic/move_operator.hpp"

namespace tspcn::heuristic {

class LocalSearch {
 public:
  LocalSearch(const MoveContext& context, std::size_t target_count);

  /// Starts from the targets in `queue`; returns the number of moves applied. Every target whose
  /// neighbours changed is appended to `touched`.
  long run(TourState& tour, const std::vector<int>& queue, std::vector<int>& touched);

  /// Checked every 1024 targets taken from the queue: when it returns true, run() returns early
  /// (the tour stays valid). For the first descent of very large instances.
  void set_stop_check(std::function<bool()> stop) { stop_ = std::move(stop); }

 private:
  std::vector<std::unique_ptr<MoveOperator>> operators_;
  std::vector<char> queued_;
  std::deque<int> fifo_;
  std::vector<int> moved_;
  std::function<bool()> stop_;
};

}  // namespace tspcn::heuristic
