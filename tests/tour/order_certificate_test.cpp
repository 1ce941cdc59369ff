// The split certificate: the bound of a cycle with one more shape on one of its legs, in O(1),
// against certified_bound of that longer cycle built in full.
#include "tour/order_certificate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_support.hpp"

namespace tspcn::tour {
namespace {

Point random_direction(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI), length(0.0, 1.0);
  const double a = angle(rng), l = rng() % 5 == 0 ? 0.0 : length(rng) < 0.8 ? 1.0 : length(rng);
  return {l * std::cos(a), l * std::sin(a), 0.0};
}

TEST(SplitCertificate, EqualsTheLongerCyclesBound) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coord(-50.0, 50.0), radius(0.0, 5.0);
  for (int round = 0; round < 300; ++round) {
    const std::size_t m = 2 + rng() % 12;
    std::vector<Target> targets;
    for (std::size_t i = 0; i <= m; ++i)
      targets.push_back(testing::disk({coord(rng), coord(rng), 0.0}, radius(rng)));
    std::vector<const Shape*> shapes;
    std::vector<Point> directions;
    for (std::size_t i = 0; i < m; ++i) {
      shapes.push_back(&targets[i].shape());
      directions.push_back(random_direction(rng));
    }
    const Shape& extra = targets[m].shape();
    const Point origin = targets[0].anchor();
    SplitCertificate certificate;
    certificate.set(shapes, directions, origin);
    const std::size_t p = rng() % m;
    const Point into = random_direction(rng), out_of = random_direction(rng);
    std::vector<const Shape*> longer(shapes);
    std::vector<Point> longer_directions(directions);
    longer.insert(longer.begin() + p + 1, &extra);
    longer_directions[p] = into;
    longer_directions.insert(longer_directions.begin() + p + 1, out_of);
    const double full = certified_bound(longer, longer_directions, origin);
    const double split = certificate.split(p, extra, into, out_of);
    EXPECT_NEAR(split, full, 1e-11 * (1.0 + std::abs(full))) << "round " << round;
    EXPECT_LE(split, full + 1e-13 * (1.0 + std::abs(full))) << "round " << round;
  }
}

}  // namespace
}  // namespace tspcn::tour
