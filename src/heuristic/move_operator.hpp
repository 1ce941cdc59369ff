// The interface every local-search operator implements.
#pragma once

#include <vector>

#include "heuristic/neighbor_lists.hpp"
#include "heuristic/tour_state.hpp"
#include "tspcn/instance.hpp"

namespace tspcn::heuristic {

/// What an operator sees: the instance, candidate lists and the smallest gain worth applying.
struct MoveContext {
  const Instance& instance;
  const NeighborLists& neighbors;
  double min_gain;
};

class MoveOperator {
 public:
  virtual ~MoveOperator() = default;
  /// Looks for an improving move involving target `id`, with the points held fixed (an operator
  /// may re-choose the points of the targets it moves). Applies the first one found, appends the
  /// targets whose neighbours changed to `touched`, and returns true; false if none.
  virtual bool improve(TourState& tour, int id, std::vector<int>& touched) = 0;
};

}  // namespace tspcn::heuristic
