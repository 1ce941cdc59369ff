// Global minimum cuts of a small undirected weighted graph (Stoer-Wagner), for separating
// subtour cuts from fractional LP solutions (internal).
#pragma once

#include <vector>

namespace tspcn::seed_models {

struct Cut {
  std::vector<int> side;  ///< the vertices on one side
  double weight = 0.0;
};

/// weight is n x n, symmetric, row-major. Returns the cut of every Stoer-Wagner phase whose weight
/// is below `below` (the last one found is a minimum cut when any is); with n < 2, nothing.
std::vector<Cut> light_cuts(const std::vector<double>& weight, int n, double below);

}  // namespace tspcn::seed_models
