#include "heuristic/acceptance.hpp"

#include <algorithm>

#include "heuristic/search_parameters.hpp"

namespace tspcn::heuristic {

using namespace params;

double Acceptance::worse_share() const {
  const double t =
      std::clamp((skeleton_share_ - kRigidShareFrom) / (kRigidShareTo - kRigidShareFrom), 0.0, 1.0);
  return kAcceptWorse + t * (kAcceptWorseRigid - kAcceptWorse);
}

bool Acceptance::accept(double length, double current, double progress,
                        std::mt19937_64& rng) const {
  if (length < current - min_gain_) return true;
  const double threshold = worse_share() * (1.0 - progress) * current;
  return length < current + threshold && (rng() & 7) == 0;
}

}  // namespace tspcn::heuristic
