// The routes solution of a problem JSON: what verify-routes reads, plus what the run knows.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/result_json.hpp"
#include "tspcn/problem.hpp"

namespace tspcn {

namespace {

// One route's stops (targets only, in visiting order) as the routes form has them. A closed
// route leaves the depot: the stops follow the cycle from the depot's successor. An open path is
// in visiting order already, from its start. `begins` (by position in t.order, empty: none): when
// each stop's service begins.
nlohmann::json stops_of(const Problem& problem, const Tour& t, const std::vector<double>& begins) {
  using nlohmann::json;
  const std::size_t m = t.order.size();
  std::size_t first = 0;
  for (std::size_t k = 0; k < m && !t.open; ++k)
    if (problem.instance[t.order[k]].role == Target::Role::kDepot) first = k + 1;
  json stops = json::array();
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t k = (first + i) % m;
    if (!problem.instance[t.order[k]].is_stop()) continue;
    const Point p = problem.stop(t.points[k]);
    json stop = {{"id", problem.target_id(t.order[k])}, {"x", p.x}, {"y", p.y}};
    if (problem.dimension == 3) stop["z"] = p.z;
    if (!begins.empty()) stop["begin"] = begins[k];
    stops.push_back(std::move(stop));
  }
  return stops;
}

}  // namespace

void write_routes_json(std::ostream& out, const Problem& problem, const SolveResult& result) {
  using nlohmann::json;
  const std::vector<Tour> single{result.tour};
  const std::vector<Tour>& tours = result.routes.empty() ? single : result.routes;
  json routes = json::array();
  double total = 0.0, longest = 0.0;
  const std::vector<double> none;
  for (std::size_t r = 0; r < tours.size(); ++r) {
    const Tour& t = tours[r];
    const std::vector<double>& begins = r < result.begins.size() ? result.begins[r] : none;
    routes.push_back({{"length", t.length}, {"stops", stops_of(problem, t, begins)}});
    total += t.length;
    longest = std::max(longest, t.length);
  }
  json doc = {
      {"problem", problem.path},
      {"objective", problem.fleet.objective == "max" ? longest : total},
      {"length", total},
      {"routes", std::move(routes)},
  };
  io::add_run_keys(doc, result);
  if (result.status == "infeasible") doc["infeasibility"] = result.infeasibility;
  out << doc.dump(1) << '\n';
}

void write_routes_json(const std::string& path, const Problem& problem, const SolveResult& result) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write file");
  write_routes_json(out, problem, result);
  if (!out) throw InputError(path + ": write failed");
}

void write_problem_json(std::ostream& out, const Instance& instance, const FleetOptions& fleet) {
  using nlohmann::json;
  const int dim = instance.dimension();
  auto coords = [&](Point p) {
    return dim == 3 ? json::array({p.x, p.y, p.z}) : json::array({p.x, p.y});
  };
  json targets = json::array();
  json doc = {{"dimension", dim}};
  if (fleet.vehicles != 1) doc["vehicles"] = fleet.vehicles;
  if (fleet.objective != "sum") doc["objective"] = fleet.objective;
  if (std::isfinite(fleet.max_route_length)) doc["max_route_length"] = fleet.max_route_length;
  const Route& route = instance.route();
  if (!route.closed() && route.start() < 0 && route.end() < 0) doc["closed"] = false;
  for (const Target& t : instance.targets()) {
    Point c;
    double r;
    if (t.role == Target::Role::kDepot) {
      doc["depot"] = coords(t.anchor());
    } else if (t.role == Target::Role::kStart) {
      doc["start"] = coords(t.anchor());
    } else if (t.role == Target::Role::kEnd) {
      doc["end"] = coords(t.anchor());
    } else if (t.role == Target::Role::kFree) {
      continue;
    } else if (t.shape().as_circle(c, r)) {
      targets.push_back(
          {{"type", dim == 3 ? "ball" : "disk"}, {"center", coords(c)}, {"radius", r}});
    } else if (t.reach() == 0.0) {
      targets.push_back({{"type", "point"}, {"at", coords(t.anchor())}});
    } else {
      throw InputError(instance.name() + ": a " + t.shape().type() +
                       " cannot be written as a problem target yet");
    }
  }
  doc["targets"] = std::move(targets);
  out << doc.dump(1) << '\n';
}

std::vector<int> read_routes_order(const std::string& path, const Problem& problem) {
  const nlohmann::json doc = io::read_json_file(path);
  if (!doc.is_object() || !doc.contains("routes") || !doc["routes"].is_array() ||
      doc["routes"].size() != 1 || !doc["routes"][0].is_object() ||
      !doc["routes"][0].contains("stops") || !doc["routes"][0]["stops"].is_array())
    throw InputError(path + ": expected one route with a 'stops' list");
  const Instance& inst = problem.instance;
  std::vector<int> order;
  std::vector<char> seen(inst.size(), 0);
  const Route& route = inst.route();
  if (inst.has_depot() || route.start() >= 0) order.push_back(0), seen[0] = 1;
  for (const auto& e : doc["routes"][0]["stops"]) {
    if (!e.is_object() || !e.contains("id") || !e["id"].is_number_integer())
      throw InputError(path + ": each stop needs an integer 'id'");
    const long id = problem.instance_id(static_cast<int>(e["id"].get<long>()));
    if (id < 0 || id >= static_cast<long>(inst.size()) || seen[id] || !inst[id].is_stop())
      throw InputError(path + ": stop id " + std::to_string(e["id"].get<long>()) +
                       " is out of range or repeated");
    seen[id] = 1;
    order.push_back(static_cast<int>(id));
  }
  if (route.end() >= 0) order.push_back(route.end());
  const std::size_t all = inst.size() - (route.free_node() >= 0 ? 1 : 0);
  if (order.size() != all)
    throw InputError(path + ": the route visits " + std::to_string(order.size()) + " of " +
                     std::to_string(all) + " targets");
  return order;
}

}  // namespace tspcn
