// FlowNetwork (Dinic's algorithm) against brute-force minimum cuts of small random networks.
#include "seed_models/max_flow.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

namespace tspcn::seed_models {
namespace {

struct Arc {
  int u, v;
  double forward, backward;
};

// The lightest cut separating s from t: every vertex set holding s and not t.
double brute_force_min_cut(int n, const std::vector<Arc>& arcs, int s, int t) {
  double best = std::numeric_limits<double>::infinity();
  for (int mask = 0; mask < (1 << n); ++mask) {
    if (!(mask >> s & 1) || (mask >> t & 1)) continue;
    double cut = 0.0;
    for (const Arc& a : arcs) {
      const bool u_in = mask >> a.u & 1, v_in = mask >> a.v & 1;
      if (u_in && !v_in) cut += a.forward;
      if (v_in && !u_in) cut += a.backward;
    }
    best = std::min(best, cut);
  }
  return best;
}

std::vector<Arc> random_arcs(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> capacity(0.0, 1.0);
  std::vector<Arc> arcs;
  for (int u = 0; u < n; ++u)
    for (int v = u + 1; v < n; ++v)
      if (rng() % 3 != 0) arcs.push_back({u, v, capacity(rng), rng() % 2 ? capacity(rng) : 0.0});
  return arcs;
}

TEST(MaxFlow, EqualsTheMinimumCutAndItsSourceSideIsOne) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + static_cast<int>(rng() % 8);
    const std::vector<Arc> arcs = random_arcs(n, rng);
    FlowNetwork net(n);
    for (const Arc& a : arcs) net.add_arc(a.u, a.v, a.forward, a.backward);
    const int s = static_cast<int>(rng() % n);
    const int t = (s + 1 + static_cast<int>(rng() % (n - 1))) % n;
    const double expected = brute_force_min_cut(n, arcs, s, t);
    const double flow = net.max_flow(s, t, std::numeric_limits<double>::infinity());
    EXPECT_NEAR(flow, expected, 1e-9) << "trial " << trial;
    // The source side: holds s, not t, and its cut weighs the flow.
    const std::vector<char>& side = net.source_side();
    ASSERT_TRUE(side[s]);
    ASSERT_FALSE(side[t]);
    double cut = 0.0;
    for (const Arc& a : arcs) {
      if (side[a.u] && !side[a.v]) cut += a.forward;
      if (side[a.v] && !side[a.u]) cut += a.backward;
    }
    EXPECT_NEAR(cut, flow, 1e-9) << "trial " << trial;
  }
}

TEST(MaxFlow, StopsOnceEnoughFlowsAndRemovedArcsAreGone) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 3 + static_cast<int>(rng() % 6);
    const std::vector<Arc> arcs = random_arcs(n, rng);
    FlowNetwork net(n + 2);  // two more vertices: a source and a sink joined for one flow
    for (const Arc& a : arcs) net.add_arc(a.u, a.v, a.forward, a.backward);
    const double expected = brute_force_min_cut(n, arcs, 0, n - 1);
    // Through a source n -> 0 and a sink n - 1 -> n + 1 of large capacity, then without them.
    net.add_arc(n, 0, 100.0);
    net.add_arc(n - 1, n + 1, 100.0);
    const double enough = 0.5 * expected;
    const double early = net.max_flow(n, n + 1, enough);
    EXPECT_GE(early, enough - 1e-12);
    EXPECT_LE(early, expected + 1e-9);
    EXPECT_NEAR(net.max_flow(n, n + 1, 1e9), expected, 1e-9);
    net.remove_last_arc();
    net.remove_last_arc();
    EXPECT_EQ(net.max_flow(n, n + 1, 1e9), 0.0) << "trial " << trial;
    EXPECT_NEAR(net.max_flow(0, n - 1, 1e9), expected, 1e-9) << "trial " << trial;
  }
}

}  // namespace
}  // namespace tspcn::seed_models
