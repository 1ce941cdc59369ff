#include "heuristic/tour_state.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace tspcn::heuristic {
namespace {

// The cycle as a canonical sequence: starting at target 0, in the direction of its smaller
// neighbour (orientation does not matter for a tour).
std::vector<int> canonical(const TourState& t) {
  std::vector<int> out;
  const bool forward = t.succ(0) < t.pred(0);
  int cur = 0;
  for (int k = 0; k < t.size(); ++k) {
    out.push_back(cur);
    cur = forward ? t.succ(cur) : t.pred(cur);
  }
  return out;
}

void expect_consistent(const TourState& t) {
  std::vector<int> seen(t.size(), 0);
  for (int k = 0; k < t.size(); ++k) {
    EXPECT_EQ(t.position(t.at(k)), k);
    ++seen[t.at(k)];
  }
  for (int s : seen) EXPECT_EQ(s, 1);
}

TEST(TourState, ReversePathIsA2OptMove) {
  TourState t(6, {0, 1, 2, 3, 4, 5});
  t.reverse_path(1, 3);  // 0 [1 2 3] 4 5 -> 0 3 2 1 4 5
  expect_consistent(t);
  EXPECT_EQ(canonical(t), canonical(TourState(6, {0, 3, 2, 1, 4, 5})));
  EXPECT_EQ(t.succ(0), 3);
  EXPECT_EQ(t.succ(1), 4);
}

TEST(TourState, ReversingTheLongSideGivesTheSameCycle) {
  TourState a(8, {0, 1, 2, 3, 4, 5, 6, 7});
  a.reverse_path(1, 6);  // long: reverses the complement instead
  expect_consistent(a);
  // Same cycle as reversing 1..6 literally: 0 6 5 4 3 2 1 7.
  TourState literal(8, {0, 6, 5, 4, 3, 2, 1, 7});
  EXPECT_EQ(canonical(a), canonical(literal));
}

TEST(TourState, MovePathForwardAndReversed) {
  TourState t(7, {0, 1, 2, 3, 4, 5, 6});
  t.move_path(1, 2, 5, false);  // 0 3 4 5 1 2 6
  expect_consistent(t);
  EXPECT_EQ(canonical(t), canonical(TourState(7, {0, 3, 4, 5, 1, 2, 6})));
  t.move_path(3, 4, 6, true);  // 0 5 1 2 6 4 3
  EXPECT_EQ(canonical(t), canonical(TourState(7, {0, 5, 1, 2, 6, 4, 3})));
}

TEST(TourState, RandomMovesKeepAPermutation) {
  const int n = 50;
  std::vector<int> ids(n);
  std::iota(ids.begin(), ids.end(), 0);
  TourState t(n, ids);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 2000; ++trial) {
    const int a = rng() % n, len = 1 + rng() % 5;
    int b = a;
    for (int s = 1; s < len; ++s) b = t.succ(b);
    if (trial % 2) {
      t.reverse_path(a, b);
    } else {
      int after = t.succ(b);
      for (int s = rng() % 10; s > 0; --s) after = t.succ(after);
      bool on_path = false;
      for (int x = a;; x = t.succ(x)) {
        on_path |= x == after;
        if (x == b) break;
      }
      if (!on_path) t.move_path(a, b, after, rng() % 2);
    }
    expect_consistent(t);
  }
}

TEST(TourState, RotateToKeepsTheCycle) {
  TourState t(6, {3, 1, 4, 0, 5, 2});
  const std::vector<int> before = canonical(t);
  t.rotate_to(0);
  expect_consistent(t);
  EXPECT_EQ(t.at(0), 0);
  EXPECT_EQ(t.succ(0), 5);
  EXPECT_EQ(canonical(t), before);
}

// move_path_in_place rewrites only the shorter side: it must give the cycle that the literal move
// gives, and the same as move_path's rebuilt array,
// (segment cut out, put back after `after`), wherever the segment and `after` lie in the array.
TEST(TourState, MovePathMatchesTheLiteralMove) {
  const int n = 23;
  std::vector<int> ids(n);
  std::iota(ids.begin(), ids.end(), 0);
  TourState t(n, ids);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 3000; ++trial) {
    const int first = rng() % n, len = 1 + rng() % 12;
    std::vector<int> path{first};
    while (static_cast<int>(path.size()) < len) path.push_back(t.succ(path.back()));
    const int after = t.at((t.position(path.back()) + 1 + rng() % (n - len)) % n);
    const bool reversed = rng() % 2;
    // The literal move on the cycle read from succ(last): the rest, with the path inserted.
    std::vector<int> literal;
    for (int x = t.succ(path.back()); x != first; x = t.succ(x)) {
      literal.push_back(x);
      if (x == after) {
        if (reversed)
          literal.insert(literal.end(), path.rbegin(), path.rend());
        else
          literal.insert(literal.end(), path.begin(), path.end());
      }
    }
    TourState rebuilt = t;
    t.move_path_in_place(first, path.back(), after, reversed);
    rebuilt.move_path(first, path.back(), after, reversed);
    expect_consistent(t);
    ASSERT_EQ(canonical(t), canonical(TourState(n, literal))) << "trial " << trial;
    ASSERT_EQ(canonical(rebuilt), canonical(t)) << "trial " << trial;
    if (trial % 2) t = rebuilt;  // continue from either layout
  }
}

}  // namespace
}  // namespace tspcn::heuristic
