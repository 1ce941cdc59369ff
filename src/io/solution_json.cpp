// The solution JSON: what verify-solution reads, plus what users need to know about the run.
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/result_json.hpp"
#include "tspcn/io.hpp"

namespace tspcn {

void write_solution_json(std::ostream& out, const Instance& instance, const SolveResult& result,
                         const SolutionInfo& info) {
  using nlohmann::json;
  json tour = json::array();
  const Tour& t = result.tour;
  for (std::size_t k = 0; k < t.order.size(); ++k) {
    json entry = {{"id", t.order[k]}, {"x", t.points[k].x}, {"y", t.points[k].y}};
    if (instance.dimension() == 3) entry["z"] = t.points[k].z;
    tour.push_back(std::move(entry));
  }
  json phases = json::array();
  for (const PhaseReport& p : result.phases)
    phases.push_back({{"name", p.name},
                      {"length", p.length},
                      {"status", p.status},
                      {"seconds", p.seconds},
                      {"detail", p.detail}});
  json doc = {
      {"instance", info.instance_path},
      {"radius", info.radius ? json(*info.radius) : json(nullptr)},
      {"depot", instance.has_depot()},
      {"no_depot", info.no_depot},
      {"dimension", instance.dimension()},
      {"targets", instance.size()},
      {"length", t.length},
      {"phases", std::move(phases)},
      {"tour", std::move(tour)},
  };
  io::add_run_keys(doc, result);
  out << doc.dump(1) << '\n';
}

void write_solution_json(const std::string& path, const Instance& instance,
                         const SolveResult& result, const SolutionInfo& info) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write file");
  write_solution_json(out, instance, result, info);
  if (!out) throw InputError(path + ": write failed");
}

Tour read_solution_json(const std::string& path, const Instance& instance) {
  const nlohmann::json doc = io::read_json_file(path);
  if (!doc.is_object() || !doc.contains("tour") || !doc["tour"].is_array())
    throw InputError(path + ": no 'tour' list");
  Tour tour;
  std::vector<char> seen(instance.size(), 0);
  for (const auto& e : doc["tour"]) {
    if (!e.is_object() || !e.contains("id") || !e["id"].is_number_integer() || !e.contains("x") ||
        !e.contains("y") || !e["x"].is_number() || !e["y"].is_number())
      throw InputError(path + ": each tour entry needs integer 'id' and numbers 'x', 'y'");
    const long id = e["id"].get<long>();
    if (id < 0 || id >= static_cast<long>(instance.size()) || seen[id])
      throw InputError(path + ": tour id " + std::to_string(id) + " is out of range or repeated");
    seen[id] = 1;
    Point p{e["x"].get<double>(), e["y"].get<double>(), 0.0};
    if (instance.dimension() == 3 && e.contains("z") && e["z"].is_number())
      p.z = e["z"].get<double>();
    tour.order.push_back(static_cast<int>(id));
    tour.points.push_back(p);
  }
  if (tour.order.size() != instance.size())
    throw InputError(path + ": the tour visits " + std::to_string(tour.order.size()) + " of " +
                     std::to_string(instance.size()) + " targets");
  tour.length = closed_length(tour.points);
  return tour;
}

}  // namespace tspcn
