// Model T1 as a symmetric generalised TSP, solved by branch and cut in CBC (internal;
// `--formulation branch-cut`). Binary y_p per candidate point (the point its circle is visited
// at) and x_e per edge between points of two circles (cost: their distance); rows: one point per
// circle, and x(delta(p)) = 2 y_p at every point. Separated (t1_cuts.hpp) at the root, before
// CBC, with reduced-cost fixing against the start tour (milp/root_cut_loop.hpp), then in CBC's
// tree, at every node and on every integer solution (milp/cbc_branch_and_cut.hpp):
//   - subtour cuts on circles, x(delta(S)) >= 2 for a set S of circles: exactly, from the minimum
//     cuts (Stoer-Wagner) of the circle graph weighted by the LP's x;
//   - the links x(p : j) <= y_p (the edges between point p and circle j), so that the LP cannot
//     go to a neighbour and back through one point chosen by half;
//   - blossoms on the circles (a heuristic);
//   - at the root only, generalised subtour cuts x(delta(S)) >= 2 y(S n A) for a point set S, a
//     circle A and a circle with no point in S, exactly (a maximum flow per pair of circles).
// CBC's Gomory and zero-half cuts come on top.
#pragma once

#include <cstddef>
#include <vector>

#include "milp/cbc_branch_and_cut.hpp"
#include "tspcn/geometry.hpp"

namespace tspcn::seed_models {

struct T1BranchCutOutcome {
  milp::CbcResult cbc;
  /// CBC's best tour (visiting order from target 0, candidate point per target); empty when CBC
  /// found none better than options.cutoff.
  std::vector<int> order, point;
  std::size_t binaries = 0, rows = 0;
};

/// The number of binaries of the model for these candidate points.
std::size_t t1_branch_cut_binaries(const std::vector<std::vector<Point>>& points);

/// `points[target]`: the candidate points (at least one each; at least two targets).
/// `options.cutoff` should be the T1 length of a known tour: CBC then searches only shorter ones.
T1BranchCutOutcome solve_t1_branch_and_cut(const std::vector<std::vector<Point>>& points,
                                           milp::BranchCutOptions options);

}  // namespace tspcn::seed_models
