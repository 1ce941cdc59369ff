// The paper's integer programs, built from an instance (internal):
//   T0  the exact model (assignment + MTZ, point variables, big-M distance cones), for export;
//   T1  phase one of the two-phase method (K points per circle, a generalised TSP);
//   the assignment model of the cutting-plane method (TSP on the circle centres).
// Target 0 plays the paper's circle 1 (the depot when there is one).
#pragma once

#include <cstddef>
#include <vector>

#include "seed_models/arc_model.hpp"
#include "tspcn/instance.hpp"

namespace tspcn::seed_models {

/// Subtour elimination: Miller-Tucker-Zemlin constraints in the model, or cuts added by
/// solve_with_subtour_cuts as violated.
enum class Subtours { mtz, cuts };

/// Whether the arcs at a circle are linked to the point it is visited at: a binary z_i_k per
/// candidate point (1: circle i is left from point k) and, for every other circle j, the arcs
/// between i and j in both directions that use point k summing to at most z_i_k. Without the
/// links the LP relaxation may visit a circle half at the point facing each neighbour and go to
/// and come back from that neighbour through the same point: with every subtour cut, an LP bound
/// of 236.5 on random40_s1 against 309.8 with the links (docs/paper-methods.md).
enum class PointLinks { none, linked };

/// More binaries than this and the T1 model is refused (building it would exhaust memory or
/// leave CBC no chance).
inline constexpr std::size_t kMaxT1Binaries = 2'000'000;

struct T1Model {
  ArcModel arcs;
  std::vector<std::vector<Point>> points;   ///< candidate points per target
  std::vector<int> tail_point;              ///< per arc variable: index of the point left from
  std::vector<std::vector<int>> pair_arcs;  ///< [i * N + j]: the arcs from circle i to j
  Subtours subtours = Subtours::cuts;
  /// With PointLinks::linked, per target and candidate point: the z_i_k variable (-1 for a
  /// target with one candidate); empty without links.
  std::vector<std::vector<int>> point_variable;
  /// A feasible solution: a nearest-neighbour tour over the centres with its best points.
  std::vector<double> start;
  std::vector<int> start_order;
};

/// Throws std::invalid_argument for arcs < 3, a 3D instance or a model over kMaxT1Binaries.
T1Model build_t1(const Instance& instance, int arcs, Subtours subtours,
                 PointLinks links = PointLinks::none);

/// For a visiting order (all targets), the candidate point per target that makes the shortest
/// closed tour (dynamic programming over the cycle): indexed by target.
std::vector<int> best_points_for_order(const T1Model& t1, const std::vector<int>& order);
/// The same over candidate points per target (`points[target]`).
std::vector<int> best_points_for_order(const std::vector<std::vector<Point>>& points,
                                       const std::vector<int>& order);

/// Nearest-neighbour order over the centres from target 0.
std::vector<int> nearest_neighbour_order(const Instance& instance);

/// The T1 solution (all variables, MTZ orders included) of an order with its best points.
std::vector<double> t1_solution(const T1Model& t1, std::vector<int> order);

/// The chosen point index per target of a T1 solution.
std::vector<int> chosen_points(const T1Model& t1, const std::vector<double>& values);

/// The assignment model on the centres (cost |c_i - c_j|), with a nearest-neighbour start.
struct CenterTspModel {
  ArcModel arcs;
  std::vector<double> start;
};
CenterTspModel build_center_tsp(const Instance& instance);

/// T0 with the convex big-M form |p_i - p_j| <= dis_ij + M (1 - p_ij), written as the cone
/// a^2 + b^2 - t^2 <= 0 with a = u_i - u_j, b = v_i - v_j, t = dis_ij + M (1 - p_ij) >= 0, and
/// M = max_ij |c_i - c_j| + r_i + r_j. Point-in-circle rows (u_i - x_i)^2 + (v_i - y_i)^2 <= r_i^2
/// likewise through offset variables. For 3D instances each point gets a third coordinate w.
milp::Model build_t0(const Instance& instance);

/// The big-M of T0.
double t0_big_m(const Instance& instance);

}  // namespace tspcn::seed_models
