// tspcn: the command-line solver. A thin layer over the library.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <iostream>

#include "tspcn/io.hpp"
#include "tspcn/solve.hpp"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) {
  g_stop.store(true);
}

struct SolveArgs {
  std::string instance;
  std::optional<double> radius;
  bool no_depot = false;
  bool three_d = false;
  double time_limit = 10.0;
  long max_iterations = -1;
  std::uint64_t seed = 1;
  std::string method = "heuristic";
  std::string output, svg;
  double target_length = 0.0;
  bool quiet = false;
};

int run_solve(const SolveArgs& a) {
  tspcn::ReadOptions ro;
  ro.radius = a.radius;
  ro.no_depot = a.no_depot;
  ro.three_d = a.three_d;
  const tspcn::Instance instance = tspcn::read_instance(a.instance, ro);
  if (!a.quiet)
    std::cerr << fmt::format("tspcn {}: {} ({} disks{}, {}D), method {}, seed {}, time limit {}\n",
                             tspcn::version(), a.instance, instance.disk_count(),
                             instance.has_depot() ? " + depot" : "", instance.dimension(), a.method,
                             a.seed, a.time_limit > 0 ? fmt::format("{} s", a.time_limit) : "none");
  tspcn::SolveOptions so;
  so.method = a.method;
  so.time_limit = a.time_limit;
  so.max_iterations = a.max_iterations;
  so.seed = a.seed;
  so.target_length = a.target_length;
  so.stop = &g_stop;
  if (!a.quiet)
    so.on_progress = [](const tspcn::Progress& p) {
      std::cerr << fmt::format("  {:8.1f} s  best {:.6f}  iterations {}\n", p.seconds,
                               p.best_length, p.iterations);
    };
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const tspcn::SolveResult result = tspcn::solve(instance, so);
  const tspcn::SolutionInfo info{a.instance, a.radius, a.no_depot};
  if (!a.output.empty()) tspcn::write_solution_json(a.output, instance, result, info);
  if (!a.svg.empty())
    tspcn::write_svg(a.svg, instance, result.tour,
                     fmt::format("{}  length {:.6f}  ({}, {})", a.instance, result.tour.length,
                                 a.method, result.status));
  const auto& s = result.statistics;
  std::cout << fmt::format(
      "length {:.9f}\nlower bound {}\nstatus {}\nstop reason {}\ntime {:.3f} s (first tour {:.3f} "
      "s)\niterations {}, improvements {}, dominated targets {}\n",
      result.tour.length,
      result.lower_bound ? fmt::format("{:.9f}", *result.lower_bound) : std::string("unknown"),
      result.status, result.stop_reason, s.seconds, s.first_tour_seconds, s.iterations,
      s.improvements, s.dominated_targets);
  if (!a.output.empty()) std::cout << "solution written to " << a.output << '\n';
  if (!a.svg.empty()) std::cout << "picture written to " << a.svg << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tspcn: shortest closed tours through disks (TSP with circle neighborhoods)"};
  app.set_version_flag("--version", std::string("tspcn ") + tspcn::version());
  app.require_subcommand(1);
  SolveArgs a;
  CLI::App* solve = app.add_subcommand("solve", "Find a short tour through every disk of INSTANCE");
  solve
      ->add_option("instance", a.instance,
                   "Instance file: Mennell .cetsp, Behdani 'x y' file or native CSV "
                   "(docs/formats.md)")
      ->required()
      ->check(CLI::ExistingFile);
  solve->add_option("--radius", a.radius, "Give every disk this radius")
      ->check(CLI::NonNegativeNumber);
  solve->add_flag("--no-depot", a.no_depot, "Ignore the depot (comment or Behdani first line)");
  solve->add_flag("--3d", a.three_d, "Keep z: the targets are balls");
  solve
      ->add_option("--time-limit", a.time_limit,
                   "Wall-clock limit in seconds (0: none; stop with Ctrl-C). A run stopped by "
                   "the clock may differ from run to run")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  solve
      ->add_option("--max-iterations", a.max_iterations,
                   "Deterministic budget: search iterations. The same seed and budget give the "
                   "same tour (when the time limit is not reached first)")
      ->check(CLI::NonNegativeNumber);
  solve->add_option("--seed", a.seed, "Random seed")->capture_default_str();
  solve->add_option("--method", a.method, "Solution method")
      ->check(CLI::IsMember({"heuristic"}))
      ->capture_default_str();
  solve->add_option("--target-length", a.target_length, "Stop once a tour this short is found")
      ->check(CLI::PositiveNumber);
  solve->add_option("--output", a.output, "Write the solution JSON here");
  solve->add_option("--svg", a.svg, "Draw the tour as SVG here");
  solve->add_flag("--quiet", a.quiet, "No progress lines on stderr");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (solve->parsed()) return run_solve(a);
  } catch (const tspcn::InputError& e) {
    std::cerr << "tspcn: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "tspcn: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
