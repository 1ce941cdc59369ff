// The cut families of T1's branch and cut (internal; t1_branch_cut.hpp has the model): the
// graph of the candidate points, and for an LP solution (values per column: y_p, then x_e) the
// rows of each family that it violates.
#pragma once

#include <vector>

#include "milp/cbc_branch_and_cut.hpp"
#include "tspcn/geometry.hpp"

namespace tspcn::seed_models {

/// The undirected model's graph: columns y_p (p = 0..points-1), then x_e.
struct T1Graph {
  int targets = 0, points = 0;
  std::vector<int> target_of;        ///< per point
  std::vector<int> first_point;      ///< per target, and one past the last
  std::vector<int> end_a, end_b;     ///< per edge: its points, end_a's target < end_b's
  std::vector<std::vector<int>> to;  ///< [point * targets + target]: the edges from point to target

  int edges() const { return static_cast<int>(end_a.size()); }
  int x(int e) const { return points + e; }
};

/// `candidates[target]`: the points of each target.
T1Graph t1_graph_of(const std::vector<std::vector<Point>>& candidates);

/// Subtour cuts on targets, x(delta(S)) >= 2 for a set S of targets: each connected component
/// of the support when there are several, else every light cut of the target graph (below 2).
std::vector<milp::LazyRow> target_subtour_cuts(const T1Graph& g, const std::vector<double>& v);

/// The links x(p : j) <= y_p (the edges between point p and target j) that `v` violates.
std::vector<milp::LazyRow> violated_links(const T1Graph& g, const std::vector<double>& v);

/// Blossoms on the targets (see t1_cuts.cpp).
std::vector<milp::LazyRow> target_blossom_cuts(const T1Graph& g, const std::vector<double>& v);

/// Generalised subtour cuts x(delta(S)) >= 2 y(S n A), separated exactly (see t1_cuts.cpp).
std::vector<milp::LazyRow> generalised_subtour_cuts(const T1Graph& g, const std::vector<double>& v);

}  // namespace tspcn::seed_models
