// Time windows, service times and a horizon: the fleet search against brute force over every
// assignment and order on tiny instances (point targets, whose times are fixed by the order; and
// small disks), a plan that must wait, and infeasible problems reported as such.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "every_assignment.hpp"
#include "tspcn/fixed_order_optimizer.hpp"
#include "tspcn/shapes.hpp"
#include "tspcn/solve.hpp"

namespace tspcn {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// When each stop of a route (depot first, as a closed Tour's order) begins service, computed
// here from the problem's rule; the last entry is the time the route is back at the depot.
std::vector<double> schedule(const Timing& timing, const std::vector<int>& order,
                             const std::vector<Point>& points) {
  std::vector<double> begins;
  double t = 0.0;
  Point at = points[0];  // the depot
  for (std::size_t k = 1; k < order.size(); ++k) {
    t += distance(at, points[k]) / timing.speed;
    t = std::max(t, timing.earliest[order[k]]);
    begins.push_back(t);
    t += timing.service[order[k]];
    at = points[k];
  }
  begins.push_back(t + distance(at, points[0]) / timing.speed);
  return begins;
}

bool on_time(const Timing& timing, const std::vector<int>& order,
             const std::vector<Point>& points) {
  const std::vector<double> b = schedule(timing, order, points);
  for (std::size_t k = 1; k < order.size(); ++k)
    if (b[k - 1] > timing.latest[order[k]] + 1e-6) return false;
  return b.back() <= timing.horizon + 1e-6;
}

// The shortest route on time through the chosen stops (sorted), over every order, each at its
// shortest points; infinity when no order is on time.
double best_route(const Instance& inst, const Timing& timing, std::vector<int> chosen) {
  FixedOrderOptimizer opt(inst);
  double best = kInf;
  do {
    std::vector<int> order{0};
    order.insert(order.end(), chosen.begin(), chosen.end());
    const OrderOptimum o = opt.solve(order);
    if (on_time(timing, order, o.points)) best = std::min(best, o.length);
  } while (std::next_permutation(chosen.begin(), chosen.end()));
  return best;
}

// The best objective over every assignment of the stops to at most k routes; infinity when no
// plan is on time.
double brute_force(const Instance& inst, const FleetOptions& fleet) {
  return testing_fleet::best_over_assignments(inst, fleet, [&](std::vector<int> chosen) {
    return best_route(inst, fleet.timing, std::move(chosen));
  });
}

// Six targets around a depot, points or small disks; windows around the times of a random plan
// of k routes (so that some plan is on time), some targets without one; service times 1 to 3.
struct Tiny {
  Instance instance;
  Timing timing;
};

Tiny tiny(std::uint32_t seed, int k, double radius) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 100.0), unit(0.0, 1.0);
  std::vector<Target> targets{Target::depot({50, 50, 0})};
  for (int i = 0; i < 6; ++i) {
    const Point c{u(rng), u(rng), 0};
    targets.push_back(radius > 0.0 ? Target::disk(c, radius) : Target(shapes::point(c)));
  }
  Tiny t{Instance(std::move(targets), 2, "tiny-timed"), Timing{}};
  Timing& timing = t.timing;
  timing.speed = 2.0;
  const std::size_t n = t.instance.size();
  timing.earliest.assign(n, 0.0);
  timing.latest.assign(n, kInf);
  timing.service.assign(n, 0.0);
  std::vector<int> order{1, 2, 3, 4, 5, 6};
  std::shuffle(order.begin(), order.end(), rng);
  for (int r = 0; r < k; ++r) {
    double time = 0.0;
    Point at = t.instance[0].anchor();
    for (std::size_t i = r * order.size() / k; i < (r + 1) * order.size() / k; ++i) {
      const int id = order[i];
      const Point p = t.instance[id].anchor();
      time += distance(at, p) / timing.speed;
      timing.service[id] = 1.0 + 2.0 * unit(rng);
      if (unit(rng) < 0.8) {  // a window around the plan's time, opening up to 30 before it
        const double width = 10.0 + 40.0 * unit(rng);
        timing.earliest[id] = std::max(0.0, time - 30.0 * unit(rng));
        timing.latest[id] = std::max(timing.earliest[id] + width, time) + 1e-3;
      }
      time = std::max(time, timing.earliest[id]) + timing.service[id];
      at = p;
    }
  }
  return t;
}

SolveResult solve_timed(const Instance& inst, const FleetOptions& fleet, long iterations = 200) {
  SolveOptions o;
  o.fleet = fleet;
  o.max_iterations = iterations;
  o.time_limit = 0.0;
  return solve(inst, o);
}

// Every route on time by the problem's rule, its begin times those reported, every target once.
void expect_on_time(const Instance& inst, const FleetOptions& fleet, const SolveResult& r) {
  std::vector<int> seen(inst.size(), 0);
  ASSERT_EQ(r.begins.size(), r.routes.size());
  for (std::size_t k = 0; k < r.routes.size(); ++k) {
    const Tour& t = r.routes[k];
    ASSERT_EQ(t.order.front(), 0);
    for (std::size_t i = 1; i < t.order.size(); ++i) ++seen[t.order[i]];
    for (std::size_t i = 0; i < t.order.size(); ++i)
      EXPECT_LE(inst[t.order[i]].distance_to(t.points[i]), 1e-9);
    EXPECT_TRUE(on_time(fleet.timing, t.order, t.points)) << "route " << k;
    const std::vector<double> b = schedule(fleet.timing, t.order, t.points);
    ASSERT_EQ(r.begins[k].size(), t.order.size());
    for (std::size_t i = 1; i < t.order.size(); ++i)
      EXPECT_NEAR(r.begins[k][i], b[i - 1], 1e-9 * (1 + b[i - 1]));
  }
  for (std::size_t i = 1; i < inst.size(); ++i) EXPECT_EQ(seen[i], 1) << "target " << i;
}

struct Case {
  int vehicles;
  const char* objective;
  double radius;             // 0: point targets
  bool horizon;              // a horizon a little above the windowed plan's
  double limit_share = 0.0;  // a route limit: this share of the untimed single route (0: none)
};

class WindowsBruteForce : public ::testing::TestWithParam<Case> {};

TEST_P(WindowsBruteForce, AgreesWithEveryAssignmentAndOrder) {
  const Case c = GetParam();
  int binding = 0;  // seeds where the windows make the optimum longer
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    const Tiny t = tiny(seed, std::max(1, c.vehicles), c.radius);
    FleetOptions fleet;
    fleet.vehicles = c.vehicles;
    fleet.objective = c.objective;
    fleet.timing = t.timing;
    if (c.horizon) {
      double latest = 0.0;
      for (double l : t.timing.latest)
        if (std::isfinite(l)) latest = std::max(latest, l);
      fleet.timing.horizon = latest + 40.0;
    }
    FleetOptions untimed = fleet;
    untimed.timing = Timing{};
    untimed.timing.earliest.assign(t.instance.size(), 0.0);
    untimed.timing.latest.assign(t.instance.size(), kInf);
    untimed.timing.service.assign(t.instance.size(), 0.0);
    if (c.limit_share > 0.0) {
      FleetOptions one;
      one.timing = untimed.timing;
      fleet.max_route_length = untimed.max_route_length =
          c.limit_share * brute_force(t.instance, one);
    }
    const double expected = brute_force(t.instance, fleet);
    if (expected > brute_force(t.instance, untimed) * (1 + 1e-6)) ++binding;
    const SolveResult r = solve_timed(t.instance, fleet);
    if (!std::isfinite(expected)) {  // no plan keeps the windows (of disks) and the limit
      if (c.radius == 0.0) EXPECT_EQ(r.status, "infeasible") << "seed " << seed;
      continue;
    }
    ASSERT_EQ(r.status == "infeasible", false) << "seed " << seed << ": " << r.infeasibility;
    expect_on_time(t.instance, fleet, r);
    // Points: the times follow from the order, so the optimum is the brute force's. Disks: the
    // brute force takes each order's shortest points; other points may keep a window it misses.
    if (c.radius == 0.0)
      EXPECT_NEAR(r.objective, expected, 1e-6 * expected) << "seed " << seed;
    else
      EXPECT_LE(r.objective, expected * (1 + 1e-6)) << "seed " << seed;
    ASSERT_TRUE(r.lower_bound.has_value());
    EXPECT_LE(*r.lower_bound, r.objective * (1 + 1e-9));
  }
  EXPECT_GT(binding, 0) << "the windows never changed the optimum: the test shows nothing";
}

INSTANTIATE_TEST_SUITE_P(Timed, WindowsBruteForce,
                         ::testing::Values(Case{1, "sum", 0.0, false}, Case{2, "sum", 0.0, false},
                                           Case{3, "max", 0.0, false}, Case{2, "max", 0.0, true},
                                           Case{2, "sum", 0.0, false, 0.7},
                                           Case{3, "max", 0.0, true, 0.6},
                                           Case{1, "sum", 4.0, true}, Case{2, "sum", 4.0, false},
                                           Case{3, "sum", 4.0, false}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           const Case& c = info.param;
                           return "k" + std::to_string(c.vehicles) + "_" + c.objective +
                                  (c.radius > 0.0 ? "_disks" : "_points") +
                                  (c.horizon ? "_horizon" : "") +
                                  (c.limit_share > 0.0 ? "_limit" : "");
                         });

// Depot at 0, speed 1, one route: whatever the order, the target at 10 opens at 50, so the
// vehicle waits there; its service begins at 50.
TEST(Windows, APlanThatMustWaitBeginsServiceWhenTheWindowOpens) {
  std::vector<Target> targets{Target::depot({0, 0, 0}), Target(shapes::point({10, 0, 0})),
                              Target(shapes::point({20, 0, 0})), Target(shapes::point({0, 15, 0}))};
  const Instance inst(std::move(targets), 2, "wait");
  FleetOptions fleet;
  fleet.timing.earliest = {0, 50, 0, 0};
  fleet.timing.latest = {kInf, 60, 100, 100};
  fleet.timing.service = {0, 1, 1, 1};
  const SolveResult r = solve_timed(inst, fleet);
  ASSERT_EQ(r.status == "infeasible", false) << r.infeasibility;
  expect_on_time(inst, fleet, r);
  ASSERT_EQ(r.routes.size(), 1u);
  const Tour& t = r.routes[0];
  const auto at = std::find(t.order.begin(), t.order.end(), 1) - t.order.begin();
  EXPECT_DOUBLE_EQ(r.begins[0][at], 50.0);
  EXPECT_NEAR(r.objective, brute_force(inst, fleet), 1e-9);
}

TEST(Windows, ATargetUnreachableInTimeIsInfeasibleAndNamed) {
  std::vector<Target> targets{Target::depot({0, 0, 0}), Target::disk({100, 0, 0}, 5.0),
                              Target::disk({0, 10, 0}, 1.0)};
  const Instance inst(std::move(targets), 2, "late");
  FleetOptions fleet;
  fleet.vehicles = 2;
  fleet.timing.earliest = {0, 0, 0};
  fleet.timing.latest = {kInf, 50, kInf};  // the disk is 95 away: reached at 95 at the earliest
  fleet.timing.service = {0, 0, 0};
  const SolveResult r = solve_timed(inst, fleet, 20);
  EXPECT_EQ(r.status, "infeasible");
  EXPECT_NE(r.infeasibility.find("target 0 cannot be reached in time even alone"),
            std::string::npos)
      << r.infeasibility;
  EXPECT_NE(r.infeasibility.find("after its window closes at 50"), std::string::npos)
      << r.infeasibility;
  // Still a plan of every target: the least late one.
  std::size_t stops = 0;
  for (const Tour& t : r.routes) stops += t.order.size() - 1;
  EXPECT_EQ(stops, 2u);
}

// Two targets on opposite sides, both to be served between 50 and 51: one vehicle cannot, two
// can.
TEST(Windows, WindowsOneVehicleCannotKeepAreInfeasibleForOneAndFeasibleForTwo) {
  std::vector<Target> targets{Target::depot({0, 0, 0}), Target(shapes::point({50, 0, 0})),
                              Target(shapes::point({-50, 0, 0}))};
  const Instance inst(std::move(targets), 2, "apart");
  FleetOptions fleet;
  fleet.timing.earliest = {0, 50, 50};
  fleet.timing.latest = {kInf, 51, 51};
  fleet.timing.service = {0, 0, 0};
  const SolveResult one = solve_timed(inst, fleet, 20);
  EXPECT_EQ(one.status, "infeasible");
  EXPECT_NE(one.infeasibility.find("no plan within the windows"), std::string::npos)
      << one.infeasibility;
  fleet.vehicles = 2;
  const SolveResult two = solve_timed(inst, fleet, 20);
  ASSERT_EQ(two.status == "infeasible", false) << two.infeasibility;
  expect_on_time(inst, fleet, two);
  EXPECT_NEAR(two.objective, 200.0, 1e-9);
}

TEST(Windows, AHorizonNoRouteCanKeepIsInfeasibleAndNamed) {
  std::vector<Target> targets{Target::depot({0, 0, 0}), Target(shapes::point({30, 0, 0}))};
  const Instance inst(std::move(targets), 2, "short day");
  FleetOptions fleet;
  fleet.timing.horizon = 59.0;  // the round trip takes 60
  const SolveResult r = solve_timed(inst, fleet, 5);
  EXPECT_EQ(r.status, "infeasible");
  EXPECT_NE(r.infeasibility.find("within the horizon 59 even alone"), std::string::npos)
      << r.infeasibility;
}

TEST(Windows, SameSeedAndIterationsGiveTheSamePlan) {
  const Tiny t = tiny(9, 2, 3.0);
  FleetOptions fleet;
  fleet.vehicles = 2;
  fleet.timing = t.timing;
  const SolveResult a = solve_timed(t.instance, fleet), b = solve_timed(t.instance, fleet);
  ASSERT_EQ(a.routes.size(), b.routes.size());
  for (std::size_t r = 0; r < a.routes.size(); ++r) EXPECT_EQ(a.routes[r].order, b.routes[r].order);
  EXPECT_EQ(a.objective, b.objective);
  EXPECT_EQ(a.begins, b.begins);
}

}  // namespace
}  // namespace tspcn
