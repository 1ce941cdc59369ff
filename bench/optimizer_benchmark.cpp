// Times the fixed-order optimizer: n = 100, 1000, 10000 random disks, in a random order and in a
// good order (the heuristic's descent), cold, warm (full solve from the previous points after
// swapping two neighbours) and as a window re-solve around that swap; and on the good order,
// sixteen 2-opt and Or-opt moves re-solved with the certificate, whole (warm) and by solve_local;
// the *ActiveSet variants with FixedOrderOptions::active_set.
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

tspcn::FixedOrderOptions with_active_set(bool on) {
  tspcn::FixedOrderOptions o;
  o.active_set = on;
  return o;
}

void Warm(benchmark::State& state, bool active_set) {
  const Case& c = make_case(static_cast<int>(state.range(0)), state.range(1));
  tspcn::FixedOrderOptimizer opt(c.instance, with_active_set(active_set));
  const LocalChange change = swap_middle(c, opt);
  int steps = 0;
  for (auto _ : state) {
    auto r = opt.solve(change.order, change.points);
    steps = r.newton_steps;
    benchmark::DoNotOptimize(r.length);
  }
  state.counters["newton_steps"] = steps;
}

void Window(benchmark::State& state, bool active_set) {
  const Case& c = make_case(static_cast<int>(state.range(0)), state.range(1));
  tspcn::FixedOrderOptimizer opt(c.instance, with_active_set(active_set));
  const LocalChange change = swap_middle(c, opt);
  for (auto _ : state) {
    auto points = change.points;
    benchmark::DoNotOptimize(opt.optimize_window(change.order, points, change.position - 5, 12));
  }
}

// Sixteen moves of the good order, at positions spread over it: 2-opt (a segment of 10
// reversed) or Or-opt (3 targets moved 5 positions on), each with the previous optimum carried
// over to it (tspcn::carry_over).
struct Moves {
  std::vector<std::vector<int>> orders;
  std::vector<tspcn::CarriedOver> carried;
};

const Moves& make_moves(const Case& c, tspcn::FixedOrderOptimizer& opt, bool or_opt) {
  static std::map<std::pair<std::size_t, bool>, Moves> cache;
  const auto key = std::make_pair(c.order.size(), or_opt);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  const tspcn::OrderOptimum base = opt.solve(c.order);
  Moves moves;
  const int m = static_cast<int>(c.order.size());
  for (int i = 0; i < 16; ++i) {
    std::vector<int> order = c.order;
    const int at = std::min((i * m) / 16 + 1, m - 12);
    if (or_opt)
      std::rotate(order.begin() + at, order.begin() + at + 3, order.begin() + at + 8);
    else
      std::reverse(order.begin() + at, order.begin() + at + 10);
    moves.carried.push_back(tspcn::carry_over(c.instance, c.order, base, order));
    moves.orders.push_back(std::move(order));
  }
  return cache.emplace(key, std::move(moves)).first->second;
}

// A move re-solved whole, warm from the carried-over points (the certificate at 1e-9).
void WarmMove(benchmark::State& state, bool active_set) {
  const Case& c = make_case(static_cast<int>(state.range(0)), true);
  tspcn::FixedOrderOptimizer opt(c.instance, with_active_set(active_set));
  const Moves& moves = make_moves(c, opt, state.range(1));
  std::size_t i = 0;
  double steps = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % moves.orders.size();
    auto r = opt.solve(moves.orders[k], moves.carried[k].points);
    steps += r.newton_steps;
    benchmark::DoNotOptimize(r.length);
  }
  state.counters["newton_steps"] = steps / static_cast<double>(i);
}

// The same moves re-solved by solve_local (windows, the certificate at 1e-9).
void LocalMove(benchmark::State& state, bool active_set) {
  const Case& c = make_case(static_cast<int>(state.range(0)), true);
  tspcn::FixedOrderOptimizer opt(c.instance, with_active_set(active_set));
  const Moves& moves = make_moves(c, opt, state.range(1));
  std::size_t i = 0;
  double points = 0, converged = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % moves.orders.size();
    const tspcn::CarriedOver& m = moves.carried[k];
    auto r = opt.solve_local(moves.orders[k], m.points, m.directions, m.changed);
    points += r.window_points;
    converged += r.window_points < static_cast<int>(m.points.size());
    benchmark::DoNotOptimize(r.length);
  }
  state.counters["window_points"] = points / static_cast<double>(i);
  state.counters["by_windows"] = converged / static_cast<double>(i);
}

void MoveSizes(benchmark::internal::Benchmark* b) {
  for (int or_opt : {0, 1})
    for (int n : {100, 1000, 10000}) b->Args({n, or_opt});
  b->ArgNames({"n", "or_opt"})->Unit(benchmark::kMillisecond);
}

void Sizes(benchmark::internal::Benchmark* b) {
  for (int good : {0, 1})
    for (int n : {100, 1000, 10000}) b->Args({n, good});
  b->ArgNames({"n", "good"})->Unit(benchmark::kMillisecond);
}

BENCHMARK(Cold)->Apply(Sizes);
BENCHMARK_CAPTURE(Warm, , false)->Name("Warm")->Apply(Sizes);
BENCHMARK_CAPTURE(Window, , false)->Name("Window")->Apply(Sizes);
BENCHMARK_CAPTURE(WarmMove, , false)->Name("WarmMove")->Apply(MoveSizes);
BENCHMARK_CAPTURE(LocalMove, , false)->Name("LocalMove")->Apply(MoveSizes);
BENCHMARK_CAPTURE(Warm, , true)->Name("WarmActiveSet")->Apply(Sizes);
BENCHMARK_CAPTURE(Window, , true)->Name("WindowActiveSet")->Apply(Sizes);
BENCHMARK_CAPTURE(WarmMove, , true)->Name("WarmMoveActiveSet")->Apply(MoveSizes);
BENCHMARK_CAPTURE(LocalMove, , true)->Name("LocalMoveActiveSet")->Apply(MoveSizes);

}  // namespace

BENCHMARK_MAIN();
