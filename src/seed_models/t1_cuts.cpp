#include "seed_models/t1_cuts.hpp"

#include <algorithm>
#include <set>

#include "seed_models/max_flow.hpp"
#include "seed_models/min_cut.hpp"

namespace tspcn::seed_models {
namespace {

// A violation smaller than this is not cut: smaller ones make CBC's cut loop crawl (with 1e-6,
// the root of random40_s1 did not finish in 60 s; an integer solution violates by at least 1).
constexpr double kViolation = 1e-4;

// x(delta(S)) for the point set `in` (per point): the edges with one end inside.
std::vector<milp::Term> boundary(const T1Graph& g, const std::vector<char>& in) {
  std::vector<milp::Term> terms;
  for (int e = 0; e < g.edges(); ++e)
    if (in[g.end_a[e]] != in[g.end_b[e]]) terms.push_back({g.x(e), 1.0});
  return terms;
}

// x(E(S)): the edges with both ends inside.
std::vector<milp::Term> inside_edges(const T1Graph& g, const std::vector<char>& in) {
  std::vector<milp::Term> terms;
  for (int e = 0; e < g.edges(); ++e)
    if (in[g.end_a[e]] && in[g.end_b[e]]) terms.push_back({g.x(e), 1.0});
  return terms;
}

// Points of the targets in `side`.
std::vector<char> points_of(const T1Graph& g, const std::vector<int>& side) {
  std::vector<char> in(g.points, 0);
  for (int i : side)
    for (int p = g.first_point[i]; p < g.first_point[i + 1]; ++p) in[p] = 1;
  return in;
}

// At most this many rows of a family for a fractional LP solution (the most violated): with all
// of them, car_door_25's root got 3 million nonzeros a round and ran out of 4 GiB.
constexpr std::size_t kMostRows = 20;
// At most this many generalised subtour cuts a round (the most violated), and until this many
// nonzeros: with them at CBC's root (e132968, before the root loop), T1 of random40_s1 / s2 / s3
// solved in 8.3 / 23.7 / 7.7 s with 100 rows and 100,000
// nonzeros, 5.7 / 21.5 / 5.7 s with 200 and 200,000, 5.7 / 9.1 / 4.5 s with 400 and 400,000
// (s2's tree varies: 400 rows and 10^6 nonzeros took 19.9 s).
constexpr std::size_t kMostGeneralisedRows = 400;
constexpr std::size_t kMostGeneralisedNonzeros = 400'000;

// The kMostRows lightest of `cuts`.
std::vector<Cut> lightest(std::vector<Cut> cuts) {
  std::sort(cuts.begin(), cuts.end(),
            [](const Cut& a, const Cut& b) { return a.weight < b.weight; });
  if (cuts.size() > kMostRows) cuts.resize(kMostRows);
  return cuts;
}

// The LP's weight between two targets: the sum of x over their point pairs (n x n, row-major).
std::vector<double> target_weights(const T1Graph& g, const std::vector<double>& v) {
  const int n = g.targets;
  std::vector<double> w(static_cast<std::size_t>(n) * n, 0.0);
  for (int e = 0; e < g.edges(); ++e) {
    const int a = g.target_of[g.end_a[e]], b = g.target_of[g.end_b[e]];
    w[a * n + b] += v[g.x(e)];
    w[b * n + a] += v[g.x(e)];
  }
  return w;
}

}  // namespace

T1Graph t1_graph_of(const std::vector<std::vector<Point>>& candidates) {
  T1Graph g;
  g.targets = static_cast<int>(candidates.size());
  for (int i = 0; i < g.targets; ++i) {
    g.first_point.push_back(g.points);
    for (std::size_t k = 0; k < candidates[i].size(); ++k) g.target_of.push_back(i);
    g.points += static_cast<int>(candidates[i].size());
  }
  g.first_point.push_back(g.points);
  g.to.resize(static_cast<std::size_t>(g.points) * g.targets);
  for (int i = 0; i < g.targets; ++i)
    for (int j = i + 1; j < g.targets; ++j)
      for (int p = g.first_point[i]; p < g.first_point[i + 1]; ++p)
        for (int q = g.first_point[j]; q < g.first_point[j + 1]; ++q) {
          const int e = g.edges();
          g.end_a.push_back(p);
          g.end_b.push_back(q);
          g.to[static_cast<std::size_t>(p) * g.targets + j].push_back(e);
          g.to[static_cast<std::size_t>(q) * g.targets + i].push_back(e);
        }
  return g;
}

// Subtour cuts on targets: each connected component of the support when there are several,
// else every light cut of the circle graph (below 2).
std::vector<milp::LazyRow> target_subtour_cuts(const T1Graph& g, const std::vector<double>& v) {
  const int n = g.targets;
  const std::vector<double> w = target_weights(g, v);
  std::vector<int> component(n, -1);
  int components = 0;
  for (int s = 0; s < n; ++s) {
    if (component[s] >= 0) continue;
    std::vector<int> stack{s};
    component[s] = components;
    while (!stack.empty()) {
      const int a = stack.back();
      stack.pop_back();
      for (int b = 0; b < n; ++b)
        if (component[b] < 0 && w[a * n + b] > kViolation)
          component[b] = components, stack.push_back(b);
    }
    ++components;
  }
  std::vector<std::vector<int>> sides;
  if (components > 1) {
    sides.resize(components);
    for (int i = 0; i < n; ++i) sides[component[i]].push_back(i);
  } else {
    for (Cut& c : lightest(light_cuts(w, n, 2.0 - kViolation))) sides.push_back(std::move(c.side));
  }
  // x(delta(S)) >= 2 as x(E(T)) <= |T| - 1 for the smaller of S and its complement T (the same
  // row, by the degree rows, and far sparser: CLP's time goes into these rows).
  std::vector<milp::LazyRow> rows;
  for (auto side : sides) {
    if (2 * static_cast<int>(side.size()) > n) {
      std::vector<char> in_side(n, 0);
      for (int i : side) in_side[i] = 1;
      side.clear();
      for (int i = 0; i < n; ++i)
        if (!in_side[i]) side.push_back(i);
    }
    milp::LazyRow row{inside_edges(g, points_of(g, side))};
    row.upper = static_cast<double>(side.size()) - 1.0;
    rows.push_back(std::move(row));
  }
  return rows;
}

// Blossoms on the targets, X(E(H)) + sum_k X(e_k) <= |H| + (t - 1) / 2 (X: the sum of x over the
// point pairs of two targets; valid for every cycle through the targets): the handles H are the
// components of the targets joined by fractional X, the t teeth e_k the edges of X = 1 that leave
// H, when they are an odd number (at least 3) and share no target (Padberg and Hong's heuristic).
// On car_door_25 they lift the root's bound from 5240.6 to 5260.7 (no other cut violated there).
std::vector<milp::LazyRow> target_blossom_cuts(const T1Graph& g, const std::vector<double>& v) {
  const int n = g.targets;
  const std::vector<double> w = target_weights(g, v);
  const auto fractional = [](double x) { return x > kViolation && x < 1.0 - kViolation; };
  std::vector<int> component(n, -1);
  std::vector<milp::LazyRow> rows;
  const auto add_pair = [&g](milp::LazyRow& row, int i, int j) {
    for (int p = g.first_point[i]; p < g.first_point[i + 1]; ++p)
      for (int e : g.to[static_cast<std::size_t>(p) * g.targets + j])
        row.terms.push_back({g.x(e), 1.0});
  };
  for (int s = 0; s < n; ++s) {
    if (component[s] >= 0) continue;
    std::vector<int> handle{s};
    component[s] = s;
    for (std::size_t k = 0; k < handle.size(); ++k)
      for (int b = 0; b < n; ++b)
        if (component[b] < 0 && fractional(w[handle[k] * n + b]))
          component[b] = s, handle.push_back(b);
    if (handle.size() < 3 || 2 * handle.size() > static_cast<std::size_t>(n)) continue;
    std::vector<std::pair<int, int>> teeth;
    std::vector<char> used(n, 0);  // the teeth's ends: no two teeth share one
    bool disjoint = true;
    double lhs = 0.0;
    for (int a : handle)
      for (int b = 0; b < n; ++b) {
        if (component[b] == s) {
          if (a < b) lhs += w[a * n + b];
        } else if (w[a * n + b] >= 1.0 - kViolation) {
          disjoint &= !used[a] && !used[b];
          used[a] = used[b] = 1;
          teeth.push_back({a, b});
          lhs += w[a * n + b];
        }
      }
    const auto t = static_cast<double>(teeth.size());
    if (!disjoint || teeth.size() < 3 || teeth.size() % 2 == 0) continue;
    const double rhs = static_cast<double>(handle.size()) + (t - 1.0) / 2.0;
    if (lhs <= rhs + kViolation) continue;
    milp::LazyRow row;
    for (std::size_t x = 0; x < handle.size(); ++x)
      for (std::size_t y = x + 1; y < handle.size(); ++y) add_pair(row, handle[x], handle[y]);
    for (const auto& [a, b] : teeth) add_pair(row, a, b);
    row.upper = rhs;
    rows.push_back(std::move(row));
  }
  return rows;
}

// The links x(p : j) <= y_p that the LP violates.
std::vector<milp::LazyRow> violated_links(const T1Graph& g, const std::vector<double>& v) {
  std::vector<milp::LazyRow> rows;
  for (int p = 0; p < g.points; ++p)
    for (int j = 0; j < g.targets; ++j) {
      const auto& edges = g.to[static_cast<std::size_t>(p) * g.targets + j];
      if (edges.empty()) continue;
      double sum = 0.0;
      for (int e : edges) sum += v[g.x(e)];
      if (sum <= v[p] + kViolation) continue;
      milp::LazyRow row;
      row.terms.push_back({p, -1.0});
      for (int e : edges) row.terms.push_back({g.x(e), 1.0});
      row.upper = 0.0;
      rows.push_back(std::move(row));
    }
  return rows;
}

// Generalised subtour cuts, separated exactly: x(delta(S)) >= 2 y(S n A) for a point set S, a
// target A and a target B with no point in S (the tour goes from A's point, when that is in S, to
// B and back). For each ordered pair (A, B), a maximum flow from a source joined to A's points
// (capacities 2 y_p) to a sink joined to B's points, through the LP's edges (capacities x_e),
// is below 2 exactly when a cut is violated; S is the source side. With these cuts the LP of
// random20_s1 is the T1 optimum, integral (a prototype; the light-cut sets x(delta(S)) >= 2 y_v
// before reached 310.6 of 329.1).
std::vector<milp::LazyRow> generalised_subtour_cuts(const T1Graph& g,
                                                    const std::vector<double>& v) {
  const int n = g.points;
  // The network of the points the LP visits (the others have no edge), then source and sink.
  std::vector<int> local(n, -1), global;
  for (int p = 0; p < n; ++p)
    if (v[p] > 1e-9) local[p] = static_cast<int>(global.size()), global.push_back(p);
  const int source = static_cast<int>(global.size()), sink = source + 1;
  FlowNetwork net(sink + 1);
  for (int e = 0; e < g.edges(); ++e)
    if (v[g.x(e)] > 1e-9 && local[g.end_a[e]] >= 0 && local[g.end_b[e]] >= 0)
      net.add_arc(local[g.end_a[e]], local[g.end_b[e]], v[g.x(e)], v[g.x(e)]);
  struct Violated {
    double by;
    int a;
    std::vector<char> in;
  };
  std::vector<Violated> found;
  std::set<std::pair<int, std::vector<char>>> seen;
  for (int a = 0; a < g.targets; ++a) {
    int added = 0;
    for (int p = g.first_point[a]; p < g.first_point[a + 1]; ++p)
      if (local[p] >= 0) net.add_arc(source, local[p], 2.0 * v[p]), ++added;
    for (int b = 0; b < g.targets; ++b) {
      if (b == a) continue;
      int to_sink = 0;
      for (int p = g.first_point[b]; p < g.first_point[b + 1]; ++p)
        if (local[p] >= 0) net.add_arc(local[p], sink, 4.0), ++to_sink;
      const double flow = net.max_flow(source, sink, 2.0);
      if (flow < 2.0 - kViolation) {
        std::vector<char> in(n, 0);
        for (std::size_t k = 0; k < global.size(); ++k) in[global[k]] = net.source_side()[k];
        if (seen.insert({a, in}).second) found.push_back({2.0 - flow, a, std::move(in)});
      }
      for (; to_sink > 0; --to_sink) net.remove_last_arc();
    }
    for (; added > 0; --added) net.remove_last_arc();
  }
  std::sort(found.begin(), found.end(),
            [](const Violated& x, const Violated& y) { return x.by > y.by; });
  std::vector<milp::LazyRow> rows;
  std::size_t nonzeros = 0;
  for (const Violated& f : found) {
    if (rows.size() >= kMostGeneralisedRows || nonzeros > kMostGeneralisedNonzeros) break;
    // Three forms of one row (by the degree rows and y(A) = 1), the one with fewest terms:
    // x(delta(S)) + 2 y(A \ S) >= 2;  x(E(S)) <= y(S \ A);  x(E(T)) <= y(T) + y(T n A) - 1.
    long in_count = 0, pairs_in = 0, pairs_out = 0, crossing = 0;
    for (int i = 0; i < g.targets; ++i) {
      const long inside =
          std::count(f.in.begin() + g.first_point[i], f.in.begin() + g.first_point[i + 1], 1);
      const long outside = g.first_point[i + 1] - g.first_point[i] - inside;
      in_count += inside;
      pairs_in -= inside * inside, pairs_out -= outside * outside, crossing -= inside * outside;
    }
    const long out_count = n - in_count;
    pairs_in = (pairs_in + in_count * in_count) / 2;
    pairs_out = (pairs_out + out_count * out_count) / 2;
    crossing += in_count * out_count;
    const long a_points = g.first_point[f.a + 1] - g.first_point[f.a];
    const long sizes[3] = {crossing + a_points, pairs_in + in_count,
                           pairs_out + out_count + a_points};
    const int form = static_cast<int>(std::min_element(sizes, sizes + 3) - sizes);
    const auto in_a = [&](int p) { return g.target_of[p] == f.a; };
    milp::LazyRow row;
    if (form == 0) {
      row.terms = boundary(g, f.in);
      for (int p = g.first_point[f.a]; p < g.first_point[f.a + 1]; ++p)
        if (!f.in[p]) row.terms.push_back({p, 2.0});
      row.lower = 2.0;
      row.upper = milp::kInfinity;
    } else if (form == 1) {
      row.terms = inside_edges(g, f.in);
      for (int p = 0; p < n; ++p)
        if (f.in[p] && !in_a(p)) row.terms.push_back({p, -1.0});
      row.upper = 0.0;
    } else {
      std::vector<char> out(n);
      for (int p = 0; p < n; ++p) out[p] = static_cast<char>(!f.in[p]);
      row.terms = inside_edges(g, out);
      for (int p = 0; p < n; ++p)
        if (out[p]) row.terms.push_back({p, in_a(p) ? -2.0 : -1.0});
      row.upper = -1.0;
    }
    nonzeros += row.terms.size();
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace tspcn::seed_models
