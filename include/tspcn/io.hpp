// Reading instances and writing solutions and pictures.
#pragma once

#include <iosfwd>
#include <optional>
#include <span>
#include <string>

#include "tspcn/instance.hpp"
#include "tspcn/solve_types.hpp"

namespace tspcn {

/// How to interpret an instance file (the CLI flags --radius, --no-depot and --3d).
struct ReadOptions {
  std::optional<double> radius;  ///< every disk gets this radius
  bool no_depot = false;         ///< ignore the depot comment / drop a Behdani file's first line
  bool three_d = false;          ///< keep z (spheres)
  /// An open route: from the depot when the file has one (else a free start) to a free end.
  bool open = false;
  /// An open route from this point (only without a depot: --no-depot or a file without one).
  std::optional<Point> start;
  /// An open route to this point (from the depot, the start, or a free start).
  std::optional<Point> end;
};

/// Reads a Mennell `.cetsp` file, a Behdani-style `x y` file or a native CSV file (see
/// docs/formats.md). Throws InputError naming the file and line on any defect.
Instance read_instance(const std::string& path, const ReadOptions& options = {});
/// Same, from a stream; `name` is used in messages.
Instance read_instance(std::istream& in, const std::string& name, const ReadOptions& options = {});

/// Everything the solution JSON records besides the tour.
struct SolutionInfo {
  std::string instance_path;
  std::optional<double> radius;
  bool no_depot = false;
};

/// Writes the solution JSON ({"length", "tour": [{"id","x","y"[,"z"]}], ...}).
void write_solution_json(std::ostream& out, const Instance& instance, const SolveResult& result,
                         const SolutionInfo& info);
void write_solution_json(const std::string& path, const Instance& instance,
                         const SolveResult& result, const SolutionInfo& info);

/// Reads a tour back from a solution JSON written by write_solution_json (ids and points).
Tour read_solution_json(const std::string& path, const Instance& instance);

/// Draws disks, chosen points, tour and depot as SVG (x/y projection for 3D instances).
void write_svg(std::ostream& out, const Instance& instance, const Tour& tour,
               const std::string& title);
void write_svg(const std::string& path, const Instance& instance, const Tour& tour,
               const std::string& title);
/// Several routes (a fleet's), each in its own colour, with their lengths under the title.
void write_svg(std::ostream& out, const Instance& instance, std::span<const Tour> routes,
               const std::string& title);
void write_svg(const std::string& path, const Instance& instance, std::span<const Tour> routes,
               const std::string& title);

}  // namespace tspcn
