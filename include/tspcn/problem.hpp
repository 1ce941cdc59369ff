// Problem JSON input and the routes solution (../shared/formats/problem-json.md is the contract).
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "tspcn/instance.hpp"
#include "tspcn/solve_types.hpp"

namespace tspcn {

/// A problem read from a problem JSON file, as the solver sees it.
struct Problem {
  /// The targets in file order, after the depot or start when there is one (instance id = target
  /// id + 1), then the end and the free-end node when the route has them.
  Instance instance;
  /// The file's dimension (3 also when the envelope holds every stop in one plane).
  int dimension = 2;
  /// The envelope's plane when z_min = z_max: the instance is that plane's section (2D), and
  /// every stop gets this z.
  std::optional<double> plane_z;
  std::string path;
  /// The fleet: vehicles, objective, route-length limit, and the timing (speed, horizon, windows
  /// and service times by instance id).
  FleetOptions fleet;

  /// The problem's target id of an instance stop (-1 for the depot or start).
  int target_id(int instance_id) const { return instance_id - instance.first_stop(); }
  int instance_id(int target_id) const { return target_id + instance.first_stop(); }
  /// A point of the instance as a stop of the problem (the held plane's z restored).
  Point stop(Point p) const { return plane_z ? Point{p.x, p.y, *plane_z} : p; }
};

/// Whether the file is a problem JSON (its first non-blank character is '{').
bool is_problem_json(const std::string& path);

/// Most vehicles a problem may have.
inline constexpr int kMostVehicles = 1000;

/// Reads a problem JSON. Throws InputError naming the file and line for anything that is not a
/// problem, and for what tspcn does not solve yet (several vehicles without a depot, start or
/// end), saying so.
Problem read_problem(const std::string& path);
Problem read_problem(std::istream& in, const std::string& name);

/// Writes the routes solution: {"objective", "length", "routes": [{"length", "stops"}]} and
/// what the run knows (method, status, lower bound, statistics).
void write_routes_json(std::ostream& out, const Problem& problem, const SolveResult& result);
void write_routes_json(const std::string& path, const Problem& problem, const SolveResult& result);

/// Writes an instance of disks, balls and points (what the benchmark formats hold) with its route
/// (depot, start, end, closed) and fleet as a problem JSON: the same problem, for verify-routes
/// and for editing (tspcn convert).
void write_problem_json(std::ostream& out, const Instance& instance,
                        const FleetOptions& fleet = {});

/// The visiting order (instance ids: the depot or start first, the end last; a path for an open
/// route, as Tour::order) of a routes solution of this problem, for
/// --initial-tour.
std::vector<int> read_routes_order(const std::string& path, const Problem& problem);

}  // namespace tspcn
