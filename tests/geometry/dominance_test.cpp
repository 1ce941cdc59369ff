#include "geometry/dominance.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace tspcn::geometry {
namespace {

TEST(Dominance, BigDiskContainingASmallOneIsServedByIt) {
  const Instance inst = testing::disks({{0, 0, 5}, {1, 0, 1}, {20, 0, 1}});
  const auto child = find_dominating_children(inst);
  EXPECT_EQ(child[0], 1);
  EXPECT_EQ(child[1], -1);
  EXPECT_EQ(child[2], -1);
}

TEST(Dominance, IdenticalDisksKeepTheFirst) {
  const Instance inst = testing::disks({{2, 2, 1}, {2, 2, 1}, {9, 9, 1}});
  const auto child = find_dominating_children(inst);
  EXPECT_EQ(child[0], -1);
  EXPECT_EQ(child[1], 0);
}

TEST(Dominance, DiskHoldingTheDepotIsServedByTheDepot) {
  std::vector<Target> t{Target::depot({0, 0, 0}), tspcn::testing::disk({1, 0, 0}, 2),
                        tspcn::testing::disk({9, 0, 0}, 1)};
  const Instance inst(t, 2);
  const auto child = find_dominating_children(inst);
  EXPECT_EQ(child[0], -1);
  EXPECT_EQ(child[1], 0);
  EXPECT_EQ(child[2], -1);
}

TEST(Dominance, ChainsResolveToAKeptTarget) {
  const Instance inst = testing::disks({{0, 0, 10}, {0, 0, 5}, {0, 0, 1}, {50, 0, 1}});
  const auto child = find_dominating_children(inst);
  EXPECT_EQ(child[0], 2);
  EXPECT_EQ(child[1], 2);
  EXPECT_EQ(child[2], -1);
}

TEST(Dominance, OverlappingButNotContainedAreKept) {
  const Instance inst = testing::disks({{0, 0, 2}, {1.5, 0, 1}});
  const auto child = find_dominating_children(inst);
  EXPECT_EQ(child[0], -1);
  EXPECT_EQ(child[1], -1);
}

}  // namespace
}  // namespace tspcn::geometry
