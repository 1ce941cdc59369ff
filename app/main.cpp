// tspcn: the command-line solver. A thin layer over the library.
#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <iostream>
#include <new>

#include "tspcn/io.hpp"
#include "tspcn/model_export.hpp"
#include "tspcn/problem.hpp"
#include "tspcn/solve.hpp"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) {
  g_stop.store(true);
}

// The benchmark formats' flags (solve, export-model, convert).
struct FormatArgs {
  std::optional<double> radius;
  bool no_depot = false;
  bool three_d = false;
  bool open = false;
  std::string start, end;  // "X,Y[,Z]"
  // The fleet (a problem JSON's vehicles, objective, max_route_length).
  std::optional<int> vehicles;
  std::optional<std::string> objective;
  std::optional<double> max_route_length;
  bool given() const {
    return radius || no_depot || three_d || open || !start.empty() || !end.empty() || fleet_given();
  }
  bool fleet_given() const { return vehicles || objective || max_route_length; }
  tspcn::FleetOptions fleet() const {
    tspcn::FleetOptions f;
    if (vehicles) f.vehicles = *vehicles;
    if (objective) f.objective = *objective;
    if (max_route_length) f.max_route_length = *max_route_length;
    return f;
  }
};

struct SolveArgs {
  std::string instance;
  FormatArgs format;
  double time_limit = 10.0;
  long max_iterations = -1;
  std::uint64_t seed = 1;
  int threads = 1;
  int starts = 1;
  int population = 0;
  std::string method = "heuristic";
  std::string output, svg, initial_tour;
  double target_length = 0.0;
  bool quiet = false;
  int arcs = 4;
  std::string formulation = "cuts";
  bool fixed_sectors = false;
  bool nn_start = false;
  std::string t0_algorithm = "B-OA";
  double gap = 1e-6;
  double memory_limit = 4096;
  bool memory_limit_given = false;  // the heuristic takes a limit only when asked
  double incumbent_time = 0.0;
};

struct ExportArgs {
  std::string instance, model, output;
  FormatArgs format;
  int arcs = 4;
};

// "X,Y" or "X,Y,Z" (z = 0 when left out).
tspcn::Point parse_point(const std::string& text, const std::string& flag) {
  std::vector<double> v;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string part = text.substr(at, comma - at);
    std::size_t used = 0;
    double x = 0.0;
    try {
      x = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (part.empty() || used != part.size() || !std::isfinite(x))
      throw tspcn::InputError(flag + " '" + text + "': expected X,Y or X,Y,Z (numbers)");
    v.push_back(x);
    at = comma + 1;
  }
  if (v.size() != 2 && v.size() != 3)
    throw tspcn::InputError(flag + " '" + text + "': expected X,Y or X,Y,Z (numbers)");
  return {v[0], v[1], v.size() == 3 ? v[2] : 0.0};
}

tspcn::ReadOptions read_options(const FormatArgs& f) {
  tspcn::ReadOptions ro;
  ro.radius = f.radius;
  ro.no_depot = f.no_depot;
  ro.three_d = f.three_d;
  ro.open = f.open;
  if (!f.start.empty()) ro.start = parse_point(f.start, "--start");
  if (!f.end.empty()) ro.end = parse_point(f.end, "--end");
  return ro;
}

void add_format_flags(CLI::App* app, FormatArgs& a, const std::string& three_d_help) {
  app->add_option("--radius", a.radius, "Give every disk this radius")
      ->check(CLI::NonNegativeNumber);
  app->add_flag("--no-depot", a.no_depot, "Ignore the depot (comment or Behdani first line)");
  app->add_flag("--3d", a.three_d, three_d_help);
  app->add_flag("--open", a.open,
                "An open path: from the depot (without one: from anywhere) to anywhere");
  app->add_option("--start", a.start,
                  "An open path from X,Y[,Z] (with --no-depot or a file without a depot)");
  app->add_option("--end", a.end,
                  "An open path to X,Y[,Z] (from the depot, the start or anywhere)");
  app->add_option("--vehicles", a.vehicles,
                  "At most this many routes, each from the depot (or the start, to the end)")
      ->check(CLI::Range(1, tspcn::kMostVehicles));
  app->add_option("--objective", a.objective,
                  "With --vehicles: sum (total length, the default) or max (the longest route)")
      ->check(CLI::IsMember({"sum", "max"}));
  app->add_option("--max-route-length", a.max_route_length, "No route longer than this")
      ->check(CLI::PositiveNumber);
}

// The heuristic with --memory-limit: the process's address space may grow by at most `mib`
// beyond what it holds now (the program and the instance read), for the solve (not in an
// AddressSanitizer build, whose shadow memory is far above any limit). Returns whether a limit
// was set; running out is a std::bad_alloc, reported by main().
bool limit_address_space(double mib) {
#if defined(__SANITIZE_ADDRESS__)
  (void)mib;
  return false;
#else
  long pages = 0;
  std::ifstream statm("/proc/self/statm");
  if (!(statm >> pages)) return false;
  rlimit old{};
  getrlimit(RLIMIT_AS, &old);
  const double bytes = static_cast<double>(pages) * static_cast<double>(sysconf(_SC_PAGESIZE)) +
                       mib * 1024.0 * 1024.0;
  rlimit limit{static_cast<rlim_t>(bytes), old.rlim_max};
  return setrlimit(RLIMIT_AS, &limit) == 0;
#endif
}

void lift_address_space_limit() {
  rlimit old{};
  getrlimit(RLIMIT_AS, &old);
  rlimit lifted{old.rlim_max, old.rlim_max};
  setrlimit(RLIMIT_AS, &lifted);
}

// Seconds the CLI keeps, per target and file, for writing the solution JSON or the SVG after
// the solve (measured: 2.9 s for the JSON of 10^6 disks).
constexpr double kWriteSecondsPerTarget = 3e-6;

int run_solve(const SolveArgs& a) {
  const auto started = std::chrono::steady_clock::now();
  // A problem JSON says itself what the benchmark formats' flags say.
  std::optional<tspcn::Problem> problem;
  std::optional<tspcn::Instance> closed_instance;
  if (tspcn::is_problem_json(a.instance)) {
    if (a.format.given())
      throw tspcn::InputError(a.instance +
                              ": --radius, --no-depot, --3d, --open, --start, --end, --vehicles, "
                              "--objective and --max-route-length are for the benchmark formats; "
                              "a problem file gives its targets, route, fleet and dimension "
                              "itself");
    problem = tspcn::read_problem(a.instance);
  } else {
    // An open route of a benchmark instance is written in the routes form (as its problem JSON,
    // from tspcn convert with the same flags, would be).
    tspcn::Instance read = tspcn::read_instance(a.instance, read_options(a.format));
    if (!read.route().closed() || a.format.fleet_given()) {
      const int dimension = read.dimension();
      problem =
          tspcn::Problem{std::move(read), dimension, std::nullopt, a.instance, a.format.fleet()};
    } else
      closed_instance.emplace(std::move(read));
  }
  const tspcn::Instance& instance = problem ? problem->instance : *closed_instance;
  if (!a.quiet)
    std::cerr << fmt::format(
        "tspcn {}: {} ({} targets{}, {}D), method {}, seed {}, time limit {}\n", tspcn::version(),
        a.instance, instance.disk_count(),
        instance.has_depot()         ? " + depot"
        : !instance.route().closed() ? ", open path"
                                     : "",
        problem ? problem->dimension : instance.dimension(), a.method, a.seed,
        a.time_limit > 0 ? fmt::format("{} s", a.time_limit) : "none");
  tspcn::SolveOptions so;
  so.method = a.method;
  // The time limit is the whole run's: reading the file counts, and the time to write the
  // files is kept back (10^6 disks: 1 s to read, about 3 s to write each file).
  so.time_limit = a.time_limit;
  if (a.time_limit > 0) {
    const double read =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const double writing = kWriteSecondsPerTarget * static_cast<double>(instance.size()) *
                           ((a.output.empty() ? 0 : 1) + (a.svg.empty() ? 0 : 1));
    so.time_limit = std::max(1e-3, a.time_limit - read - writing);
  }
  so.max_iterations = a.max_iterations;
  so.seed = a.seed;
  so.threads = a.threads;
  so.starts = a.starts;
  so.population = a.population;
  so.target_length = a.target_length;
  so.stop = &g_stop;
  if (problem) so.fleet = problem->fleet;
  if (!a.initial_tour.empty())
    so.initial_order = problem ? tspcn::read_routes_order(a.initial_tour, *problem)
                               : tspcn::read_solution_json(a.initial_tour, instance).order;
  so.milp.arcs = a.arcs;
  so.milp.formulation = a.formulation;
  so.milp.free_points = !a.fixed_sectors;
  so.milp.solver_log = !a.quiet;
  so.milp.heuristic_start = !a.nn_start;
  so.milp.t0_algorithm = a.t0_algorithm;
  so.exact.gap = a.gap;
  so.exact.memory_limit_mb = a.memory_limit;
  so.exact.incumbent_seconds = a.incumbent_time;
  if (!a.quiet) so.on_message = [](const std::string& line) { std::cerr << line << '\n'; };
  if (!a.quiet)
    so.on_progress = [](const tspcn::Progress& p) {
      if (p.open_nodes >= 0) {  // the exact method: a MIP solver's table
        static bool header = false;
        if (!header)
          std::cerr << fmt::format("  {:>8}  {:>10}  {:>9}  {:>16}  {:>16}  {:>9}\n", "time s",
                                   "nodes", "open", "lower bound", "upper bound", "gap %"),
              header = true;
        std::cerr << fmt::format("  {:8.1f}  {:10}  {:9}  {:16.6f}  {:16.6f}  {:9.4f}\n", p.seconds,
                                 p.iterations, p.open_nodes, p.lower_bound, p.best_length,
                                 100.0 * (p.best_length - p.lower_bound) / p.best_length);
        return;
      }
      std::cerr << fmt::format("  {:8.1f} s  best {:.6f}  iterations {}\n", p.seconds,
                               p.best_length, p.iterations);
    };
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  if (a.method == "heuristic" && a.memory_limit_given && a.threads > 1)
    throw tspcn::InputError(
        "--memory-limit with the heuristic is for one thread (--threads 1): a parallel search "
        "cannot stop cleanly when one of its threads runs out");
  const bool limited =
      a.method == "heuristic" && a.memory_limit_given && limit_address_space(a.memory_limit);
  tspcn::SolveResult result;
  try {
    result = tspcn::solve(instance, so);
  } catch (const std::bad_alloc&) {
    if (limited) lift_address_space_limit();
    throw std::runtime_error(fmt::format(
        "out of memory: the heuristic needed more than --memory-limit {} MiB; raise --memory-limit",
        a.memory_limit));
  }
  if (limited) lift_address_space_limit();  // writing the files may take more
  const tspcn::SolutionInfo info{a.instance, a.format.radius, a.format.no_depot};
  if (!a.output.empty()) {
    if (problem)
      tspcn::write_routes_json(a.output, *problem, result);
    else
      tspcn::write_solution_json(a.output, instance, result, info);
  }
  const bool fleet = so.fleet.active();
  if (!a.svg.empty())
    tspcn::write_svg(a.svg, instance, result.routes,
                     fmt::format("{}  {} {:.6f}  ({}, {})", a.instance,
                                 so.fleet.objective == "max" ? "longest route" : "length",
                                 result.objective, a.method, result.status));
  for (const tspcn::PhaseReport& p : result.phases)
    std::cout << fmt::format("phase {}: length {:.9f}, {}, {:.3f} s{}\n", p.name, p.length,
                             p.status, p.seconds, p.detail.empty() ? "" : " (" + p.detail + ")");
  const auto& s = result.statistics;
  if (fleet) {
    std::cout << fmt::format("objective ({}) {:.9f}\nroutes {}:", so.fleet.objective,
                             result.objective, result.routes.size());
    for (const tspcn::Tour& t : result.routes) std::cout << fmt::format(" {:.6f}", t.length);
    std::cout << '\n';
    if (result.status == "infeasible")
      std::cerr << "tspcn: error: no feasible plan: " << result.infeasibility << '\n';
  }
  std::cout << fmt::format(
      "length {:.9f}\nlower bound {}\nstatus {}\nstop reason {}\ntime {:.3f} s (first tour {:.3f} "
      "s)\niterations {}, improvements {}, first tours {}, dominated targets {}\n",
      result.tour.length,
      result.lower_bound ? fmt::format("{:.9f}", *result.lower_bound) : std::string("unknown"),
      result.status, result.stop_reason, s.seconds, s.first_tour_seconds, s.iterations,
      s.improvements, s.starts, s.dominated_targets);
  if (result.method == "exact")
    std::cout << fmt::format(
        "nodes {}, open nodes {}, depth first {}, gap {:.6f} %\n", s.iterations, s.open_nodes,
        s.depth_first_nodes,
        // A tour within the library's touch tolerance (1e-10 of the diameter) of zero length
        // (disks sharing a point) has no gap.
        result.lower_bound && result.tour.length > 1e-10 * instance.diameter()
            ? 100.0 * (result.tour.length - *result.lower_bound) / result.tour.length
            : 0.0);
  if (s.milp_solves > 0)
    std::cout << fmt::format("CBC solves {}, subtour cuts {}, nodes {}\n", s.milp_solves,
                             s.subtour_cuts, s.milp_nodes);
  if (!a.output.empty()) std::cout << "solution written to " << a.output << '\n';
  if (!a.svg.empty()) std::cout << "picture written to " << a.svg << '\n';
  return result.status == "infeasible" ? 3 : 0;
}

int run_export(const ExportArgs& a) {
  if (tspcn::is_problem_json(a.instance))
    throw tspcn::InputError(a.instance +
                            ": export-model writes the paper's models of the benchmark formats "
                            "(circles), not of problem files");
  if (a.format.fleet_given())
    throw tspcn::InputError(
        "export-model writes the paper's single-route models: --vehicles, "
        "--objective and --max-route-length are not part of them");
  const tspcn::Instance instance = tspcn::read_instance(a.instance, read_options(a.format));
  std::ofstream out(a.output);
  if (!out) throw tspcn::InputError(a.output + ": cannot write file");
  tspcn::export_model(out, instance, a.model, a.arcs);
  out.close();
  if (!out) throw tspcn::InputError(a.output + ": write failed");
  std::cout << "model " << a.model << " written to " << a.output << '\n';
  return 0;
}

int run_convert(const ExportArgs& a) {
  if (tspcn::is_problem_json(a.instance))
    throw tspcn::InputError(a.instance + ": already a problem JSON");
  const tspcn::Instance instance = tspcn::read_instance(a.instance, read_options(a.format));
  std::ofstream out(a.output);
  if (!out) throw tspcn::InputError(a.output + ": cannot write file");
  tspcn::write_problem_json(out, instance, a.format.fleet());
  out.close();
  if (!out) throw tspcn::InputError(a.output + ": write failed");
  std::cout << "problem written to " << a.output << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "tspcn: shortest routes through disks, balls, cones and polygons (TSP with neighborhoods)"};
  app.set_version_flag("--version", std::string("tspcn ") + tspcn::version());
  app.require_subcommand(1);
  SolveArgs a;
  CLI::App* solve = app.add_subcommand("solve", "Find a short tour through every disk of INSTANCE");
  solve
      ->add_option("instance", a.instance,
                   "Instance file: Mennell .cetsp, Behdani 'x y' file, native CSV "
                   "(docs/formats.md) or problem JSON (../shared/formats/problem-json.md)")
      ->required()
      ->check(CLI::ExistingFile);
  add_format_flags(solve, a.format, "Keep z: the targets are balls");
  solve
      ->add_option("--time-limit", a.time_limit,
                   "Wall-clock limit in seconds (0: none; stop with Ctrl-C). A run stopped by "
                   "the clock may differ from run to run")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  solve
      ->add_option("--max-iterations", a.max_iterations,
                   "Deterministic budget: search iterations (exact: nodes; not for the paper's "
                   "methods). The same seed and budget give the same tour (when the time limit "
                   "is not reached first)")
      ->check(CLI::NonNegativeNumber);
  solve->add_option("--seed", a.seed, "Random seed")->capture_default_str();
  solve
      ->add_option("--threads", a.threads,
                   "Heuristic: parallel searches (islands exchanging their best tour); exact: "
                   "nodes processed in parallel batches; a fleet: its single route's search and "
                   "bound, and islands of the search on plans; same seed, threads and "
                   "--max-iterations, same tour")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  solve
      ->add_option("--starts", a.starts,
                   "Heuristic: first tours built (cheapest insertion, then in random orders); the "
                   "search goes on from the shortest (with a time limit: within a fifth of it); a "
                   "fleet: its single route's first tour")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  solve
      ->add_option("--population", a.population,
                   "Heuristic, one route, one thread: searches taking turns, the longest replaced "
                   "by a crossover child after each round (1: one search; 0: automatic, 3)")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  solve->add_option("--method", a.method, "Solution method")
      ->check(CLI::IsMember({"heuristic", "two-phase", "cutting-plane", "t0", "exact"}))
      ->capture_default_str();
  solve
      ->add_option("--arcs", a.arcs,
                   "two-phase: points per circle in T1, the midpoints of this many equal arcs")
      ->check(CLI::Range(3, 1000))
      ->capture_default_str();
  solve
      ->add_option("--formulation", a.formulation,
                   "two-phase: T1's formulation, 'mtz' (as in the paper), 'cuts' (subtour cuts "
                   "added when violated; same optimum, faster) or 'linked' (cuts, and each "
                   "circle's arcs linked to the point it is visited at: a stronger LP bound) "
                   "or 'branch-cut' (a symmetric model, its subtour cuts separated inside CBC's "
                   "tree)")
      ->check(CLI::IsMember({"mtz", "cuts", "linked", "branch-cut"}))
      ->capture_default_str();
  solve
      ->add_option("--gap", a.gap,
                   "exact: stop as proven optimal when (upper - lower) / upper <= gap")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  solve
      ->add_option(
          "--memory-limit", a.memory_limit,
          "MiB: exact: the open nodes; beyond it the search goes depth first, at twice it it "
          "stops (status 'memory limit'); two-phase, "
          "cutting-plane, t0: each CBC/CLP/Bonmin process's address space; heuristic (only when "
          "given): what the solve's address space may grow by (an error when it runs out)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  solve
      ->add_option("--incumbent-time", a.incumbent_time,
                   "exact: seconds of the heuristic run that gives the first upper bound (0: "
                   "automatic, min(10, 0.05 + 0.0005 n, a tenth of --time-limit))")
      ->check(CLI::NonNegativeNumber);
  solve
      ->add_option("--t0-algorithm", a.t0_algorithm,
                   "t0: Bonmin's algorithm, B-OA (outer approximation) or B-BB (NLP branch "
                   "and bound)")
      ->check(CLI::IsMember({"B-OA", "B-BB"}))
      ->capture_default_str();
  solve->add_flag("--nn-start", a.nn_start,
                  "two-phase: start CBC from a nearest-neighbour tour instead of the heuristic's");
  solve->add_flag("--keep-sectors", a.fixed_sectors,
                  "two-phase: stop after T2 (do not re-optimise the points without the sector "
                  "bounds)");
  solve->add_option("--target-length", a.target_length, "Stop once a tour this short is found")
      ->check(CLI::PositiveNumber);
  solve->add_option("--output", a.output, "Write the solution JSON here");
  solve
      ->add_option("--initial-tour", a.initial_tour,
                   "heuristic/exact: start from the order of this solution JSON (same instance "
                   "and flags)")
      ->check(CLI::ExistingFile);
  solve->add_option("--svg", a.svg, "Draw the tour as SVG here");
  solve->add_flag("--quiet", a.quiet, "No progress lines on stderr");
  ExportArgs e;
  CLI::App* exp = app.add_subcommand(
      "export-model", "Write the paper's model T0 or T1 of INSTANCE in CPLEX LP format");
  exp->add_option("instance", e.instance, "Instance file (as for solve)")
      ->required()
      ->check(CLI::ExistingFile);
  exp->add_option("--model", e.model, "t0 (exact, with cone rows) or t1 (phase one, MTZ)")
      ->required()
      ->check(CLI::IsMember({"t0", "t1"}));
  exp->add_option("--arcs", e.arcs, "t1: points per circle")
      ->check(CLI::Range(3, 1000))
      ->capture_default_str();
  exp->add_option("--output", e.output, "The .lp file to write")->required();
  add_format_flags(exp, e.format, "Keep z (t0 only)");
  ExportArgs c;
  CLI::App* conv = app.add_subcommand(
      "convert", "Write INSTANCE (a benchmark format, with its flags) as a problem JSON");
  conv->add_option("instance", c.instance, "Instance file (as for solve)")
      ->required()
      ->check(CLI::ExistingFile);
  conv->add_option("--output", c.output, "The problem JSON to write")->required();
  add_format_flags(conv, c.format, "Keep z: the targets are balls");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (solve->parsed()) {
      a.memory_limit_given = solve->get_option("--memory-limit")->count() > 0;
      return run_solve(a);
    }
    if (exp->parsed()) return run_export(e);
    if (conv->parsed()) return run_convert(c);
  } catch (const tspcn::InputError& e) {
    std::cerr << "tspcn: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "tspcn: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
