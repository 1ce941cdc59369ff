// What a solve takes and gives: options (one struct per method family), progress, statistics and
// the result. The engines include this header, not solve.hpp.
#pragma once

#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "tspcn/instance.hpp"
#include "tspcn/tour.hpp"

namespace tspcn {

/// Reported every SolveOptions::progress_interval seconds (by the clock) during a solve.
struct Progress {
  double seconds = 0.0;
  double best_length = 0.0;
  long iterations = 0;  ///< search iterations, or branch-and-bound nodes
  /// The exact method: the certified lower bound and the open nodes (else NaN and -1).
  double lower_bound = std::numeric_limits<double>::quiet_NaN();
  long open_nodes = -1;
};

/// Options of the paper's methods ("two-phase", "cutting-plane", "t0").
struct MilpMethodOptions {
  /// T1: candidate points per circle, the midpoints of this many equal arcs (the paper: 4); >= 3.
  int arcs = 4;
  /// T1's formulation: "mtz" (Miller-Tucker-Zemlin, as in the paper), "cuts" (subtour cuts added
  /// while the solution has subtours; same optimum, usually much faster), "linked" (cuts, and
  /// each circle's arcs linked to the point it is visited at) or "branch-cut" (a symmetric model,
  /// its subtour cuts separated inside CBC's tree; docs/paper-methods.md).
  std::string formulation = "cuts";
  /// After T2, re-optimise the points of the order without the sector bounds (never longer).
  bool free_points = true;
  /// Show CBC's own log on stdout.
  bool solver_log = false;
  /// CBC's starting tour for T1: the default heuristic's order (true) or a nearest-neighbour
  /// order over the centres (false: nothing of tspcn's own search in the paper's method).
  bool heuristic_start = true;
  /// t0: Bonmin's algorithm, "B-OA" (outer approximation) or "B-BB" (NLP branch and bound);
  /// measured in docs/paper-methods.md.
  std::string t0_algorithm = "B-OA";
};

/// Options of the exact method.
struct ExactOptions {
  /// Proven optimal when (upper - lower) / upper <= gap.
  double gap = 1e-6;
  /// Stop with status "memory limit" when the open nodes take more than this (MiB; <= 0: none).
  /// The paper's methods and T0 give it to each CBC, CLP or Bonmin process as its address-space
  /// limit (one that runs out ends the run with an error naming the limit).
  double memory_limit_mb = 4096;
  /// Seconds of the default heuristic for the first incumbent (<= 0: 0.05 s + 0.0005 s per target,
  /// at most 10 s and a tenth of the time limit; with a deterministic budget, 20 iterations per
  /// target).
  double incumbent_seconds = 0.0;
};

/// The problem JSON's time limits: a speed, a horizon, and each target's window and service time
/// (../shared/formats/problem-json.md, "Timing"). A route leaves its depot or start at time 0
/// (with a free start it reaches its first stop at time 0); service at a stop begins at
/// max(arrival, earliest), must begin by latest, and lasts service; the route ends at its depot or
/// end (a free end: when the last service ends), by the horizon.
struct Timing {
  double speed = 1.0;
  double horizon = std::numeric_limits<double>::infinity();
  /// By instance id (empty: no windows and no service times; the route's own nodes have
  /// [0, infinity] and 0).
  std::vector<double> earliest, latest, service;
  /// Whether any window or service time is set (the dominance presolve is not exact then).
  bool has_windows_or_service() const { return !earliest.empty(); }
  /// Whether there is anything to schedule.
  bool active() const { return has_windows_or_service() || std::isfinite(horizon); }
};

/// Several vehicles sharing the targets (the problem JSON's `vehicles`, `objective` and
/// `max_route_length`; CLI --vehicles, --objective, --max-route-length). Every route has the
/// instance's route model (from its depot, start or end); each target is on exactly one route.
struct FleetOptions {
  /// At most this many routes (each one used visits at least one target).
  int vehicles = 1;
  /// "sum": the routes' total length; "max": the longest route's length (the makespan).
  std::string objective = "sum";
  /// No route longer than this (infinity: no limit).
  double max_route_length = std::numeric_limits<double>::infinity();
  /// Windows, service times, speed and horizon (the problem JSON's).
  Timing timing;
  /// Whether this is more than the single route of the other options (then the fleet search
  /// solves it: the heuristic only).
  bool active() const { return vehicles > 1 || std::isfinite(max_route_length) || timing.active(); }
};

struct SolveOptions {
  /// "heuristic" (default), "two-phase" (T1 then T2, the paper's method), "cutting-plane" (TSP on
  /// the centres with subtour cuts, then the points), "exact" (branch and bound: proven optimum
  /// or a certified lower bound).
  std::string method = "heuristic";
  /// Wall-clock limit in seconds (<= 0: none). A run stopped by the clock is not reproducible.
  double time_limit = 10.0;
  /// Deterministic budget: number of search iterations (< 0: none). With a fixed seed and no
  /// time limit hit, the result is the same on every run.
  long max_iterations = -1;
  std::uint64_t seed = 1;
  /// The heuristic: searches run in parallel (islands, each from its own seed, exchanging their
  /// best tour every 200 iterations); the progress callback is then called from a worker thread.
  /// The exact method: its incumbent's search so, and its branch and bound takes batches of open
  /// nodes off the heap, each thread processing its share. A fixed seed, thread count and
  /// iteration limit (node budget) give the same result.
  int threads = 1;
  /// The heuristic: first tours built (cheapest insertion, then cheapest insertion in random
  /// orders), each improved by a descent and skeleton rounds; the search continues from the
  /// shortest. With a time limit and no iteration limit, starts stop once they take a fifth of it.
  /// One with an initial order or above 10,000 targets.
  int starts = 1;
  /// The heuristic on one route with one thread: this many searches in a population (each from
  /// its own first tour and seed, taking turns; after each round the longest is replaced by a
  /// crossover child of the shortest and another, which keeps the edges they share). 1: one
  /// search; 0: automatic (3, or 1 with several threads, a fleet or above 5,000 targets). Above 1
  /// it is an error with threads > 1, a fleet or another method.
  int population = 0;
  /// Stop as soon as a tour of at most this length is found (<= 0: never).
  double target_length = 0.0;
  std::function<void(const Progress&)> on_progress;
  double progress_interval = 2.0;
  /// Receives one-line messages about the method's phases (e.g. each CBC round), if set.
  std::function<void(const std::string&)> on_message;
  MilpMethodOptions milp;
  ExactOptions exact;
  FleetOptions fleet;
  /// Heuristic and exact methods: start the search from this visiting order (all targets, each
  /// once, e.g. a previous solution's; empty: the method's own construction).
  std::vector<int> initial_order;
  /// Set to true from anywhere (e.g. a signal handler) to stop; the best tour so far is returned.
  const std::atomic<bool>* stop = nullptr;
};

struct SolveStatistics {
  long iterations = 0;
  long improvements = 0;
  double seconds = 0.0;
  double first_tour_seconds = 0.0;
  /// The heuristic: first tours built (see SolveOptions::starts).
  long starts = 0;
  /// Targets left out of the search because another target's point always serves them.
  long dominated_targets = 0;
  /// Fixed-order optimizer calls and their Newton steps.
  long optimizer_calls = 0;
  long newton_steps = 0;
  /// MILP methods: CBC solves, subtour cuts added, branch-and-bound nodes.
  long milp_solves = 0;
  long subtour_cuts = 0;
  long milp_nodes = 0;
  /// The exact method: nodes left open when it stopped (iterations counts the nodes evaluated).
  long open_nodes = 0;
  /// The exact method: nodes evaluated depth first, the open nodes' memory having reached
  /// --memory-limit.
  long depth_first_nodes = 0;
};

/// What one phase of a method produced (e.g. T1, T2 of the two-phase method).
struct PhaseReport {
  std::string name;
  double length = 0.0;  ///< of the tour this phase produced
  std::string status;   ///< e.g. the MILP status: "optimal", "time limit"
  double seconds = 0.0;
  std::string detail;
};

struct SolveResult {
  /// The route (a fleet solve: empty, with the total length as its length; see routes).
  Tour tour;
  /// Every route used, each a Tour of its own (its order from the depot or start, as tour's):
  /// tour alone for a single route.
  std::vector<Tour> routes;
  /// The total length, or the longest route's for the objective "max".
  double objective = 0.0;
  /// With timing: for each route, the time each entry of its order begins (service start at a
  /// stop, as early as possible; 0 at the depot or start, the arrival at the end).
  std::vector<std::vector<double>> begins;
  /// Status "infeasible": what the returned plan (the least violated found) breaks.
  std::string infeasibility;
  /// A proven lower bound on the optimum, when the method has one.
  std::optional<double> lower_bound;
  /// "optimal" (proven), "feasible", or "infeasible" (a fleet's route limit, a window or the
  /// horizon not met: the routes are the least violated plan found; see infeasibility).
  std::string status;
  /// Why the search stopped: "time limit", "iteration limit", "target length", "interrupted",
  /// "complete".
  std::string stop_reason;
  std::string method;
  std::uint64_t seed = 0;
  SolveStatistics statistics;
  /// The method's phases in order (empty for the heuristic).
  std::vector<PhaseReport> phases;
};

}  // namespace tspcn
