// An integer program whose binary variables are arcs between targets (the T0/T1 and centre-TSP
// models), with what the subtour-cut loop needs: decoding a solution into successors and adding
// a subtour-elimination cut (internal).
#pragma once

#include <functional>
#include <vector>

#include "milp/model.hpp"

namespace tspcn::seed_models {

struct ArcModel {
  milp::Model model;
  int targets = 0;
  /// Per variable: the arc tail -> head it stands for, or -1 for other variables.
  std::vector<int> tail, head;

  int add_arc(std::string name, double cost, int from, int to);
  /// Marks the end of model building: non-arc variables get tail = head = -1.
  void pad();
};

/// successor[i] = the target after i in a solution (each target is left exactly once).
std::vector<int> successors(const ArcModel& arcs, const std::vector<double>& values);

/// The cycles of a successor permutation, each starting at its smallest target.
std::vector<std::vector<int>> cycles(const std::vector<int>& successor);

/// Adds sum_{i, j in S} x_ij <= |S| - 1 for the targets S of `cycle` (named by its row).
void add_subtour_cut(ArcModel& arcs, const std::vector<int>& cycle);

/// Joins the cycles into one tour (Karp's patching: the cheapest exchange of one arc of each of
/// two cycles, repeated); `cost(i, j)` prices arc i -> j. Returns the visiting order from 0.
std::vector<int> patch_cycles(std::vector<std::vector<int>> parts,
                              const std::function<double(int, int)>& cost);

/// The visiting order from target 0 of a single-cycle successor permutation.
std::vector<int> order_from(const std::vector<int>& successor);

}  // namespace tspcn::seed_models
