// Times the fixed-order optimizer: n = 100, 1000, 10000 random disks, in a random order and in a
// good order (the heuristic's descent), cold, warm (full solve from the previous points after
// swapping two neighbours) and as a window re-solve around that swap.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>

#include "tspcn/fixed_order_optimizer.hpp"
#include "tspcn/solve.hpp"

namespace {

struct Case {
  tspcn::Instance instance;
  std::vector<int> order;
};

// Centers uniform in a square of side 10 sqrt(n), radii uniform in [0.5, 2].
const Case& make_case(int n, bool good) {
  static std::map<std::pair<int, bool>, Case> cache;
  auto it = cache.find({n, good});
  if (it != cache.end()) return it->second;
  std::mt19937_64 rng(n);
  const double side = 10.0 * std::sqrt(static_cast<double>(n));
  std::uniform_real_distribution<double> U(0, side), R(0.5, 2.0);
  std::vector<tspcn::Target> t;
  for (int i = 0; i < n; ++i) {
    const double x = U(rng), y = U(rng), r = R(rng);
    t.push_back(tspcn::Target::disk({x, y, 0}, r));
  }
  tspcn::Instance inst(t, 2, "random");
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  if (good) {
    tspcn::SolveOptions o;
    o.time_limit = 0;
    o.max_iterations = 0;  // construction and descent only
    order = tspcn::solve(inst, o).tour.order;
  } else {
    std::shuffle(order.begin(), order.end(), rng);
  }
  return cache.emplace(std::make_pair(n, good), Case{inst, order}).first->second;
}

void Cold(benchmark::State& state) {
  const Case& c = make_case(static_cast<int>(state.range(0)), state.range(1));
  tspcn::FixedOrderOptimizer opt(c.instance);
  int steps = 0;
  for (auto _ : state) {
    auto r = opt.solve(c.order);
    steps = r.newton_steps;
    benchmark::DoNotOptimize(r.length);
  }
  state.counters["newton_steps"] = steps;
}

// The case's order with two neighbours in the middle swapped, and the previous optimum's points
// in that new order: a local change to re-solve.
struct LocalChange {
  std::vector<int> order;
  std::vector<tspcn::Point> points;
  int position;
};

LocalChange swap_middle(const Case& c, tspcn::FixedOrderOptimizer& opt) {
  LocalChange change{c.order, opt.solve(c.order).points, static_cast<int>(c.order.size()) / 2};
  std::swap(change.order[change.position], change.order[change.position + 1]);
  std::swap(change.points[change.position], change.points[change.position + 1]);
  return change;
}

void Warm(benchmark::State& state) {
  const Case& c = make_case(static_cast<int>(state.range(0)), state.range(1));
  tspcn::FixedOrderOptimizer opt(c.instance);
  const LocalChange change = swap_middle(c, opt);
  int steps = 0;
  for (auto _ : state) {
    auto r = opt.solve(change.order, change.points);
    steps = r.newton_steps;
    benchmark::DoNotOptimize(r.length);
  }
  state.counters["newton_steps"] = steps;
}

void Window(benchmark::State& state) {
  const Case& c = make_case(static_cast<int>(state.range(0)), state.range(1));
  tspcn::FixedOrderOptimizer opt(c.instance);
  const LocalChange change = swap_middle(c, opt);
  for (auto _ : state) {
    auto points = change.points;
    benchmark::DoNotOptimize(opt.optimize_window(change.order, points, change.position - 5, 12));
  }
}

void Sizes(benchmark::internal::Benchmark* b) {
  for (int good : {0, 1})
    for (int n : {100, 1000, 10000}) b->Args({n, good});
  b->ArgNames({"n", "good"})->Unit(benchmark::kMillisecond);
}

BENCHMARK(Cold)->Apply(Sizes);
BENCHMARK(Warm)->Apply(Sizes);
BENCHMARK(Window)->Apply(Sizes);

}  // namespace

BENCHMARK_MAIN();
