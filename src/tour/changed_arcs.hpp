// The arcs of a tour to re-optimise after a change: the changed positions grouped into clusters,
// each widened by a margin on both sides, overlapping arcs merged. Solving each arc as a window
// (the points beyond it fixed) costs time in proportion to the arcs' total length, where a single
// window spanning every change (or a full solve) costs in proportion to the whole tour when the
// changes lie far apart, as a perturbation's do.
#pragma once

#include <functional>
#include <span>
#include <vector>

namespace tspcn::tour {

/// Positions first, first + 1, ..., first + count - 1 of a cyclic tour (taken modulo its size).
struct Arc {
  int first = 0;
  int count = 0;
};

/// The arcs covering the sorted, distinct `positions` (each in [0, m)), every cluster widened by
/// margin(first, -1) positions before it and margin(last, +1) after it (first and last: the
/// cluster's end positions). Positions within `join` of each other share a cluster; arcs that
/// meet or overlap once widened are merged. Returns one arc of m positions when they cover the
/// tour; empty when `positions` is.
std::vector<Arc> changed_arcs(std::span<const int> positions, int m, int join,
                              const std::function<int(int position, int direction)>& margin);

/// The number of positions the arcs hold.
int total_count(std::span<const Arc> arcs);

}  // namespace tspcn::tour
