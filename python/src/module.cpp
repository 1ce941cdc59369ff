// The C++ core as the Python module tspcn._tspcn: instances and problems, the solve call (the GIL
// released while it runs; progress, Ctrl-C and a stop flag reach it through the progress hook),
// results and the writers. The package tspcn (python/tspcn/__init__.py) wraps it.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tspcn/instance.hpp"
#include "tspcn/io.hpp"
#include "tspcn/problem.hpp"
#include "tspcn/shapes.hpp"
#include "tspcn/solve.hpp"
#include "tspcn/tour.hpp"

namespace py = pybind11;

namespace {

using tspcn::Point;

// A point from a sequence of two or three numbers.
Point to_point(const std::vector<double>& v, const char* what) {
  if (v.size() != 2 && v.size() != 3)
    throw py::value_error(std::string(what) + ": a point is 2 or 3 numbers, got " +
                          std::to_string(v.size()));
  for (double c : v)
    if (!std::isfinite(c))
      throw py::value_error(std::string(what) + ": coordinates must be finite");
  return {v[0], v[1], v.size() == 3 ? v[2] : 0.0};
}

py::tuple to_tuple(Point p, int dimension) {
  return dimension == 3 ? py::make_tuple(p.x, p.y, p.z) : py::make_tuple(p.x, p.y);
}

// A flag another Python thread (or the progress callback) sets to stop a solve.
struct StopFlag {
  std::atomic<bool> value{false};
};

// The outline of a target's shape seen from above: its support points in `count` directions of
// the xy-plane (the projection of a convex set is the hull of these).
std::vector<std::pair<double, double>> outline(const tspcn::Target& t, int count) {
  std::vector<std::pair<double, double>> out;
  if (t.reach() == 0.0) {
    const Point a = t.anchor();
    return {{a.x, a.y}};
  }
  for (int k = 0; k < count; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / count;
    const Point p = t.shape().support_point(Point{std::cos(angle), std::sin(angle), 0.0});
    out.push_back({p.x, p.y});
  }
  return out;
}

py::dict statistics(const tspcn::SolveStatistics& s) {
  py::dict d;
  d["iterations"] = s.iterations;
  d["improvements"] = s.improvements;
  d["seconds"] = s.seconds;
  d["first_tour_seconds"] = s.first_tour_seconds;
  d["starts"] = s.starts;
  d["dominated_targets"] = s.dominated_targets;
  d["optimizer_calls"] = s.optimizer_calls;
  d["newton_steps"] = s.newton_steps;
  d["milp_solves"] = s.milp_solves;
  d["subtour_cuts"] = s.subtour_cuts;
  d["milp_nodes"] = s.milp_nodes;
  d["open_nodes"] = s.open_nodes;
  d["depth_first_nodes"] = s.depth_first_nodes;
  return d;
}

// The solve call. The core runs on a thread of its own, without the GIL, while the calling
// thread waits in steps of 50 ms and looks for Ctrl-C between them (a KeyboardInterrupt pending:
// the solve is stopped and returns the best routes, stop reason "interrupted", with no exception
// left). `on_progress` is called from the core's thread with the GIL taken; a true return value
// stops the solve, an exception stops it and is raised once it has returned.
tspcn::SolveResult solve(const tspcn::Instance& instance, tspcn::SolveOptions options,
                         const std::optional<py::function>& on_progress, double progress_interval,
                         StopFlag* stop) {
  StopFlag own;
  StopFlag& flag = stop ? *stop : own;
  options.stop = &flag.value;
  std::optional<py::error_already_set> callback_error;
  if (on_progress) {
    options.progress_interval = progress_interval;
    options.on_progress = [&](const tspcn::Progress& p) {
      py::gil_scoped_acquire gil;
      if (callback_error) return;
      try {
        py::dict d;
        d["seconds"] = p.seconds;
        d["best_length"] = p.best_length;
        d["iterations"] = p.iterations;
        d["lower_bound"] = std::isnan(p.lower_bound) ? py::object(py::none())
                                                     : py::object(py::float_(p.lower_bound));
        d["open_nodes"] = p.open_nodes;
        if (py::object r = (*on_progress)(d); !r.is_none() && r.cast<bool>()) flag.value = true;
      } catch (py::error_already_set& e) {
        callback_error.emplace(std::move(e));
        flag.value = true;
      }
    };
  }
  tspcn::SolveResult result;
  std::exception_ptr failure;
  std::mutex mutex;
  std::condition_variable done_signal;
  bool done = false;
  std::thread core;
  {
    py::gil_scoped_release release;
    core = std::thread([&] {
      try {
        result = tspcn::solve(instance, options);
      } catch (...) {
        failure = std::current_exception();
      }
      std::lock_guard lock(mutex);
      done = true;
      done_signal.notify_all();
    });
  }
  for (;;) {
    {
      py::gil_scoped_release release;
      std::unique_lock lock(mutex);
      if (done_signal.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) break;
    }
    if (PyErr_CheckSignals() != 0) {  // Ctrl-C (only the main thread sees it)
      PyErr_Clear();
      flag.value = true;
    }
  }
  {
    py::gil_scoped_release release;
    core.join();
  }
  if (failure) std::rethrow_exception(failure);
  if (callback_error) throw std::move(*callback_error);
  return result;
}

template <class Write>
std::string to_string(Write write) {
  std::ostringstream out;
  write(out);
  return out.str();
}

}  // namespace

PYBIND11_MODULE(_tspcn, m) {
  m.doc() = "The tspcn C++ core (use the package tspcn).";
  m.attr("__version__") = tspcn::version();

  py::register_exception<tspcn::InputError>(m, "InputError", PyExc_ValueError);

  py::class_<tspcn::Target>(m, "Target", "A target: its shape and role (stop, depot, start, end).")
      .def_static(
          "disk",
          [](const std::vector<double>& c, double r) {
            return tspcn::Target(tspcn::shapes::disk(to_point(c, "disk"), r, "disk"));
          },
          py::arg("center"), py::arg("radius"), "A disk in the plane z = 0.")
      .def_static(
          "ball",
          [](const std::vector<double>& c, double r) {
            return tspcn::Target(tspcn::shapes::ball(to_point(c, "ball"), r, "ball"));
          },
          py::arg("center"), py::arg("radius"), "A ball (3D).")
      .def_static(
          "point",
          [](const std::vector<double>& p) {
            return tspcn::Target(tspcn::shapes::point(to_point(p, "point")));
          },
          py::arg("at"), "A point to visit.")
      .def_static(
          "cone",
          [](const std::vector<double>& apex, const std::vector<double>& axis, double half_angle,
             double range) {
            return tspcn::Target(tspcn::shapes::cone_cap(to_point(apex, "cone apex"),
                                                         to_point(axis, "cone axis"), half_angle,
                                                         range, "cone"));
          },
          py::arg("apex"), py::arg("axis"), py::arg("half_angle_degrees"), py::arg("range"),
          "A cone cap (3D): the points within `range` of the apex, at most the half-angle off the "
          "axis.")
      .def_static(
          "polygon",
          [](const std::vector<std::vector<double>>& vertices) {
            std::vector<Point> v;
            for (const auto& p : vertices) v.push_back(to_point(p, "polygon vertex"));
            return tspcn::Target(tspcn::shapes::polygon(std::move(v), "polygon"));
          },
          py::arg("vertices"), "A convex polygon in the plane z = 0.")
      .def_static(
          "depot",
          [](const std::vector<double>& p) { return tspcn::Target::depot(to_point(p, "depot")); },
          py::arg("at"), "Where a closed route starts and ends.")
      .def_static(
          "start",
          [](const std::vector<double>& p) { return tspcn::Target::start(to_point(p, "start")); },
          py::arg("at"), "Where an open route starts.")
      .def_static(
          "end",
          [](const std::vector<double>& p) { return tspcn::Target::end(to_point(p, "end")); },
          py::arg("at"), "Where an open route ends.")
      .def_property_readonly("type", [](const tspcn::Target& t) { return t.shape().type(); })
      .def_property_readonly("is_stop", &tspcn::Target::is_stop)
      .def_property_readonly("anchor",
                             [](const tspcn::Target& t) { return to_tuple(t.anchor(), 3); })
      .def_property_readonly("reach", &tspcn::Target::reach)
      .def(
          "contains",
          [](const tspcn::Target& t, const std::vector<double>& p, double tolerance) {
            return t.shape().contains(to_point(p, "point"), tolerance);
          },
          py::arg("point"), py::arg("tolerance") = 0.0)
      .def("outline", &outline, py::arg("count") = 64,
           "The shape's outline seen from above (xy), as `count` points.");

  py::class_<tspcn::Instance>(m, "Instance", "An immutable, validated instance.")
      .def(py::init<std::vector<tspcn::Target>, int, std::string, bool>(), py::arg("targets"),
           py::arg("dimension"), py::arg("name") = "instance", py::arg("open") = false)
      .def("__len__", &tspcn::Instance::size)
      .def_property_readonly("dimension", &tspcn::Instance::dimension)
      .def_property_readonly("has_depot", &tspcn::Instance::has_depot)
      .def_property_readonly("closed", [](const tspcn::Instance& i) { return i.route().closed(); })
      .def_property_readonly("stop_count", &tspcn::Instance::disk_count)
      .def_property_readonly("first_stop", &tspcn::Instance::first_stop)
      .def_property_readonly("name", &tspcn::Instance::name)
      .def_property_readonly("diameter", &tspcn::Instance::diameter)
      .def_property_readonly("targets", &tspcn::Instance::targets);

  py::class_<tspcn::Problem>(m, "Problem", "An instance with its problem-JSON numbering.")
      .def_readonly("instance", &tspcn::Problem::instance)
      .def_readonly("dimension", &tspcn::Problem::dimension)
      .def_readonly("path", &tspcn::Problem::path)
      .def_property_readonly("vehicles", [](const tspcn::Problem& p) { return p.fleet.vehicles; })
      .def_property_readonly("timed",
                             [](const tspcn::Problem& p) { return p.fleet.timing.active(); })
      .def_property_readonly("objective", [](const tspcn::Problem& p) { return p.fleet.objective; })
      .def_property_readonly("max_route_length", [](const tspcn::Problem& p) {
        return std::isfinite(p.fleet.max_route_length)
                   ? std::optional<double>(p.fleet.max_route_length)
                   : std::nullopt;
      });

  m.def(
      "read_instance",
      [](const std::string& path, std::optional<double> radius, bool no_depot, bool three_d,
         bool open, const std::optional<std::vector<double>>& start,
         const std::optional<std::vector<double>>& end) {
        tspcn::ReadOptions o;
        o.radius = radius;
        o.no_depot = no_depot;
        o.three_d = three_d;
        o.open = open;
        if (start) o.start = to_point(*start, "start");
        if (end) o.end = to_point(*end, "end");
        return tspcn::read_instance(path, o);
      },
      py::arg("path"), py::arg("radius") = py::none(), py::arg("no_depot") = false,
      py::arg("three_d") = false, py::arg("open") = false, py::arg("start") = py::none(),
      py::arg("end") = py::none());
  m.def("is_problem_json", &tspcn::is_problem_json, py::arg("path"));
  m.def("read_problem", py::overload_cast<const std::string&>(&tspcn::read_problem),
        py::arg("path"));
  m.def(
      "problem_of",
      [](const tspcn::Instance& instance, const std::string& path, int vehicles,
         const std::string& objective, std::optional<double> max_route_length) {
        tspcn::FleetOptions fleet;
        fleet.vehicles = vehicles;
        fleet.objective = objective;
        if (max_route_length) fleet.max_route_length = *max_route_length;
        if (vehicles < 1 || vehicles > tspcn::kMostVehicles)
          throw py::value_error("vehicles must be from 1 to " +
                                std::to_string(tspcn::kMostVehicles));
        if (objective != "sum" && objective != "max")
          throw py::value_error("objective must be \"sum\" or \"max\"");
        if (max_route_length && !(*max_route_length > 0.0))
          throw py::value_error("max_route_length must be > 0");
        return tspcn::Problem{instance, instance.dimension(), std::nullopt, path, fleet};
      },
      py::arg("instance"), py::arg("path") = "", py::arg("vehicles") = 1,
      py::arg("objective") = "sum", py::arg("max_route_length") = py::none());

  py::class_<StopFlag>(m, "StopFlag",
                       "Set it (from any thread) to stop a solve; the best routes are returned.")
      .def(py::init<>())
      .def("set", [](StopFlag& f) { f.value = true; })
      .def("clear", [](StopFlag& f) { f.value = false; })
      .def("is_set", [](const StopFlag& f) { return f.value.load(); });

  py::class_<tspcn::SolveResult>(m, "SolveResult")
      .def_property_readonly("order", [](const tspcn::SolveResult& r) { return r.tour.order; })
      .def_property_readonly("points",
                             [](const tspcn::SolveResult& r) {
                               std::vector<std::tuple<double, double, double>> out;
                               for (Point p : r.tour.points) out.emplace_back(p.x, p.y, p.z);
                               return out;
                             })
      .def_property_readonly("length", [](const tspcn::SolveResult& r) { return r.tour.length; })
      .def_property_readonly("open", [](const tspcn::SolveResult& r) { return r.tour.open; })
      .def_readonly("objective", &tspcn::SolveResult::objective)
      .def_readonly("infeasibility", &tspcn::SolveResult::infeasibility)
      .def_readonly("begins", &tspcn::SolveResult::begins)
      .def_property_readonly("routes",
                             [](const tspcn::SolveResult& r) {
                               py::list out;
                               for (const tspcn::Tour& t : r.routes) {
                                 std::vector<std::tuple<double, double, double>> points;
                                 for (Point p : t.points) points.emplace_back(p.x, p.y, p.z);
                                 out.append(py::make_tuple(t.order, points, t.length));
                               }
                               return out;
                             })
      .def_readonly("lower_bound", &tspcn::SolveResult::lower_bound)
      .def_readonly("status", &tspcn::SolveResult::status)
      .def_readonly("stop_reason", &tspcn::SolveResult::stop_reason)
      .def_readonly("method", &tspcn::SolveResult::method)
      .def_readonly("seed", &tspcn::SolveResult::seed)
      .def_property_readonly("statistics",
                             [](const tspcn::SolveResult& r) { return statistics(r.statistics); })
      .def_property_readonly("phases", [](const tspcn::SolveResult& r) {
        py::list out;
        for (const auto& p : r.phases) {
          py::dict d;
          d["name"] = p.name;
          d["length"] = p.length;
          d["status"] = p.status;
          d["seconds"] = p.seconds;
          d["detail"] = p.detail;
          out.append(d);
        }
        return out;
      });

  m.def(
      "solve",
      [](const tspcn::Instance& instance, const std::string& method, double time_limit,
         long max_iterations, std::uint64_t seed, int threads, int starts, int population,
         double target_length, double gap, double memory_limit_mb, double incumbent_seconds,
         int arcs, const std::string& formulation, bool free_points, bool heuristic_start,
         const std::string& t0_algorithm, const std::vector<int>& initial_order,
         const std::optional<py::function>& on_progress, double progress_interval, StopFlag* stop,
         const tspcn::Problem* fleet_of) {
        tspcn::SolveOptions o;
        if (fleet_of) o.fleet = fleet_of->fleet;
        o.method = method;
        o.time_limit = time_limit;
        o.max_iterations = max_iterations;
        o.seed = seed;
        o.threads = threads;
        o.starts = starts;
        o.population = population;
        o.target_length = target_length;
        o.exact.gap = gap;
        o.exact.memory_limit_mb = memory_limit_mb;
        o.exact.incumbent_seconds = incumbent_seconds;
        o.milp.arcs = arcs;
        o.milp.formulation = formulation;
        o.milp.free_points = free_points;
        o.milp.heuristic_start = heuristic_start;
        o.milp.t0_algorithm = t0_algorithm;
        o.initial_order = initial_order;
        return solve(instance, std::move(o), on_progress, progress_interval, stop);
      },
      py::arg("instance"), py::arg("method"), py::arg("time_limit"), py::arg("max_iterations"),
      py::arg("seed"), py::arg("threads"), py::arg("starts"), py::arg("population"),
      py::arg("target_length"), py::arg("gap"), py::arg("memory_limit_mb"),
      py::arg("incumbent_seconds"), py::arg("arcs"), py::arg("formulation"), py::arg("free_points"),
      py::arg("heuristic_start"), py::arg("t0_algorithm"), py::arg("initial_order"),
      py::arg("on_progress"), py::arg("progress_interval"), py::arg("stop"),
      py::arg("fleet_of") = nullptr);

  m.def(
      "solution_json",
      [](const tspcn::Instance& instance, const tspcn::SolveResult& result,
         const std::string& instance_path, std::optional<double> radius, bool no_depot) {
        const tspcn::SolutionInfo info{instance_path, radius, no_depot};
        return to_string(
            [&](std::ostream& out) { tspcn::write_solution_json(out, instance, result, info); });
      },
      py::arg("instance"), py::arg("result"), py::arg("instance_path") = "",
      py::arg("radius") = py::none(), py::arg("no_depot") = false);
  m.def(
      "routes_json",
      [](const tspcn::Problem& problem, const tspcn::SolveResult& result) {
        return to_string(
            [&](std::ostream& out) { tspcn::write_routes_json(out, problem, result); });
      },
      py::arg("problem"), py::arg("result"));
  m.def(
      "problem_json",
      [](const tspcn::Instance& instance, const tspcn::Problem* fleet_of) {
        return to_string([&](std::ostream& out) {
          tspcn::write_problem_json(out, instance,
                                    fleet_of ? fleet_of->fleet : tspcn::FleetOptions{});
        });
      },
      py::arg("instance"), py::arg("fleet_of") = nullptr);
  m.def(
      "svg",
      [](const tspcn::Instance& instance, const tspcn::SolveResult& result,
         const std::string& title) {
        return to_string([&](std::ostream& out) {
          if (result.routes.empty())
            tspcn::write_svg(out, instance, result.tour, title);
          else
            tspcn::write_svg(out, instance, std::span<const tspcn::Tour>(result.routes), title);
        });
      },
      py::arg("instance"), py::arg("result"), py::arg("title") = "");
  m.def(
      "read_solution",
      [](const std::string& path, const tspcn::Instance& instance) {
        tspcn::SolveResult r;
        r.tour = tspcn::read_solution_json(path, instance);
        r.status = "feasible";
        r.stop_reason = "loaded";
        r.method = "loaded";
        return r;
      },
      py::arg("path"), py::arg("instance"),
      "The closed tour of a solution JSON (the benchmark formats' tour form).");
  m.def("read_routes_order", &tspcn::read_routes_order, py::arg("path"), py::arg("problem"));
  m.def(
      "make_result",
      [](const tspcn::Instance& instance, const std::vector<int>& order,
         const std::vector<std::vector<double>>& points, bool open, const std::string& method) {
        if (order.size() != points.size())
          throw py::value_error("a result needs one point per target of the order");
        tspcn::SolveResult r;
        for (std::size_t k = 0; k < order.size(); ++k) {
          if (order[k] < 0 || order[k] >= static_cast<int>(instance.size()))
            throw py::value_error("target id " + std::to_string(order[k]) +
                                  " is not in the instance");
          r.tour.points.push_back(to_point(points[k], "route point"));
        }
        r.tour.order = order;
        r.tour.open = open;
        r.tour.length =
            open ? tspcn::path_length(r.tour.points) : tspcn::closed_length(r.tour.points);
        r.status = "feasible";
        r.stop_reason = "loaded";
        r.method = method;
        return r;
      },
      py::arg("instance"), py::arg("order"), py::arg("points"), py::arg("open"),
      py::arg("method") = "loaded",
      "A result holding the given order and points (read from a solution file).");
}
