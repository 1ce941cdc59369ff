// The central path's predictors (src/tour/path_following.hpp): each schedule ends at the same
// length as the plain path, the tangent in fewer Newton steps.
#include "tour/path_following.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

namespace tspcn::tour {
namespace {

using Vec = BarrierPath<2>::Vec;

// A cycle of m disks (centres on a noisy circle, so that some legs touch their disks and some
// pass through them), every position free, y at the centres.
void load_cycle(BarrierPath<2>& path, int m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-3.0, 3.0), radius(0.5, 4.0);
  path.resize(m);
  for (int k = 0; k < m; ++k) {
    const double angle = 6.283185307179586 * k / m;
    const Vec anchor(40.0 * std::cos(angle) + noise(rng), 40.0 * std::sin(angle) + noise(rng));
    const std::array<shapes::Term<2>, 1> disk{
        shapes::Term<2>{Constraint::kBall, Vec::Zero(), Vec::Zero(), radius(rng)}};
    path.set_position(k, anchor, true, disk);
  }
}

struct PathRun {
  int steps = 0;
  bool arrived = false;
  double length = 0.0;
};

PathRun follow(int m, unsigned seed, const Schedule& schedule) {
  BarrierPath<2> path;
  load_cycle(path, m, seed);
  const double mu_final = 1e-10 * 250.0 / m;
  PathRun run;
  run.steps = follow_path<2>(path, 250.0 / m, mu_final, 500, schedule, {}, {}, &run.arrived);
  path.evaluate_legs(0.0);
  run.length = path.length;
  return run;
}

// The fast schedule without its predictor.
constexpr Schedule kPlain{kFast.mu_reduction, kFast.roughly_centred, kFast.boundary_fraction, 0,
                          Predictor::kNone};

TEST(PathFollowing, PredictorsEndWhereThePlainPathEnds) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const PathRun base = follow(200, seed, kPlain);
    ASSERT_TRUE(base.arrived);
    for (const Schedule& schedule : {kFast, kWindow}) {
      const PathRun run = follow(200, seed, schedule);
      ASSERT_TRUE(run.arrived) << "seed " << seed;
      // Both centred at a weight where the length is within 1e-9 of the optimum (the points
      // themselves may differ: a point on a straight leg inside its disk can slide along it).
      EXPECT_NEAR(run.length, base.length, 1e-8 * base.length) << "seed " << seed;
    }
  }
}

TEST(PathFollowing, TheTangentSavesNewtonSteps) {
  int with = 0, without = 0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    with += follow(200, seed, kFast).steps;
    without += follow(200, seed, kPlain).steps;
  }
  EXPECT_LT(with, 0.8 * without) << with << " against " << without;
}

}  // namespace
}  // namespace tspcn::tour
