// The acceptance rule: shorter tours always, longer ones only within the shrinking threshold and
// then one time in about eight, less on rigid tours.
#include "heuristic/acceptance.hpp"

#include <gtest/gtest.h>

#include <random>

#include "heuristic/search_parameters.hpp"

namespace tspcn::heuristic {
namespace {

using namespace params;

// How many of `trials` tours `factor` times the current length are accepted.
int accepted(const Acceptance& rule, double factor, double progress, int trials) {
  std::mt19937_64 rng(7);
  int count = 0;
  for (int i = 0; i < trials; ++i) count += rule.accept(100.0 * factor, 100.0, progress, rng);
  return count;
}

TEST(Acceptance, ShorterToursAlwaysLongerOnesSometimes) {
  const Acceptance rule(1e-9);
  EXPECT_EQ(accepted(rule, 0.999, 0.5, 1000), 1000);
  const int near = accepted(rule, 1.0 + 0.5 * kAcceptWorse, 0.0, 8000);
  EXPECT_GT(near, 800);  // one in eight: about 1000
  EXPECT_LT(near, 1200);
  EXPECT_EQ(accepted(rule, 1.0 + 1.01 * kAcceptWorse, 0.0, 1000), 0);  // beyond the threshold
  // The threshold shrinks with the budget: half-way, half of it.
  EXPECT_EQ(accepted(rule, 1.0 + 0.6 * kAcceptWorse, 0.5, 1000), 0);
  EXPECT_EQ(accepted(rule, 1.0 + 1e-6, 1.0, 1000), 0);  // at the end, none
  // An equal tour is not shorter: it counts as a longer one.
  EXPECT_LT(accepted(rule, 1.0, 0.0, 1000), 200);
}

TEST(Acceptance, RigidToursAcceptLess) {
  Acceptance rule(1e-9);
  const double between = 0.5 * (kAcceptWorse + kAcceptWorseRigid);
  EXPECT_GT(accepted(rule, 1.0 + between, 0.0, 1000), 0);
  rule.set_skeleton_share(kRigidShareTo);
  EXPECT_EQ(accepted(rule, 1.0 + between, 0.0, 1000), 0);
  EXPECT_GT(accepted(rule, 1.0 + 0.5 * kAcceptWorseRigid, 0.0, 1000), 0);
}

}  // namespace
}  // namespace tspcn::heuristic
