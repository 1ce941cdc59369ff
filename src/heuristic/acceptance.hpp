// The iterated local search's acceptance rule: which tour the search goes on from after each
// iteration (internal). The values and what was measured to choose them are in
// search_parameters.hpp.
#pragma once

#include <random>

namespace tspcn::heuristic {

/// A shorter tour is always accepted; a longer one one time in eight, when it is longer than the
/// current tour by less than a share of its length that shrinks to 0 over the budget: kAcceptWorse,
/// falling to kAcceptWorseRigid as the skeleton's share of the targets grows from kRigidShareFrom
/// to kRigidShareTo (rigid tours drift away from their best).
class Acceptance {
 public:
  /// `min_gain`: the smallest shortening that counts.
  explicit Acceptance(double min_gain) : min_gain_(min_gain) {}

  /// The last skeleton's targets as a share of the tour's (0 before the first).
  void set_skeleton_share(double share) { skeleton_share_ = share; }

  /// Whether the search goes on from a tour of `length` rather than the current one (`current`),
  /// `progress` (0 to 1) into the budget. Draws from `rng` only for a longer tour within reach.
  bool accept(double length, double current, double progress, std::mt19937_64& rng) const;

 private:
  /// The share of the current length by which a longer tour may be accepted at the start.
  double worse_share() const;

  double min_gain_;
  double skeleton_share_ = 0.0;
};

}  // namespace tspcn::heuristic
