// log1p_ratio against std::log1p on both sides of its series' range and near its edges.
#include "tour/log1p_ratio.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace tspcn::tour {
namespace {

TEST(Log1pRatio, MatchesLog1pToRounding) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> exponent(-14.0, 1.0), scale(-3.0, 3.0);
  for (int i = 0; i < 200000; ++i) {
    const double b = std::pow(10.0, scale(rng));
    const double e = exponent(rng);
    const double x = i % 2 ? std::pow(10.0, e) : -0.999 * std::pow(10.0, std::min(e, 0.0));  // a/b
    const double a = x * b;
    const double expected = std::log1p(a / b);
    EXPECT_NEAR(log1p_ratio(a, b), expected, 1e-15 * std::abs(expected) + 1e-300)
        << "a = " << a << ", b = " << b;
  }
}

TEST(Log1pRatio, EdgesOfTheSeries) {
  for (double x :
       {0.0, 1e-300, -1e-300, 0.01, -0.01, 0.010050251, -0.00995, 0.2, -0.18, 0.5, -0.5, 10.0}) {
    const double expected = std::log1p(x);
    EXPECT_NEAR(log1p_ratio(x, 1.0), expected, 1e-15 * std::abs(expected)) << "x = " << x;
  }
  EXPECT_EQ(log1p_ratio(0.0, 2.0), 0.0);
}

}  // namespace
}  // namespace tspcn::tour
