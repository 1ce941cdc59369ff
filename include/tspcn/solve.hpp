// The solve call: an instance, a stopping rule, a seed and parameters in; a result out.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "tspcn/instance.hpp"
#include "tspcn/tour.hpp"

namespace tspcn {

/// Reported every SolveOptions::progress_interval seconds (by the clock) during a solve.
struct Progress {
  double seconds = 0.0;
  double best_length = 0.0;
  long iterations = 0;
};

struct SolveOptions {
  /// "heuristic" (default). Later: "two-phase", "cutting-plane", "exact".
  std::string method = "heuristic";
  /// Wall-clock limit in seconds (<= 0: none). A run stopped by the clock is not reproducible.
  double time_limit = 10.0;
  /// Deterministic budget: number of search iterations (< 0: none). With a fixed seed and no
  /// time limit hit, the result is the same on every run.
  long max_iterations = -1;
  std::uint64_t seed = 1;
  /// Stop as soon as a tour of at most this length is found (<= 0: never).
  double target_length = 0.0;
  std::function<void(const Progress&)> on_progress;
  double progress_interval = 2.0;
  /// Set to true from anywhere (e.g. a signal handler) to stop; the best tour so far is returned.
  const std::atomic<bool>* stop = nullptr;
};

struct SolveStatistics {
  long iterations = 0;
  long improvements = 0;
  double seconds = 0.0;
  double first_tour_seconds = 0.0;
  /// Targets left out of the search because another target's point always serves them.
  long dominated_targets = 0;
  /// Fixed-order optimizer calls and their Newton steps.
  long optimizer_calls = 0;
  long newton_steps = 0;
};

struct SolveResult {
  Tour tour;
  /// A proven lower bound on the optimum, when the method has one.
  std::optional<double> lower_bound;
  /// "optimal" (proven) or "feasible".
  std::string status;
  /// Why the search stopped: "time limit", "iteration limit", "target length", "interrupted",
  /// "complete".
  std::string stop_reason;
  std::string method;
  std::uint64_t seed = 0;
  SolveStatistics statistics;
};

/// Solves the instance; throws std::invalid_argument for an unknown method or bad options.
SolveResult solve(const Instance& instance, const SolveOptions& options = {});

/// Semantic version of the library.
const char* version();

}  // namespace tspcn
