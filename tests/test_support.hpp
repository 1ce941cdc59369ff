// Helpers shared by the tests: tiny instances built in code and paths to data files.
#pragma once

#include <algorithm>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "tspcn/fixed_order_optimizer.hpp"
#include "tspcn/instance.hpp"
#include "tspcn/shapes.hpp"

namespace tspcn::testing {

inline std::string data_path(const std::string& name) {
  return std::string(TSPCN_TEST_DATA) + "/" + name;
}
inline std::string shared_path(const std::string& name) {
  return std::string(TSPCN_SHARED_DIR) + "/" + name;
}

/// A disk (z = 0) or, with z != 0, a ball.
inline Target disk(Point c, double r) {
  return Target(c.z == 0.0 ? shapes::disk(c, r) : shapes::ball(c, r));
}
/// {x, y, z, r}: a braced list, evaluated left to right (random draws keep their order).
struct DiskRow {
  double x, y, z, r;
};
inline Target disk(DiskRow d) {
  return disk(Point{d.x, d.y, d.z}, d.r);
}
/// n random disks, no depot: centres uniform in [0, side]^2, radii uniform in [r_min, r_max]
/// (drawn x, y, r for each disk in turn from std::mt19937(seed)).
inline Instance random_disks(int n, unsigned seed, double side, double r_min, double r_max,
                             const std::string& name = "random disks") {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(0.0, side), radius(r_min, r_max);
  std::vector<Target> t;
  for (int i = 0; i < n; ++i) t.push_back(disk({coord(rng), coord(rng), 0.0, radius(rng)}));
  return Instance(t, 2, name);
}
/// A ball, also at z = 0.
inline Target ball(Point c, double r) {
  return Target(shapes::ball(c, r));
}

/// The center and radius of a disk or ball target (a point: its position, radius 0).
inline Point center(const Target& t) {
  Point c;
  double r;
  return t.shape().as_circle(c, r) ? c : t.anchor();
}
inline double radius(const Target& t) {
  Point c;
  double r;
  return t.shape().as_circle(c, r) ? r : 0.0;
}

/// Disks given as {x, y, r} rows, 2D, no depot.
inline Instance disks(const std::vector<std::vector<double>>& rows) {
  std::vector<Target> t;
  for (const auto& r : rows) t.push_back(testing::disk({r[0], r[1], 0.0}, r[2]));
  return Instance(t, 2, "test");
}

/// The shortest closed tour over every cyclic order (target 0 first, one direction), each
/// solved by the fixed-order optimizer: the reference the methods are tested against.
inline double brute_force(const Instance& inst) {
  std::vector<int> order(inst.size());
  std::iota(order.begin(), order.end(), 0);
  FixedOrderOptimizer opt(inst);
  double best = 1e300;
  do {
    if (order.size() > 2 && order[1] > order.back()) continue;  // each cycle once
    best = std::min(best, opt.solve(order).length);
  } while (std::next_permutation(order.begin() + 1, order.end()));
  return best;
}

/// The shortest open path over every order of the stops, from the fixed start (target 0) when
/// there is one to the fixed end when there is one, each solved as an explicit path by the
/// fixed-order optimizer's solve_path: the reference for open routes, which does not use the
/// route's cycle.
inline double brute_force_path(const Instance& inst) {
  std::vector<int> stops;
  int start = -1, end = -1;
  for (int i = 0; i < static_cast<int>(inst.size()); ++i) {
    if (inst[i].is_stop()) stops.push_back(i);
    if (inst[i].role == Target::Role::kStart) start = i;
    if (inst[i].role == Target::Role::kEnd) end = i;
  }
  FixedOrderOptimizer opt(inst);
  double best = 1e300;
  std::vector<int> path;
  do {
    path.clear();
    if (start >= 0) path.push_back(start);
    path.insert(path.end(), stops.begin(), stops.end());
    if (end >= 0) path.push_back(end);
    best = std::min(best, opt.solve_path(path).length);
  } while (std::next_permutation(stops.begin(), stops.end()));
  return best;
}

}  // namespace tspcn::testing
