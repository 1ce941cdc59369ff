// Candidate lists: for each target, the targets nearest to it by gap (distance between the
// disks' boundaries, 0 when they overlap), ties broken by center distance.
#pragma once

#include <vector>

#include "tspcn/instance.hpp"

namespace tspcn::heuristic {

class NeighborLists {
 public:
  /// Lists over the targets in `ids` (other targets are ignored), `k` neighbours each.
  NeighborLists(const Instance& instance, const std::vector<int>& ids, int k);
  /// Neighbours of target `id` (an element of ids), nearest first.
  const std::vector<int>& of(int id) const { return lists_[id]; }

 private:
  std::vector<std::vector<int>> lists_;
};

}  // namespace tspcn::heuristic
