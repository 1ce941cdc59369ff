// The paper's methods: T1 against brute force over all orders and arc choices, T2 never worse
// than T1, cutting-plane tours against brute force on the centres, the T0 model against a known
// tour, the LP export read back by the cbc command-line solver.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>

#include "milp/lp_writer.hpp"
#include "seed_models/arc_points.hpp"
#include "seed_models/lp_subtour_cuts.hpp"
#include "seed_models/min_cut.hpp"
#include "seed_models/paper_models.hpp"
#include "seed_models/t1_order_search.hpp"
#include "test_support.hpp"
#include "tspcn/model_export.hpp"
#include "tspcn/solve.hpp"

namespace tspcn {
namespace {

using testing::disks;

// n random disks (radius 0 for some), optionally a depot first.
Instance random_instance(int n, unsigned seed, bool depot) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(0.0, 50.0), radius(0.5, 6.0);
  std::vector<Target> t;
  if (depot) t.push_back(Target::depot({25.0, 25.0, 0.0}));
  for (int i = 0; i < n; ++i) {
    const double r = (rng() % 5 == 0) ? 0.0 : radius(rng);
    t.push_back(tspcn::testing::disk({coord(rng), coord(rng), 0.0}, r));
  }
  return Instance(t, 2, "random");
}

// Shortest closed tour over one candidate point per target: every order, every choice.
double brute_force_t1(const Instance& inst, int arcs) {
  const int n = static_cast<int>(inst.size());
  std::vector<std::vector<Point>> pts;
  for (int i = 0; i < n; ++i) pts.push_back(seed_models::arc_midpoints(inst[i], arcs));
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  double best = INFINITY;
  do {
    std::vector<int> choice(n, 0);
    while (true) {
      double len = 0.0;
      for (int p = 0; p < n; ++p)
        len += distance(pts[order[p]][choice[order[p]]],
                        pts[order[(p + 1) % n]][choice[order[(p + 1) % n]]]);
      best = std::min(best, len);
      int i = 0;
      while (i < n && ++choice[i] == static_cast<int>(pts[i].size())) choice[i++] = 0;
      if (i == n) break;
    }
  } while (std::next_permutation(order.begin() + 1, order.end()));
  return best;
}

SolveOptions milp_options(const std::string& method, const std::string& formulation, int arcs) {
  SolveOptions o;
  o.method = method;
  o.time_limit = 0.0;  // no limit: the MILP is solved to optimality
  o.milp.arcs = arcs;
  o.milp.formulation = formulation;
  return o;
}

bool inside(const Target& t, Point p) {
  return distance(p, tspcn::testing::center(t)) <= tspcn::testing::radius(t) * (1 + 1e-12) + 1e-12;
}

TEST(ArcPoints, QuarterArcMidpointsAndSectorBoxes) {
  const Target t = tspcn::testing::disk({1.0, 2.0, 0.0}, 2.0);
  const auto p = seed_models::arc_midpoints(t, 4);
  ASSERT_EQ(p.size(), 4u);
  const double h = std::sqrt(2.0);
  EXPECT_NEAR(p[0].x, 1.0 + h, 1e-12);
  EXPECT_NEAR(p[0].y, 2.0 + h, 1e-12);
  EXPECT_NEAR(p[2].x, 1.0 - h, 1e-12);
  EXPECT_NEAR(p[3].y, 2.0 - h, 1e-12);
  const auto box = seed_models::sector_box(2.0, 4, 1);  // 90..180 degrees
  EXPECT_NEAR(box.x_min, -2.0, 1e-12);
  EXPECT_NEAR(box.x_max, 0.0, 1e-12);
  EXPECT_NEAR(box.y_min, 0.0, 1e-12);
  EXPECT_NEAR(box.y_max, 2.0, 1e-12);
  const auto third = seed_models::sector_box(1.0, 3, 0);  // 0..120 degrees: holds the top
  EXPECT_NEAR(third.x_min, -0.5, 1e-12);
  EXPECT_NEAR(third.y_max, 1.0, 1e-12);
  EXPECT_EQ(seed_models::arc_midpoints(Target::depot({0, 0, 0}), 4).size(), 1u);
}

TEST(MinCut, FindsTheLightCutBetweenTwoTriangles) {
  // Two triangles of weight-1 edges joined by one edge of weight 0.5.
  const int n = 6;
  std::vector<double> w(n * n, 0.0);
  auto edge = [&](int a, int b, double x) { w[a * n + b] = w[b * n + a] = x; };
  edge(0, 1, 1), edge(1, 2, 1), edge(0, 2, 1), edge(3, 4, 1), edge(4, 5, 1), edge(3, 5, 1);
  edge(2, 3, 0.5);
  const auto cuts = seed_models::light_cuts(w, n, 1.0);
  ASSERT_FALSE(cuts.empty());
  EXPECT_NEAR(cuts.back().weight, 0.5, 1e-12);
  EXPECT_EQ(cuts.back().side.size(), 3u);
  EXPECT_TRUE(seed_models::light_cuts(w, n, 0.5).empty());
}

TEST(TwoPhase, PhaseOneMatchesBruteForceOverOrdersAndArcs) {
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const int n = 3 + static_cast<int>(seed % 3);  // 3..5 targets
    const bool depot = seed % 2 == 0;
    const int arcs = seed % 4 == 0 ? 3 : 4;
    const Instance inst = random_instance(depot ? n - 1 : n, seed, depot);
    const double expected = brute_force_t1(inst, arcs);
    for (const char* formulation :
         {"mtz", "cuts", "cuts-nn", "linked", "branch-cut", "branch-cut-nn"}) {
      SCOPED_TRACE(::testing::Message() << "seed " << seed << " " << formulation);
      std::string name = formulation;
      const bool nn = name.size() > 3 && name.substr(name.size() - 3) == "-nn";
      if (nn) name.resize(name.size() - 3);
      SolveOptions o = milp_options("two-phase", name, arcs);
      o.milp.heuristic_start = !nn;
      const SolveResult r = solve(inst, o);
      ASSERT_GE(r.phases.size(), 2u);
      EXPECT_EQ(r.phases[0].status, "optimal");
      EXPECT_NEAR(r.phases[0].length, expected, 1e-7 * expected + 1e-9);
      // T2 and the free re-optimisation never lengthen the tour.
      EXPECT_LE(r.phases[1].length, r.phases[0].length + 1e-9);
      EXPECT_LE(r.tour.length, r.phases[1].length + 1e-9);
      std::vector<int> ids = r.tour.order;
      std::sort(ids.begin(), ids.end());
      for (int i = 0; i < static_cast<int>(inst.size()); ++i) ASSERT_EQ(ids[i], i);
      for (std::size_t k = 0; k < r.tour.order.size(); ++k)
        EXPECT_TRUE(inside(inst[r.tour.order[k]], r.tour.points[k]));
    }
  }
}

// Every row of the model holds at `x` (to 1e-9).
void expect_feasible(const milp::Model& model, const std::vector<double>& x) {
  ASSERT_EQ(x.size(), model.variables().size());
  for (std::size_t v = 0; v < x.size(); ++v) {
    EXPECT_GE(x[v], model.variables()[v].lower - 1e-9) << model.variables()[v].name;
    EXPECT_LE(x[v], model.variables()[v].upper + 1e-9) << model.variables()[v].name;
  }
  for (const milp::Constraint& c : model.constraints()) {
    double sum = 0.0;
    for (const milp::Term& t : c.terms) sum += t.coefficient * x[t.variable];
    EXPECT_GE(sum, c.lower - 1e-9) << c.name;
    EXPECT_LE(sum, c.upper + 1e-9) << c.name;
  }
}

TEST(TwoPhase, BranchAndCutAgreesWithTheCutsFormulationWhereItsOwnCutsAreActive) {
  // 10-12 targets, beyond brute force: the generalised subtour cuts, the blossoms and the
  // reduced-cost fixing of the root are all at work there; the T1 optimum must be the one that
  // the `cuts` formulation (plain CBC and subtour cuts, other code) proves.
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const int n = 9 + static_cast<int>(seed);
    SCOPED_TRACE(::testing::Message() << "seed " << seed << ", " << n << " targets");
    const Instance inst = random_instance(n, 300 + seed, seed == 2);
    const SolveResult cuts = solve(inst, milp_options("two-phase", "cuts", 4));
    const SolveResult branch_cut = solve(inst, milp_options("two-phase", "branch-cut", 4));
    ASSERT_EQ(cuts.phases[0].status, "optimal");
    ASSERT_EQ(branch_cut.phases[0].status, "optimal");
    EXPECT_NEAR(branch_cut.phases[0].length, cuts.phases[0].length, 1e-7 * cuts.phases[0].length);
  }
}

TEST(TwoPhase, BranchAndCutMatchesBruteForceOnLargerInstances) {
  // 6 and 7 targets (brute force over 5! and 6! orders times 4^n points), and two targets.
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const int n = seed <= 2 ? 6 : seed == 3 ? 7 : 2;
    SCOPED_TRACE(::testing::Message() << "seed " << seed << ", " << n << " targets");
    const Instance inst = random_instance(n, 200 + seed, false);
    for (const bool nn : {false, true}) {
      SolveOptions o = milp_options("two-phase", "branch-cut", 4);
      o.milp.heuristic_start = !nn;
      const SolveResult r = solve(inst, o);
      EXPECT_EQ(r.phases[0].status, "optimal");
      EXPECT_NEAR(r.phases[0].length, brute_force_t1(inst, 4), 1e-7 * r.phases[0].length);
    }
  }
}

TEST(TwoPhase, T1OrderSearchPricesOrdersExactlyAndNeverLengthens) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    const Instance inst = random_instance(12, 300 + seed, seed % 2 == 0);
    const seed_models::T1Model t1 = seed_models::build_t1(inst, 4, seed_models::Subtours::cuts);
    std::vector<int> order(inst.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin() + 1, order.end(), std::mt19937(seed));
    // The price is the tour of the order's best points.
    const std::vector<int> best = seed_models::best_points_for_order(t1, order);
    double length = 0.0;
    for (std::size_t k = 0; k < order.size(); ++k)
      length +=
          distance(t1.points[order[k]][best[order[k]]],
                   t1.points[order[(k + 1) % order.size()]][best[order[(k + 1) % order.size()]]]);
    EXPECT_NEAR(seed_models::t1_order_length(t1.points, order), length, 1e-9 * length);
    const std::vector<int> better = seed_models::improve_t1_order(t1.points, order, 0.0);
    std::vector<int> sorted = better;
    std::sort(sorted.begin(), sorted.end());
    for (int i = 0; i < static_cast<int>(sorted.size()); ++i) ASSERT_EQ(sorted[i], i);
    EXPECT_EQ(better[0], order[0]);
    EXPECT_LT(seed_models::t1_order_length(t1.points, better), length);  // a random order
    // A local optimum: searching again changes nothing.
    EXPECT_EQ(seed_models::improve_t1_order(t1.points, better, 0.0), better);
  }
}

TEST(TwoPhase, LinkedPointsGiveAStrongerLpBoundAndKeepTheTours) {
  int stronger = 0;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    const Instance inst = random_instance(10, 100 + seed, seed == 2);
    seed_models::T1Model plain = seed_models::build_t1(inst, 4, seed_models::Subtours::cuts);
    seed_models::T1Model linked = seed_models::build_t1(inst, 4, seed_models::Subtours::cuts,
                                                        seed_models::PointLinks::linked);
    // Every tour with its points is a solution of the linked model (z set to the chosen points).
    expect_feasible(linked.arcs.model, linked.start);
    std::vector<int> order(inst.size());
    std::iota(order.begin(), order.end(), 0);
    std::reverse(order.begin() + 1, order.end());
    expect_feasible(linked.arcs.model, seed_models::t1_solution(linked, order));
    EXPECT_EQ(seed_models::chosen_points(linked, seed_models::t1_solution(linked, order)),
              seed_models::best_points_for_order(linked, order));
    const double weak = seed_models::add_lp_subtour_cuts(plain.arcs, 0.0).bound;
    const double strong = seed_models::add_lp_subtour_cuts(linked.arcs, 0.0).bound;
    EXPECT_GE(strong, weak - 1e-7);
    stronger += strong > 1.01 * weak;
    // Both are bounds on T1's optimum, which the two formulations find alike.
    const SolveResult a = solve(inst, milp_options("two-phase", "cuts", 4));
    const SolveResult b = solve(inst, milp_options("two-phase", "linked", 4));
    ASSERT_EQ(a.phases[0].status, "optimal");
    ASSERT_EQ(b.phases[0].status, "optimal");
    EXPECT_NEAR(a.phases[0].length, b.phases[0].length, 1e-7 * a.phases[0].length);
    EXPECT_LE(strong, b.phases[0].length + 1e-6);
  }
  EXPECT_GE(stronger, 1);
}

TEST(TwoPhase, KeptSectorsHoldEveryPointInsideItsSectorBox) {
  const Instance inst = random_instance(6, 77, true);
  SolveOptions o = milp_options("two-phase", "cuts", 4);
  o.milp.free_points = false;
  const SolveResult r = solve(inst, o);
  ASSERT_EQ(r.phases.size(), 2u);
  EXPECT_NEAR(r.tour.length, r.phases[1].length, 1e-9);
  EXPECT_LT(r.phases[1].length, r.phases[0].length);  // the points did move
  for (std::size_t k = 0; k < r.tour.order.size(); ++k) {
    const Target& t = inst[r.tour.order[k]];
    const Point p = r.tour.points[k];
    EXPECT_TRUE(inside(t, p));
    if (tspcn::testing::radius(t) == 0.0) continue;
    // Inside the box of at least one sector: that of the arc T1 chose.
    bool in_some = false;
    for (int a = 0; a < 4; ++a) {
      const auto b = seed_models::sector_box(tspcn::testing::radius(t), 4, a);
      const Point d = p - tspcn::testing::center(t);
      in_some |= d.x >= b.x_min - 1e-9 && d.x <= b.x_max + 1e-9 && d.y >= b.y_min - 1e-9 &&
                 d.y <= b.y_max + 1e-9;
    }
    EXPECT_TRUE(in_some);
  }
}

TEST(TwoPhase, RejectsBadInput) {
  const Instance inst = random_instance(4, 3, false);
  EXPECT_THROW(solve(inst, milp_options("two-phase", "cuts", 2)), std::invalid_argument);
  EXPECT_THROW(solve(inst, milp_options("two-phase", "dfj", 4)), std::invalid_argument);
  const Instance balls({tspcn::testing::ball({0, 0, 0}, 1), tspcn::testing::ball({5, 0, 3}, 1),
                        tspcn::testing::ball({0, 5, 1}, 1)},
                       3, "balls");
  EXPECT_THROW(solve(balls, milp_options("two-phase", "cuts", 4)), std::invalid_argument);
  std::vector<std::vector<double>> grid;
  for (int i = 0; i < 200; ++i) grid.push_back({3.0 * (i % 20), 3.0 * (i / 20), 1.0});
  EXPECT_THROW(seed_models::build_t1(disks(grid), 8, seed_models::Subtours::cuts),
               std::invalid_argument);  // 200 * 199 * 64 binaries
}

TEST(TwoPhase, OneAndTwoTargets) {
  const SolveResult one = solve(disks({{3, 4, 1}}), milp_options("two-phase", "mtz", 4));
  EXPECT_EQ(one.tour.length, 0.0);
  const SolveResult two =
      solve(disks({{0, 0, 1}, {10, 0, 1}}), milp_options("two-phase", "mtz", 4));
  // T1: the facing midpoints at 45/135 degrees... then free points close the gap to 2 * 8.
  EXPECT_NEAR(two.tour.length, 16.0, 1e-6);
}

// Shortest tour through the centres: every order.
double brute_force_center_tsp(const Instance& inst) {
  const int n = static_cast<int>(inst.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  double best = INFINITY;
  do {
    double len = 0.0;
    for (int p = 0; p < n; ++p)
      len += distance(inst[order[p]].anchor(), inst[order[(p + 1) % n]].anchor());
    best = std::min(best, len);
  } while (std::next_permutation(order.begin() + 1, order.end()));
  return best;
}

TEST(CuttingPlane, OneTourThroughTheCentresAsShortAsBruteForce) {
  for (unsigned seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE(seed);
    const Instance inst = random_instance(6 + seed % 3, 100 + seed, seed % 2 == 1);
    const SolveResult r = solve(inst, milp_options("cutting-plane", "cuts", 4));
    ASSERT_EQ(r.phases.size(), 2u);
    EXPECT_EQ(r.phases[0].status, "optimal");
    EXPECT_NEAR(r.phases[0].length, brute_force_center_tsp(inst), 1e-7);
    std::vector<int> ids = r.tour.order;
    std::sort(ids.begin(), ids.end());
    for (int i = 0; i < static_cast<int>(inst.size()); ++i) ASSERT_EQ(ids[i], i);
    EXPECT_LE(r.tour.length, r.phases[0].length + 1e-9);
    EXPECT_NEAR(r.tour.length, r.phases[1].length, 1e-9);
  }
}

// Value of each linear row and quadratic row of a model at x.
bool feasible(const milp::Model& m, const std::vector<double>& x, double tol) {
  for (const auto& c : m.constraints()) {
    double a = 0.0;
    for (const auto& t : c.terms) a += t.coefficient * x[t.variable];
    if (a < c.lower - tol || a > c.upper + tol) return false;
  }
  for (const auto& q : m.quadratics()) {
    double a = 0.0;
    for (const auto& t : q.linear) a += t.coefficient * x[t.variable];
    for (const auto& t : q.squares) a += t.coefficient * x[t.variable] * x[t.variable];
    if (a > q.upper + tol) return false;
  }
  for (std::size_t j = 0; j < x.size(); ++j)
    if (x[j] < m.variables()[j].lower - tol || x[j] > m.variables()[j].upper + tol) return false;
  return true;
}

// A full T0 solution for a tour: arcs, MTZ orders, points, offsets, distances, cone variables.
std::vector<double> t0_solution(const milp::Model& m, const Instance& inst, const Tour& tour) {
  std::vector<double> x(m.variables().size(), 0.0);
  auto set = [&](const std::string& name, double v) {
    for (std::size_t j = 0; j < x.size(); ++j)
      if (m.variables()[j].name == name) return void(x[j] = v);
    FAIL() << "no variable " << name;
  };
  const int n = static_cast<int>(tour.order.size());
  std::vector<Point> at(n);
  std::vector<int> pos(n);
  for (int k = 0; k < n; ++k) at[tour.order[k]] = tour.points[k], pos[tour.order[k]] = k;
  const int shift = pos[0];
  for (int i = 0; i < n; ++i) {
    set("u_" + std::to_string(i), at[i].x);
    set("v_" + std::to_string(i), at[i].y);
    set("e_" + std::to_string(i), at[i].x - tspcn::testing::center(inst[i]).x);
    set("f_" + std::to_string(i), at[i].y - tspcn::testing::center(inst[i]).y);
    if (i > 0 && n >= 3) set("seq_" + std::to_string(i), (pos[i] - shift + n) % n);
  }
  const double big_m = seed_models::t0_big_m(inst);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      const std::string s = std::to_string(i) + "_" + std::to_string(j);
      const bool used = tour.order[(pos[i] + 1) % n] == j;
      const double d = used ? distance(at[i], at[j]) : 0.0;
      set("p_" + s, used);
      set("dis_" + s, d);
      set("t_" + s, d + big_m * (1 - used));
      set("a_" + s, at[i].x - at[j].x);
      set("b_" + s, at[i].y - at[j].y);
    }
  return x;
}

TEST(ModelT0, AKnownTourIsFeasibleWithItsLengthAsObjectiveAndSubtoursAreNot) {
  const Instance inst = disks({{0, 0, 1}, {10, 0, 2}, {10, 10, 1}, {0, 10, 0}});
  SolveOptions o;
  o.max_iterations = 10;
  const SolveResult best = solve(inst, o);  // 4 targets: enumerated, proven optimal
  const milp::Model m = seed_models::build_t0(inst);
  const std::vector<double> x = t0_solution(m, inst, best.tour);
  EXPECT_TRUE(feasible(m, x, 1e-9));
  double objective = 0.0;
  for (std::size_t j = 0; j < x.size(); ++j) objective += m.variables()[j].objective * x[j];
  EXPECT_NEAR(objective, best.tour.length, 1e-9);
  // Two 2-cycles (0-1, 2-3) satisfy the assignment rows but no MTZ orders.
  Tour cycles;
  cycles.order = {0, 1, 2, 3};
  cycles.points = {tspcn::testing::center(inst[0]), tspcn::testing::center(inst[1]),
                   tspcn::testing::center(inst[2]), tspcn::testing::center(inst[3])};
  std::vector<double> y = t0_solution(m, inst, cycles);
  for (std::size_t j = 0; j < y.size(); ++j) {
    const std::string& name = m.variables()[j].name;
    if (name.rfind("p_", 0) == 0)
      y[j] = name == "p_0_1" || name == "p_1_0" || name == "p_2_3" || name == "p_3_2";
  }
  EXPECT_FALSE(feasible(m, y, 1e-9));
}

TEST(ModelExport, LpFileHasTheConeRowsOfT0) {
  const Instance inst = disks({{0, 0, 1}, {10, 0, 2}, {10, 10, 1}});
  std::ostringstream out;
  export_model(out, inst, "t0");
  const std::string lp = out.str();
  EXPECT_NE(lp.find("Minimize"), std::string::npos);
  EXPECT_NE(lp.find("cone_0_1: [ a_0_1 ^2 + b_0_1 ^2 - t_0_1 ^2 ] <= 0"), std::string::npos) << lp;
  EXPECT_NE(lp.find("disk_1: [ e_1 ^2 + f_1 ^2 ] <= 4"), std::string::npos);
  EXPECT_NE(lp.find("Binaries"), std::string::npos);
  EXPECT_THROW(export_model(out, inst, "t9"), std::invalid_argument);
  EXPECT_THROW(export_model(out, inst, "t1", 2), std::invalid_argument);
}

// Optimal objective reported by the cbc program for an LP file.
double cbc_objective(const std::string& lp_path) {
  const std::string solution = lp_path + ".sol";
  const std::string cmd = std::string(TSPCN_CBC_EXECUTABLE) + " " + lp_path + " solve solu " +
                          solution + " > " + lp_path + ".log 2>&1";
  if (std::system(cmd.c_str()) != 0) return NAN;
  std::ifstream in(solution);
  std::string first;
  std::getline(in, first);  // "Optimal - objective value 123.45"
  const auto at = first.find("objective value");
  if (first.rfind("Optimal", 0) != 0 || at == std::string::npos) return NAN;
  return std::stod(first.substr(at + 15));
}

TEST(ModelExport, CbcCommandLineSolvesTheExportedT1ToTheInternalOptimum) {
  for (unsigned seed : {5u, 6u}) {
    const Instance inst = random_instance(5, seed, seed == 6);
    const std::string path = ::testing::TempDir() + "t1_" + std::to_string(seed) + ".lp";
    {
      std::ofstream out(path);
      export_model(out, inst, "t1", 4);
    }
    SolveOptions o = milp_options("two-phase", "mtz", 4);
    const SolveResult r = solve(inst, o);
    EXPECT_NEAR(cbc_objective(path), r.phases[0].length, 1e-6 * r.phases[0].length);
  }
}

}  // namespace
}  // namespace tspcn
