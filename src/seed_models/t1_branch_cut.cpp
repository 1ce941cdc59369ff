#include "seed_models/t1_branch_cut.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "seed_models/t1_cuts.hpp"

namespace tspcn::seed_models {

std::size_t t1_branch_cut_binaries(const std::vector<std::vector<Point>>& points) {
  std::size_t total = 0, pairs = 0;
  for (const auto& p : points) {
    pairs += total * p.size();  // with every earlier target's points
    total += p.size();
  }
  return total + pairs;
}

T1BranchCutOutcome solve_t1_branch_and_cut(const std::vector<std::vector<Point>>& points,
                                           milp::BranchCutOptions options) {
  if (points.size() < 2) throw std::invalid_argument("T1 branch and cut needs two targets");
  for (const auto& p : points)
    if (p.empty()) throw std::invalid_argument("T1 branch and cut: a target without a point");
  const T1Graph g = t1_graph_of(points);
  milp::Model model;
  for (int p = 0; p < g.points; ++p) model.add_binary(fmt::format("y_{}", p), 0.0);
  // Two targets: the tour goes there and back along one edge.
  const double edge_upper = g.targets == 2 ? 2.0 : 1.0;
  const auto at = [&](int p) { return points[g.target_of[p]][p - g.first_point[g.target_of[p]]]; };
  for (int e = 0; e < g.edges(); ++e) {
    model.add_variable({fmt::format("x_{}_{}", g.end_a[e], g.end_b[e]), 0.0, edge_upper,
                        norm(at(g.end_a[e]) - at(g.end_b[e])), true});
  }
  for (int i = 0; i < g.targets; ++i) {
    milp::Constraint one{fmt::format("point_of_{}", i), {}, 1.0, 1.0};
    for (int p = g.first_point[i]; p < g.first_point[i + 1]; ++p) one.terms.push_back({p, 1.0});
    model.add_constraint(std::move(one));
  }
  for (int p = 0; p < g.points; ++p) {
    milp::Constraint degree{fmt::format("degree_{}", p), {{p, -2.0}}, 0.0, 0.0};
    for (int j = 0; j < g.targets; ++j)
      for (int e : g.to[static_cast<std::size_t>(p) * g.targets + j])
        degree.terms.push_back({g.x(e), 1.0});
    model.add_constraint(std::move(degree));
  }
  const bool three = g.targets >= 3;
  // Generalised subtour cuts at the root only: each round of them costs N(N - 1) maximum flows,
  // and below the root they did not pay (random40_s2: 12.6 s and 174 nodes, against 9.1-16.7 s
  // and 14-76 nodes when every node separates them; with the light-cut sets before, dense rows
  // in the tree slowed car_door_25 to 21 nodes and 1.7 GB in 60 s).
  const milp::Separator separator = [&g, three](const std::vector<double>& v, int depth) {
    std::vector<milp::LazyRow> rows = target_subtour_cuts(g, v);
    if (!rows.empty() || !three) return rows;  // subtours first: they decide feasibility
    rows = violated_links(g, v);
    for (auto& r : target_blossom_cuts(g, v)) rows.push_back(std::move(r));
    if (depth == 0)
      for (auto& r : generalised_subtour_cuts(g, v)) rows.push_back(std::move(r));
    return rows;
  };
  // Branch on the points first: once they are fixed, T1 is a TSP whose LP is tight.
  options.priorities.assign(model.variables().size(), 2);
  std::fill(options.priorities.begin(), options.priorities.begin() + g.points, 1);

  T1BranchCutOutcome out;
  out.binaries = model.binary_count();
  out.rows = model.constraints().size();
  out.cbc = milp::solve_with_branch_and_cut(model, separator, options);
  if (!out.cbc.has_solution) return out;
  const std::vector<double>& v = out.cbc.values;
  out.point.assign(g.targets, 0);
  for (int i = 0; i < g.targets; ++i)
    for (int p = g.first_point[i]; p < g.first_point[i + 1]; ++p)
      if (v[p] > 0.5) out.point[i] = p - g.first_point[i];
  // The tour: from target 0 along the chosen edges.
  std::vector<std::vector<int>> next(g.targets);
  for (int e = 0; e < g.edges(); ++e)
    if (v[g.x(e)] > 0.5) {
      const int a = g.target_of[g.end_a[e]], b = g.target_of[g.end_b[e]];
      next[a].push_back(b);
      next[b].push_back(a);
    }
  out.order = {0};
  std::vector<char> seen(g.targets, 0);
  seen[0] = 1;
  for (int at = 0; static_cast<int>(out.order.size()) < g.targets;) {
    int go = -1;
    for (int b : next[at])
      if (!seen[b]) go = b;
    if (go < 0) throw std::runtime_error("T1 branch and cut: CBC's solution is not one tour");
    seen[go] = 1;
    out.order.push_back(go);
    at = go;
  }
  return out;
}

}  // namespace tspcn::seed_models
