#include "seed_models/subtour_loop.hpp"

#include <fmt/format.h>

#include <chrono>

namespace tspcn::seed_models {
namespace {

// Below this many seconds CBC is not started (starting it, forking a large process, takes longer).
constexpr double kLeastSeconds = 0.05;

}  // namespace

LoopOutcome solve_with_subtour_cuts(ArcModel& arcs, const LoopOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  LoopOutcome out;
  while (true) {
    milp::CbcOptions cbc;
    cbc.log = options.log;
    cbc.start = options.start;
    cbc.stop = options.stop;
    cbc.memory_mb = options.memory_mb;
    if (options.stop && options.stop->load()) {  // stopped before this round: no CBC at all
      out.last = milp::CbcResult{};
      out.last.status = "stopped";
      break;
    }
    if (options.time_limit > 0.0) {
      cbc.time_limit = options.time_limit - elapsed();
      if (cbc.time_limit < kLeastSeconds) {
        // Too little time to start CBC: no solution from it this round.
        out.last = milp::CbcResult{};
        out.last.status = "time limit, no solution";
        break;
      }
    }
    out.last = milp::solve_with_cbc(arcs.model, cbc);
    ++out.rounds;
    if (!out.last.has_solution) {
      out.successor.clear();
      break;
    }
    out.successor = successors(arcs, out.last.values);
    const auto parts = cycles(out.successor);
    out.single_tour = parts.size() == 1;
    if (options.report)
      options.report(fmt::format("round {}: {} ({} nodes), objective {:.6f}, {} subtour{}",
                                 out.rounds, out.last.status, out.last.nodes, out.last.objective,
                                 parts.size(), parts.size() == 1 ? "" : "s"));
    if (out.single_tour || !options.add_cuts) break;
    if (out.last.status != "optimal") break;  // out of time: the caller patches the subtours
    if (options.stop && options.stop->load()) break;
    for (const auto& cycle : parts) {
      add_subtour_cut(arcs, cycle);
      ++out.cuts;
    }
    if (options.time_limit > 0.0 && elapsed() >= options.time_limit) break;
  }
  out.seconds = elapsed();
  return out;
}

}  // namespace tspcn::seed_models
