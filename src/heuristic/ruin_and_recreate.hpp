// A perturbation: a random target and up to `most` of its nearest targets (neighbours of
// neighbours) removed, then put back one by one, in random order, where each costs least.
#pragma once

#include "heuristic/neighbor_lists.hpp"
#include "heuristic/perturbation.hpp"
#include "tspcn/instance.hpp"

namespace tspcn::heuristic {

class RuinAndRecreate final : public Perturbation {
 public:
  /// Removes 3 .. min(most, n / 3) targets; an open route's own nodes stay.
  RuinAndRecreate(const Instance& instance, const NeighborLists& neighbors, int most)
      : instance_(instance), neighbors_(neighbors), most_(most) {}
  void apply(TourState& tour, std::mt19937_64& rng, std::vector<int>& touched) override;

 private:
  const Instance& instance_;
  const NeighborLists& neighbors_;
  int most_;
  std::vector<int> removed_, kept_;
};

}  // namespace tspcn::heuristic
