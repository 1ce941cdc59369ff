// The arcs re-optimised after a change: clusters, margins, merging, wrapping, the whole tour.
#include "tour/changed_arcs.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <vector>

namespace tspcn::tour {
namespace {

std::vector<Arc> arcs_with_margin(const std::vector<int>& positions, int m, int join, int margin) {
  return changed_arcs(positions, m, join, [margin](int, int) { return margin; });
}

// The positions an arc holds, each taken modulo m.
std::set<int> covered(const std::vector<Arc>& arcs, int m) {
  std::set<int> out;
  for (const Arc& a : arcs)
    for (int i = 0; i < a.count; ++i) out.insert((a.first + i) % m);
  return out;
}

TEST(ChangedArcs, TwoFarClustersGiveTwoWindows) {
  const auto arcs = arcs_with_margin({10, 11, 12, 60}, 100, 3, 2);
  ASSERT_EQ(arcs.size(), 2u);
  EXPECT_EQ(arcs[0].first, 8);
  EXPECT_EQ(arcs[0].count, 7);  // 8 .. 14
  EXPECT_EQ(arcs[1].first, 58);
  EXPECT_EQ(arcs[1].count, 5);  // 58 .. 62
  EXPECT_EQ(total_count(arcs), 12);
}

TEST(ChangedArcs, ClustersWithinTheJoinOrMeetingOnceWidenedMerge) {
  auto arcs = arcs_with_margin({10, 13}, 100, 3, 1);  // gap 3: one cluster
  ASSERT_EQ(arcs.size(), 1u);
  EXPECT_EQ(arcs[0].first, 9);
  EXPECT_EQ(arcs[0].count, 6);
  arcs = arcs_with_margin({10, 20}, 100, 3, 5);  // 5 .. 15 and 15 .. 25 meet
  ASSERT_EQ(arcs.size(), 1u);
  EXPECT_EQ(arcs[0].first, 5);
  EXPECT_EQ(arcs[0].count, 21);
}

TEST(ChangedArcs, AnArcAcrossTheTourStartWraps) {
  const auto arcs = arcs_with_margin({0, 1, 98}, 100, 3, 2);
  ASSERT_EQ(arcs.size(), 1u);
  EXPECT_EQ(arcs[0].first, 96);
  EXPECT_EQ(arcs[0].count, 8);  // 96 .. 103, i.e. 96 .. 99 and 0 .. 3
  // 2 widened backwards round the start meets 95 widened forwards: 91 .. 106, and 46 .. 54.
  const auto meet = arcs_with_margin({2, 50, 95}, 100, 3, 4);
  ASSERT_EQ(meet.size(), 2u);
  EXPECT_EQ(meet[0].first, 46);
  EXPECT_EQ(meet[1].first, 91);
  EXPECT_EQ(meet[1].count, 16);
}

TEST(ChangedArcs, CoveringTheTourGivesTheWholeTour) {
  const auto arcs = arcs_with_margin({0, 25, 50, 75}, 100, 3, 13);
  ASSERT_EQ(arcs.size(), 1u);
  EXPECT_EQ(arcs[0].first, 0);
  EXPECT_EQ(arcs[0].count, 100);
  EXPECT_TRUE(arcs_with_margin({}, 100, 3, 2).empty());
}

TEST(ChangedArcs, MarginsMayDifferBySide) {
  const auto arcs = changed_arcs(std::vector<int>{40, 41}, 100, 1,
                                 [](int p, int dir) { return dir < 0 ? 3 : p - 30; });
  ASSERT_EQ(arcs.size(), 1u);
  EXPECT_EQ(arcs[0].first, 37);
  EXPECT_EQ(arcs[0].count, 3 + 2 + 11);
}

// Random positions: the arcs hold every position and its margins, are disjoint, and hold fewer
// positions than the tour unless they are the whole tour.
TEST(ChangedArcs, RandomArcsCoverTheirPositionsWithoutOverlap) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    const int m = std::uniform_int_distribution<int>(1, 60)(rng);
    const int margin = std::uniform_int_distribution<int>(0, 6)(rng);
    const int join = std::uniform_int_distribution<int>(1, 8)(rng);
    std::set<int> chosen;
    const int p = std::uniform_int_distribution<int>(1, std::min(m, 6))(rng);
    while (static_cast<int>(chosen.size()) < p)
      chosen.insert(std::uniform_int_distribution<int>(0, m - 1)(rng));
    const std::vector<int> positions(chosen.begin(), chosen.end());
    const auto arcs = arcs_with_margin(positions, m, join, margin);
    ASSERT_FALSE(arcs.empty());
    const std::set<int> held = covered(arcs, m);
    if (arcs.size() == 1 && arcs[0].count == m) {
      EXPECT_EQ(arcs[0].first, 0);
      continue;
    }
    EXPECT_EQ(static_cast<int>(held.size()), total_count(arcs)) << "arcs overlap, m = " << m;
    EXPECT_LT(total_count(arcs), m);
    for (int k : positions)
      for (int d = -margin; d <= margin; ++d)
        EXPECT_EQ(held.count(((k + d) % m + m) % m), 1u) << "m " << m << " position " << k;
    for (const Arc& a : arcs) EXPECT_TRUE(a.first >= 0 && a.first < m && a.count > 0);
  }
}

}  // namespace
}  // namespace tspcn::tour
