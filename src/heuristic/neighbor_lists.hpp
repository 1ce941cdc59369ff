// Candidate lists: for each target, the targets nearest to it by gap (distance between the
// disks' boundaries, 0 when they overlap), ties broken by center distance.
#pragma once

#include <span>
#include <vector>

#include "tspcn/instance.hpp"

namespace tspcn::heuristic {

/// Every target's others, nearest first in the order of the lists below: for searches that build
/// lists over many subsets of one set of targets (the skeleton search, 20 times a compress round),
/// which then cost a scan each instead of a grid search (on the 3D rd400rdmRad, with its large
/// radii, the grid search took a fifth of the run). Holds n^2 entries: for n up to kLimit.
class NeighborRanking {
 public:
  static constexpr std::size_t kLimit = 2000;
  NeighborRanking(const Instance& instance, const std::vector<int>& ids);
  /// The targets of `ids` other than `id`, nearest first (empty for an id not in ids).
  const std::vector<int>& of(int id) const { return ranked_[id]; }

 private:
  std::vector<std::vector<int>> ranked_;
};

class NeighborLists {
 public:
  /// Lists over the targets in `ids` (other targets are ignored), `k` neighbours each.
  NeighborLists(const Instance& instance, const std::vector<int>& ids, int k);
  /// The same lists, read off `ranking` (whose ids must include these).
  NeighborLists(const NeighborRanking& ranking, std::size_t target_count,
                const std::vector<int>& ids, int k);
  /// Neighbours of target `id` (an element of ids), nearest first.
  std::span<const int> of(int id) const {
    return {entries_.data() + static_cast<std::size_t>(id) * stride_,
            static_cast<std::size_t>(count_[id])};
  }

 private:
  /// Room for `k` neighbours of each of `target_count` targets, none yet.
  void reserve(std::size_t target_count, int k);
  void add(int id, int neighbor) {
    entries_[static_cast<std::size_t>(id) * stride_ + count_[id]++] = neighbor;
  }

  // One array for all lists (the skeleton search builds lists 20 times a compress round): the
  // list of target id is entries_[id * stride_ ..], count_[id] long.
  std::vector<int> entries_, count_;
  std::size_t stride_ = 0;
};

}  // namespace tspcn::heuristic
