// The interface of the iterated local search's perturbations: each changes the order at random
// and names the targets around the change, from which the local search then starts.
#pragma once

#include <random>
#include <vector>

#include "heuristic/tour_state.hpp"

namespace tspcn::heuristic {

class Perturbation {
 public:
  virtual ~Perturbation() = default;
  /// Changes `tour` (never removing an open route's locked edge or its own nodes) and appends the
  /// targets whose neighbours changed to `touched`. May leave the tour as it is.
  virtual void apply(TourState& tour, std::mt19937_64& rng, std::vector<int>& touched) = 0;
};

}  // namespace tspcn::heuristic
