#include "fleet/forest_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <tuple>

namespace tspcn::fleet {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Passes that grow the chosen subset, and the most gap evaluations one pass may cost.
constexpr int kGrowthPasses = 3;
constexpr double kGrowthWork = 2e8;

// The nodes of one forest problem: targets by anchor and reach (their gaps as gap_between
// computes them), fixed points with reach 0 and no penalty (their degree is not limited).
struct Nodes {
  std::vector<Point> at;
  std::vector<double> reach;
  std::vector<char> penalised;

  std::size_t size() const { return at.size(); }
  void add(Point p, double r, bool limited) {
    at.push_back(p);
    reach.push_back(r);
    penalised.push_back(limited ? 1 : 0);
  }
  double gap(std::size_t u, std::size_t v) const {
    return gap_between(at[u], reach[u], at[v], reach[v]);
  }
};

struct Forest {
  double weight = 0.0;      // under the penalised costs
  std::vector<int> degree;  // in the forest
};

// The least forest of at most `trees` trees under the costs gap + pi_u + pi_v (all >= 0): the
// minimum spanning tree (Prim's, O(n^2)) less its trees - 1 heaviest edges.
Forest least_forest(const Nodes& nodes, const std::vector<double>& pi, int trees) {
  const std::size_t n = nodes.size();
  std::vector<double> nearest(n, kInf);
  std::vector<int> from(n, -1);
  std::vector<char> in(n, 0);
  std::vector<std::tuple<double, int, int>> edges;
  edges.reserve(n);
  std::size_t next = 0;
  for (std::size_t added = 0; added < n; ++added) {
    const std::size_t v = next;
    in[v] = 1;
    if (added > 0) edges.emplace_back(nearest[v], from[v], static_cast<int>(v));
    double least = kInf;
    for (std::size_t w = 0; w < n; ++w) {
      if (in[w]) continue;
      const double c = nodes.gap(v, w) + pi[v] + pi[w];
      if (c < nearest[w]) nearest[w] = c, from[w] = static_cast<int>(v);
      if (nearest[w] < least) least = nearest[w], next = w;
    }
  }
  std::sort(edges.begin(), edges.end(), std::greater<>());
  Forest forest;
  forest.degree.assign(n, 0);
  for (std::size_t e = static_cast<std::size_t>(std::max(trees - 1, 0)); e < edges.size(); ++e) {
    const auto& [w, a, b] = edges[e];
    forest.weight += w;
    ++forest.degree[a];
    ++forest.degree[b];
  }
  return forest;
}

// Held and Karp's bound for forests whose penalised nodes have degree at most 2: the best of
// `steps` subgradient steps on pi >= 0, each step sized towards 1.1 times the best so far (at
// most `upper`), less its rounding:
// each cost is a few roundings of a distance up to `magnitude` plus two penalties, a forest sums
// fewer than n of them and 2 sum pi n more.
double held_karp_forest(const Nodes& nodes, int trees, double upper, int steps, double magnitude) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  const std::size_t n = nodes.size();
  std::vector<double> pi(n, 0.0);
  double best = 0.0, scale = 2.0;
  int stalled = 0;
  for (int step = 0; step < steps; ++step) {
    const Forest f = least_forest(nodes, pi, trees);
    const double largest = *std::max_element(pi.begin(), pi.end());
    const double value = f.weight - 2.0 * std::accumulate(pi.begin(), pi.end(), 0.0) -
                         32.0 * eps * static_cast<double>(n) * (magnitude + 4.0 * largest);
    if (value > best * (1.0 + 1e-9)) {
      best = value, stalled = 0;
    } else if (++stalled >= 5) {
      scale *= 0.5, stalled = 0;
    }
    // Degrees above 2 raise the node's penalty, below 2 lower it (down to 0).
    std::vector<double> g(n, 0.0);
    double norm = 0.0;
    for (std::size_t v = 0; v < n; ++v) {
      if (!nodes.penalised[v]) continue;
      const double d = f.degree[v] - 2.0;
      if (d < 0.0 && pi[v] <= 0.0) continue;
      g[v] = d, norm += d * d;
    }
    if (norm == 0.0 || upper <= value) break;  // a forest of paths, or no room above
    const double target = std::min(upper, 1.1 * std::max(best, value));
    const double t = scale * (target - value) / norm;
    for (std::size_t v = 0; v < n; ++v) pi[v] = std::max(0.0, pi[v] + t * g[v]);
  }
  return best;
}

// The stops greedily, smallest reach first (then by id), each kept when its gap to every kept
// one is above `apart` (at least 0: every stop when apart < 0).
std::vector<int> apart_subset(const Instance& instance, std::vector<int> stops, double apart) {
  if (apart < 0.0) return stops;
  std::stable_sort(stops.begin(), stops.end(),
                   [&](int a, int b) { return instance[a].reach() < instance[b].reach(); });
  std::vector<int> kept;
  for (int id : stops) {
    bool far = true;
    for (int k : kept)
      if (!(gap_between(instance[id], instance[k]) > apart)) {
        far = false;
        break;
      }
    if (far) kept.push_back(id);
  }
  return kept;
}

Nodes nodes_of(const Instance& instance, const std::vector<int>& stops,
               const std::vector<Point>& fixed) {
  Nodes nodes;
  for (int id : stops) nodes.add(instance[id].anchor(), instance[id].reach(), true);
  for (Point p : fixed) nodes.add(p, 0.0, false);
  return nodes;
}

// The subgradient steps for n nodes: about 5e7 gap evaluations in all, between 10 and 100.
int steps_for(std::size_t n) {
  const double budget = 5e7 / std::max(1.0, static_cast<double>(n) * static_cast<double>(n));
  return static_cast<int>(std::clamp(budget, 10.0, 100.0));
}

}  // namespace

double gap_forest_bound(const Instance& instance, const std::vector<int>& stops,
                        const std::vector<Point>& fixed, int trees, double upper) {
  if (stops.size() > kLargestForest || stops.empty()) return 0.0;
  if (!fixed.empty() && trees != 1)
    throw std::invalid_argument("a forest with fixed points is one tree");
  // The subsets tried: every stop, and stops more than 0 and 0.25 to 16 median reaches apart
  // (factors of sqrt 2); the one whose plain forest (pi = 0) is longest is then grown by the
  // stops that lengthen it (kGrowthPasses passes over them) and gets the subgradient steps.
  std::vector<double> reaches;
  for (int id : stops) reaches.push_back(instance[id].reach());
  std::nth_element(reaches.begin(), reaches.begin() + reaches.size() / 2, reaches.end());
  const double median = reaches[reaches.size() / 2];
  const auto plain_of = [&](const std::vector<int>& ids) {
    const Nodes nodes = nodes_of(instance, ids, fixed);
    if (nodes.size() <= static_cast<std::size_t>(trees)) return 0.0;
    return least_forest(nodes, std::vector<double>(nodes.size(), 0.0), trees).weight;
  };
  std::vector<double> aparts{-1.0, 0.0};
  if (median > 0.0)
    for (double a = 0.25; a < 17.0; a *= std::sqrt(2.0)) aparts.push_back(a);
  std::vector<int> chosen;
  double longest = -1.0;
  for (double apart : aparts) {
    std::vector<int> ids = apart_subset(instance, stops, apart * median);
    const double plain = plain_of(ids);
    if (plain > longest) longest = plain, chosen = std::move(ids);
  }
  for (int pass = 0; pass < kGrowthPasses; ++pass) {
    // Each try costs a spanning tree of the subset: skip growing where that is too much.
    const double size = static_cast<double>(chosen.size() + fixed.size() + 1);
    if (static_cast<double>(stops.size()) * size * size > kGrowthWork) break;
    std::vector<char> in(instance.size(), 0);
    for (int id : chosen) in[id] = 1;
    bool grown = false;
    for (int id : stops) {
      if (in[id]) continue;
      chosen.push_back(id);
      const double plain = plain_of(chosen);
      if (plain > longest * (1.0 + 1e-12))
        longest = plain, in[id] = 1, grown = true;
      else
        chosen.pop_back();
    }
    if (!grown) break;
  }
  if (longest <= 0.0) return 0.0;
  const Nodes best = nodes_of(instance, chosen, fixed);
  double reach = 0.0;
  for (double r : best.reach) reach = std::max(reach, r);
  return held_karp_forest(best, trees, upper, steps_for(best.size()),
                          instance.diameter() + 2.0 * reach);
}

}  // namespace tspcn::fleet
