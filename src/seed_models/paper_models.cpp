#include "seed_models/paper_models.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>

#include "seed_models/arc_points.hpp"
#include "seed_models/circle.hpp"

namespace tspcn::seed_models {
namespace {

// Miller-Tucker-Zemlin: seq_i in [1, N-1] for i != 0 and
// seq_i - seq_j + N sum(arcs i -> j) <= N - 1 for i, j != 0.
void add_mtz(ArcModel& arcs, const std::vector<std::vector<int>>& pair_arcs) {
  const int n = arcs.targets;
  if (n < 3) return;
  std::vector<int> seq(n, -1);
  for (int i = 1; i < n; ++i)
    seq[i] = arcs.model.add_variable({fmt::format("seq_{}", i), 1.0, n - 1.0, 0.0, false});
  arcs.pad();
  for (int i = 1; i < n; ++i)
    for (int j = 1; j < n; ++j) {
      if (i == j) continue;
      milp::Constraint c{fmt::format("mtz_{}_{}", i, j),
                         {{seq[i], 1.0}, {seq[j], -1.0}},
                         -milp::kInfinity,
                         n - 1.0};
      for (int v : pair_arcs[i * n + j]) c.terms.push_back({v, static_cast<double>(n)});
      arcs.model.add_constraint(std::move(c));
    }
}

// seq values of a tour for the MTZ variables (appended after the arc variables).
void start_mtz(std::vector<double>& start, const std::vector<int>& order) {
  const int n = static_cast<int>(order.size());
  if (n < 3) return;
  std::vector<double> seq(n, 0.0);
  for (int p = 0; p < n; ++p) seq[order[p]] = p;
  for (int i = 1; i < n; ++i) start.push_back(seq[i]);
}

// z_i_k = (arcs out of point k of circle i); for every other circle j:
// (arcs i -> j out of point k) + (arcs j -> i into point k) <= z_i_k.
void add_point_links(T1Model& t1, const std::vector<std::vector<std::vector<int>>>& into,
                     const std::vector<std::vector<std::vector<int>>>& out_of) {
  const int n = t1.arcs.targets;
  auto& model = t1.arcs.model;
  t1.point_variable.assign(n, {});
  for (int i = 0; i < n; ++i) {
    t1.point_variable[i].assign(t1.points[i].size(), -1);
    if (t1.points[i].size() < 2) continue;
    for (std::size_t k = 0; k < t1.points[i].size(); ++k) {
      const int z = model.add_binary(fmt::format("z_{}_{}", i, k), 0.0);
      t1.point_variable[i][k] = z;
      milp::Constraint define{fmt::format("point_{}_{}", i, k), {{z, 1.0}}, 0.0, 0.0};
      for (int v : out_of[i][k]) define.terms.push_back({v, -1.0});
      model.add_constraint(std::move(define));
    }
  }
  t1.arcs.pad();
  for (int i = 0; i < n; ++i) {
    if (t1.points[i].size() < 2) continue;
    for (std::size_t k = 0; k < t1.points[i].size(); ++k) {
      // The arcs at point k, by the other circle they lead to or come from.
      std::vector<milp::Constraint> link(n);
      for (int v : out_of[i][k]) link[t1.arcs.head[v]].terms.push_back({v, 1.0});
      for (int v : into[i][k]) link[t1.arcs.tail[v]].terms.push_back({v, 1.0});
      for (int j = 0; j < n; ++j) {
        if (j == i) continue;
        link[j].name = fmt::format("link_{}_{}_{}", i, j, k);
        link[j].terms.push_back({t1.point_variable[i][k], -1.0});
        link[j].upper = 0.0;
        model.add_constraint(std::move(link[j]));
      }
    }
  }
}

}  // namespace

std::vector<int> nearest_neighbour_order(const Instance& instance) {
  const int n = static_cast<int>(instance.size());
  std::vector<char> used(n, 0);
  std::vector<int> order{0};
  used[0] = 1;
  while (static_cast<int>(order.size()) < n) {
    const Point at = circle(instance[order.back()]).center;
    int best = -1;
    double best_gap = std::numeric_limits<double>::infinity();
    for (int j = 0; j < n; ++j)
      if (!used[j] && distance(at, circle(instance[j]).center) < best_gap)
        best_gap = distance(at, circle(instance[j]).center), best = j;
    used[best] = 1;
    order.push_back(best);
  }
  return order;
}

T1Model build_t1(const Instance& instance, int arcs, Subtours subtours, PointLinks links) {
  if (arcs < 3)
    throw std::invalid_argument("--arcs must be at least 3 (got " + std::to_string(arcs) + ")");
  if (instance.dimension() != 2)
    throw std::invalid_argument("model T1 is defined for circles (2D instances) only");
  const int n = static_cast<int>(instance.size());
  T1Model t1;
  t1.arcs.targets = n;
  for (int i = 0; i < n; ++i) t1.points.push_back(arc_midpoints(instance[i], arcs));
  std::size_t binaries = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j) binaries += t1.points[i].size() * t1.points[j].size();
  if (binaries > kMaxT1Binaries)
    throw std::invalid_argument(fmt::format(
        "model T1 would have {} binaries (more than {}): use fewer --arcs, the cutting-plane or "
        "the heuristic method",
        binaries, kMaxT1Binaries));
  // x_i_j_k_l: from point k of circle i to point l of circle j.
  std::vector<std::vector<int>> pair_arcs(static_cast<std::size_t>(n) * n);
  std::vector<std::vector<std::vector<int>>> into(n), out_of(n);  // per circle, per point
  for (int i = 0; i < n; ++i) {
    into[i].resize(t1.points[i].size());
    out_of[i].resize(t1.points[i].size());
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      for (std::size_t k = 0; k < t1.points[i].size(); ++k)
        for (std::size_t l = 0; l < t1.points[j].size(); ++l) {
          const double cost = norm(t1.points[i][k] - t1.points[j][l]);
          const int v = t1.arcs.add_arc(fmt::format("x_{}_{}_{}_{}", i, j, k, l), cost, i, j);
          t1.tail_point.resize(v + 1, -1);
          t1.tail_point[v] = static_cast<int>(k);
          pair_arcs[i * n + j].push_back(v);
          out_of[i][k].push_back(v);
          into[j][l].push_back(v);
        }
    }
  auto& model = t1.arcs.model;
  for (int i = 0; i < n; ++i) {
    milp::Constraint leave{fmt::format("leave_{}", i), {}, 1.0, 1.0};
    milp::Constraint enter{fmt::format("enter_{}", i), {}, 1.0, 1.0};
    for (std::size_t k = 0; k < t1.points[i].size(); ++k) {
      for (int v : out_of[i][k]) leave.terms.push_back({v, 1.0});
      for (int v : into[i][k]) enter.terms.push_back({v, 1.0});
    }
    model.add_constraint(std::move(leave));
    model.add_constraint(std::move(enter));
  }
  // Flow conservation: a circle is left from the point it was entered at.
  for (int i = 0; i < n; ++i) {
    if (t1.points[i].size() < 2) continue;
    for (std::size_t k = 0; k < t1.points[i].size(); ++k) {
      milp::Constraint flow{fmt::format("flow_{}_{}", i, k), {}, 0.0, 0.0};
      for (int v : into[i][k]) flow.terms.push_back({v, 1.0});
      for (int v : out_of[i][k]) flow.terms.push_back({v, -1.0});
      model.add_constraint(std::move(flow));
    }
  }
  // Not both i -> j and j -> i (except for two targets, whose tour is i -> j -> i).
  if (n > 2)
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        milp::Constraint c{fmt::format("pair_{}_{}", i, j), {}, -milp::kInfinity, 1.0};
        for (int v : pair_arcs[i * n + j]) c.terms.push_back({v, 1.0});
        for (int v : pair_arcs[j * n + i]) c.terms.push_back({v, 1.0});
        model.add_constraint(std::move(c));
      }
  if (links == PointLinks::linked) add_point_links(t1, into, out_of);
  if (subtours == Subtours::mtz) add_mtz(t1.arcs, pair_arcs);
  t1.arcs.pad();

  t1.subtours = subtours;
  t1.pair_arcs = std::move(pair_arcs);
  t1.start_order = nearest_neighbour_order(instance);
  t1.start = t1_solution(t1, t1.start_order);
  return t1;
}

std::vector<int> best_points_for_order(const T1Model& t1, const std::vector<int>& order) {
  return best_points_for_order(t1.points, order);
}

std::vector<int> best_points_for_order(const std::vector<std::vector<Point>>& points,
                                       const std::vector<int>& order) {
  const int m = static_cast<int>(order.size());
  std::vector<int> best_choice(points.size(), 0);
  if (m < 2) return best_choice;
  auto d = [&](int p, int k, int q, int l) {
    return norm(points[order[p]][k] - points[order[q]][l]);
  };
  double best = std::numeric_limits<double>::infinity();
  const int first_count = static_cast<int>(points[order[0]].size());
  for (int s = 0; s < first_count; ++s) {
    // cost[p][l]: shortest path from point s of order[0] to point l of order[p]; from[p][l] the
    // point of order[p-1] it came from.
    std::vector<std::vector<double>> cost(m);
    std::vector<std::vector<int>> from(m);
    cost[0].assign(first_count, std::numeric_limits<double>::infinity());
    cost[0][s] = 0.0;
    from[0].assign(first_count, -1);
    for (int p = 1; p < m; ++p) {
      const int count = static_cast<int>(points[order[p]].size());
      cost[p].assign(count, std::numeric_limits<double>::infinity());
      from[p].assign(count, -1);
      for (int l = 0; l < count; ++l)
        for (std::size_t k = 0; k < cost[p - 1].size(); ++k) {
          const double c = cost[p - 1][k] + d(p - 1, static_cast<int>(k), p, l);
          if (c < cost[p][l]) cost[p][l] = c, from[p][l] = static_cast<int>(k);
        }
    }
    for (std::size_t l = 0; l < cost[m - 1].size(); ++l) {
      const double total = cost[m - 1][l] + d(m - 1, static_cast<int>(l), 0, s);
      if (total < best) {
        best = total;
        int k = static_cast<int>(l);
        for (int p = m - 1; p >= 0; --p) {
          best_choice[order[p]] = p == 0 ? s : k;
          if (p > 0) k = from[p][k];
        }
      }
    }
  }
  return best_choice;
}

std::vector<double> t1_solution(const T1Model& t1, std::vector<int> order) {
  const int n = t1.arcs.targets;
  std::rotate(order.begin(), std::find(order.begin(), order.end(), 0), order.end());
  const std::vector<int> point = best_points_for_order(t1, order);
  std::vector<double> x(t1.arcs.model.variables().size(), 0.0);
  if (n < 2) return x;
  for (int p = 0; p < n; ++p) {
    const int i = order[p], j = order[(p + 1) % n];
    // The arcs of a pair were added point of i major, point of j minor.
    const std::size_t within = point[i] * t1.points[j].size() + point[j];
    x[t1.pair_arcs[i * n + j][within]] = 1.0;
  }
  for (int i = 0; i < static_cast<int>(t1.point_variable.size()); ++i)
    for (std::size_t k = 0; k < t1.point_variable[i].size(); ++k)
      if (t1.point_variable[i][k] >= 0)
        x[t1.point_variable[i][k]] = static_cast<int>(k) == point[i] ? 1.0 : 0.0;
  if (t1.subtours == Subtours::mtz) {
    std::vector<double> seq;
    start_mtz(seq, order);  // the seq variables are the last ones added
    std::copy(seq.begin(), seq.end(), x.end() - seq.size());
  }
  return x;
}

std::vector<int> chosen_points(const T1Model& t1, const std::vector<double>& values) {
  std::vector<int> point(t1.arcs.targets, 0);
  for (std::size_t v = 0; v < t1.tail_point.size() && v < values.size(); ++v)
    if (t1.arcs.tail[v] >= 0 && values[v] > 0.5) point[t1.arcs.tail[v]] = t1.tail_point[v];
  return point;
}

CenterTspModel build_center_tsp(const Instance& instance) {
  const int n = static_cast<int>(instance.size());
  CenterTspModel m;
  m.arcs.targets = n;
  std::vector<int> arc(static_cast<std::size_t>(n) * n, -1);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j)
        arc[i * n + j] =
            m.arcs.add_arc(fmt::format("x_{}_{}", i, j),
                           norm(circle(instance[i]).center - circle(instance[j]).center), i, j);
  for (int i = 0; i < n; ++i) {
    milp::Constraint out{fmt::format("leave_{}", i), {}, 1.0, 1.0};
    milp::Constraint in{fmt::format("enter_{}", i), {}, 1.0, 1.0};
    for (int j = 0; j < n; ++j)
      if (i != j) {
        out.terms.push_back({arc[i * n + j], 1.0});
        in.terms.push_back({arc[j * n + i], 1.0});
      }
    m.arcs.model.add_constraint(std::move(out));
    m.arcs.model.add_constraint(std::move(in));
  }
  m.start.assign(m.arcs.model.variables().size(), 0.0);
  if (n >= 2) {
    const std::vector<int> order = nearest_neighbour_order(instance);
    for (int p = 0; p < n; ++p) m.start[arc[order[p] * n + order[(p + 1) % n]]] = 1.0;
  }
  return m;
}

double t0_big_m(const Instance& instance) {
  double m = 0.0;
  for (std::size_t i = 0; i < instance.size(); ++i)
    for (std::size_t j = 0; j < instance.size(); ++j)
      m = std::max(m, norm(circle(instance[i]).center - circle(instance[j]).center) +
                          circle(instance[i]).radius + circle(instance[j]).radius);
  return m;
}

milp::Model build_t0(const Instance& instance) {
  const int n = static_cast<int>(instance.size());
  const int dim = instance.dimension();
  const double big_m = t0_big_m(instance);
  ArcModel arcs;
  arcs.targets = n;
  std::vector<std::vector<int>> pair_arcs(static_cast<std::size_t>(n) * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j)
        pair_arcs[i * n + j].push_back(arcs.add_arc(fmt::format("p_{}_{}", i, j), 0.0, i, j));
  milp::Model& model = arcs.model;
  for (int i = 0; i < n; ++i) {
    milp::Constraint out{fmt::format("leave_{}", i), {}, 1.0, 1.0};
    milp::Constraint in{fmt::format("enter_{}", i), {}, 1.0, 1.0};
    for (int j = 0; j < n; ++j)
      if (i != j) {
        out.terms.push_back({pair_arcs[i * n + j][0], 1.0});
        in.terms.push_back({pair_arcs[j * n + i][0], 1.0});
      }
    model.add_constraint(std::move(out));
    model.add_constraint(std::move(in));
  }
  add_mtz(arcs, pair_arcs);
  // Points: coordinates (u, v[, w]) and their offsets from the centre inside the circle.
  const char* axis_name[3] = {"u", "v", "w"};
  const char* offset_name[3] = {"e", "f", "g"};
  std::vector<std::array<int, 3>> coord(n);
  for (int i = 0; i < n; ++i) {
    const Circle t = circle(instance[i]);
    const double c[3] = {t.center.x, t.center.y, t.center.z};
    milp::QuadraticConstraint disk{fmt::format("disk_{}", i), {}, {}, t.radius * t.radius};
    for (int d = 0; d < dim; ++d) {
      coord[i][d] = model.add_variable(
          {fmt::format("{}_{}", axis_name[d], i), c[d] - t.radius, c[d] + t.radius, 0.0, false});
      const int off = model.add_variable(
          {fmt::format("{}_{}", offset_name[d], i), -milp::kInfinity, milp::kInfinity, 0.0, false});
      model.add_constraint({fmt::format("{}def_{}", offset_name[d], i),
                            {{off, 1.0}, {coord[i][d], -1.0}},
                            -c[d],
                            -c[d]});
      disk.squares.push_back({off, 1.0});
    }
    if (t.radius > 0.0) model.add_quadratic(std::move(disk));
  }
  // Distances: dis_ij >= |p_i - p_j| when p_ij = 1.
  const char* diff_name[3] = {"a", "b", "h"};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      const int dis =
          model.add_variable({fmt::format("dis_{}_{}", i, j), 0.0, milp::kInfinity, 1.0, false});
      const int t =
          model.add_variable({fmt::format("t_{}_{}", i, j), 0.0, milp::kInfinity, 0.0, false});
      // t_ij = dis_ij + M (1 - p_ij)
      model.add_constraint({fmt::format("tdef_{}_{}", i, j),
                            {{t, 1.0}, {dis, -1.0}, {pair_arcs[i * n + j][0], big_m}},
                            big_m,
                            big_m});
      milp::QuadraticConstraint cone{fmt::format("cone_{}_{}", i, j), {}, {}, 0.0};
      for (int d = 0; d < dim; ++d) {
        const int diff = model.add_variable({fmt::format("{}_{}_{}", diff_name[d], i, j),
                                             -milp::kInfinity, milp::kInfinity, 0.0, false});
        model.add_constraint({fmt::format("{}def_{}_{}", diff_name[d], i, j),
                              {{diff, 1.0}, {coord[i][d], -1.0}, {coord[j][d], 1.0}},
                              0.0,
                              0.0});
        cone.squares.push_back({diff, 1.0});
      }
      cone.squares.push_back({t, -1.0});
      model.add_quadratic(std::move(cone));
    }
  return model;
}

}  // namespace tspcn::seed_models
