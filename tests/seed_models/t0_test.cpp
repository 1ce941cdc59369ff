// The paper's model T0 solved by Bonmin (--method t0): the same optimum as the exact method on
// small instances (3-7 disks), with and without a depot, in 2D and 3D; the refusals.
#include <gtest/gtest.h>

#include <random>

#include "test_support.hpp"
#include "tspcn/solve.hpp"

namespace tspcn {
namespace {

// n random disks (some points), optionally a depot first; balls with three_d.
Instance random_instance(int n, unsigned seed, bool depot, bool three_d) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(0.0, 50.0), radius(0.5, 6.0);
  std::vector<Target> t;
  if (depot) t.push_back(Target::depot({25.0, 25.0, three_d ? 10.0 : 0.0}));
  for (int i = 0; i < n; ++i) {
    const double r = (rng() % 5 == 0) ? 0.0 : radius(rng);
    const Point c{coord(rng), coord(rng), three_d ? coord(rng) : 0.0};
    t.push_back(three_d ? tspcn::testing::ball(c, r) : tspcn::testing::disk(c, r));
  }
  return Instance(t, three_d ? 3 : 2, "random");
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;  // Bonmin's search on 7-8 targets takes minutes there
#else
constexpr bool kSanitized = false;
#endif

class T0AgainstExact : public ::testing::TestWithParam<unsigned> {};

TEST_P(T0AgainstExact, ProvesTheSameOptimum) {
  const unsigned seed = GetParam();
  const int n = 3 + static_cast<int>(seed % 5);  // 3..7 disks
  const Instance inst = random_instance(n, seed, seed % 2 == 0, seed % 3 == 0);
  if (kSanitized && inst.size() > 6) GTEST_SKIP() << "run in the release build only";
  SolveOptions t0;
  t0.method = "t0";
  t0.time_limit = 0.0;
  const SolveResult r = solve(inst, t0);
  SolveOptions exact;
  exact.method = "exact";
  exact.time_limit = 0.0;
  exact.max_iterations = 1'000'000;
  const SolveResult x = solve(inst, exact);
  ASSERT_EQ(x.status, "optimal");
  EXPECT_EQ(r.status, "optimal");
  EXPECT_NEAR(r.tour.length, x.tour.length, 1e-6 * x.tour.length);
  ASSERT_TRUE(r.lower_bound.has_value());
  EXPECT_LE(*r.lower_bound, r.tour.length);
  EXPECT_EQ(r.tour.order.size(), inst.size());
  for (std::size_t k = 0; k < r.tour.order.size(); ++k)
    EXPECT_TRUE(inst[r.tour.order[k]].contains(r.tour.points[k], 1e-9 * inst.diameter()));
}

INSTANTIATE_TEST_SUITE_P(Random, T0AgainstExact, ::testing::Range(1u, 9u));

TEST(T0, RefusesWhatItDoesNotModel) {
  SolveOptions t0;
  t0.method = "t0";
  std::vector<Target> many;
  for (int i = 0; i < 101; ++i) many.push_back(tspcn::testing::disk({3.0 * i, 0, 0}, 1.0));
  EXPECT_THROW(solve(Instance(many, 2, "big"), t0), std::invalid_argument);  // the size guard
  std::vector<Target> path{Target::start({0, 0, 0}), tspcn::testing::disk({5, 0, 0}, 1.0),
                           tspcn::testing::disk({0, 5, 0}, 1.0)};
  EXPECT_THROW(solve(Instance(path, 2, "path", true), t0), std::invalid_argument);
  std::vector<Target> polygon{
      Target(shapes::polygon({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}})),
      tspcn::testing::disk({5, 0, 0}, 1.0)};
  EXPECT_THROW(solve(Instance(polygon, 2, "polygon"), t0), std::invalid_argument);
}

}  // namespace
}  // namespace tspcn
