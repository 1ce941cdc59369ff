// Stopping rules shared by the search methods: wall clock, iterations, a stop flag, a target.
#pragma once

#include <algorithm>
#include <chrono>
#include <string>

#include "tspcn/solve_types.hpp"

namespace tspcn::heuristic {

class SearchClock {
 public:
  using Clock = std::chrono::steady_clock;
  SearchClock(const SolveOptions& options, Clock::time_point start)
      : options_(options), start_(start), next_report_(options.progress_interval) {}

  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  /// Fraction of the budget used, in [0, 1]: by iterations when there is an iteration limit,
  /// else by the clock (0 without either).
  double progress(long iterations) const {
    if (options_.max_iterations > 0)
      return std::min(1.0, static_cast<double>(iterations) / options_.max_iterations);
    if (options_.time_limit > 0.0) return std::min(1.0, seconds() / options_.time_limit);
    return 0.0;
  }

  /// The wall clock (less `reserve` seconds, e.g. for a last re-optimisation) or the stop flag
  /// ends the search. The iteration limit does not count: for the phases before the first
  /// iteration.
  bool out_of_time(double reserve = 0.0) const {
    return (options_.stop && options_.stop->load(std::memory_order_relaxed)) ||
           (options_.time_limit > 0.0 && seconds() + reserve >= options_.time_limit);
  }

  /// The reason to stop now, or empty to go on.
  std::string should_stop(long iterations, double best_length) const {
    if (options_.stop && options_.stop->load(std::memory_order_relaxed)) return "interrupted";
    if (options_.target_length > 0.0 && best_length <= options_.target_length)
      return "target length";
    if (options_.max_iterations >= 0 && iterations >= options_.max_iterations)
      return "iteration limit";
    if (options_.time_limit > 0.0 && seconds() >= options_.time_limit) return "time limit";
    return {};
  }

  /// Whether report() would call the progress callback now.
  bool report_due() const {
    return options_.on_progress && options_.progress_interval > 0.0 && seconds() >= next_report_;
  }

  /// Calls the progress callback when its interval has passed.
  void report(long iterations, double best_length) {
    if (!options_.on_progress || options_.progress_interval <= 0.0) return;
    const double now = seconds();
    if (now < next_report_) return;
    next_report_ = now + options_.progress_interval;
    options_.on_progress(Progress{now, best_length, iterations});
  }

 private:
  const SolveOptions& options_;
  Clock::time_point start_;
  double next_report_;
};

}  // namespace tspcn::heuristic
