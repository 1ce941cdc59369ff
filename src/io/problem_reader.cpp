// The problem JSON reader: every key checked, every message naming the file and line.
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "io/json_lines.hpp"
#include "io/number_parser.hpp"
#include "shapes/registry.hpp"
#include "tspcn/problem.hpp"
#include "tspcn/shapes.hpp"

namespace tspcn {
namespace {

using nlohmann::json;

const std::set<std::string> kTopKeys = {
    "dimension", "targets",          "depot", "start",   "end",     "closed", "vehicles",
    "objective", "max_route_length", "speed", "horizon", "envelope"};

class Reader {
 public:
  Reader(std::string name, std::string text) : name_(std::move(name)), text_(std::move(text)) {
    lines_ = io::find_json_lines(text_);
  }

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError(name_ + ":" + std::to_string(line) + ": " + what);
  }
  int key_line(const std::string& key) const {
    auto it = lines_.keys.find(key);
    return it == lines_.keys.end() ? 1 : it->second;
  }
  int target_line(std::size_t k) const {
    return k < lines_.targets.size() ? lines_.targets[k] : key_line("targets");
  }

  double number(const json& v, int line, const std::string& what) const {
    if (!v.is_number()) fail(line, what + " must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(line, what + " must be finite");
    if (std::abs(d) > io::kLargestMagnitude)
      fail(line, what + " is too large (more than 1e100 in magnitude)");
    return d;
  }
  Point point(const json& v, int dimension, int line, const std::string& what) const {
    if (!v.is_array() || static_cast<int>(v.size()) != dimension)
      fail(line, what + " must be an array of " + std::to_string(dimension) + " numbers");
    Point p;
    p.x = number(v[0], line, what);
    p.y = number(v[1], line, what);
    if (dimension == 3) p.z = number(v[2], line, what);
    return p;
  }

  Problem read() {
    json doc;
    try {
      doc = json::parse(text_);
    } catch (const json::parse_error& e) {
      fail(io::line_of_offset(text_, e.byte == 0 ? 0 : e.byte - 1),
           std::string("not valid JSON: ") + e.what());
    } catch (const json::exception& e) {  // e.g. a number too large for a double
      throw InputError(name_ + ": not valid JSON: " + e.what());
    }
    if (!doc.is_object()) fail(1, "a problem must be a JSON object");
    for (const auto& [key, value] : doc.items()) {
      (void)value;
      if (!kTopKeys.count(key)) fail(key_line(key), "unknown key '" + key + "'");
    }
    if (!doc.contains("dimension")) fail(1, "'dimension' (2 or 3) is required");
    const json& dim = doc["dimension"];
    if (!dim.is_number_integer() || (dim != 2 && dim != 3))
      fail(key_line("dimension"), "'dimension' must be 2 or 3");
    dimension_ = dim == 2 ? 2 : 3;
    FleetOptions fleet;
    if (doc.contains("vehicles")) {
      const json& v = doc["vehicles"];
      if (!v.is_number_integer() || v < 1 || v > kMostVehicles)
        fail(key_line("vehicles"),
             "'vehicles' must be an integer from 1 to " + std::to_string(kMostVehicles));
      fleet.vehicles = v.get<int>();
    }
    if (doc.contains("objective")) {
      const json& o = doc["objective"];
      if (!o.is_string() || (o != "sum" && o != "max"))
        fail(key_line("objective"), "'objective' must be \"sum\" or \"max\"");
      fleet.objective = o.get<std::string>();
    }
    if (doc.contains("max_route_length")) {
      const double l =
          number(doc["max_route_length"], key_line("max_route_length"), "'max_route_length'");
      if (!(l > 0.0)) fail(key_line("max_route_length"), "'max_route_length' must be > 0");
      fleet.max_route_length = l;
    }
    if (doc.contains("speed")) {
      fleet.timing.speed = number(doc["speed"], key_line("speed"), "'speed'");
      if (!(fleet.timing.speed > 0.0)) fail(key_line("speed"), "'speed' must be > 0");
    }
    if (doc.contains("horizon")) {
      fleet.timing.horizon = number(doc["horizon"], key_line("horizon"), "'horizon'");
      if (!(fleet.timing.horizon >= 0.0)) fail(key_line("horizon"), "'horizon' must be >= 0");
    }
    const bool has_depot = doc.contains("depot");
    const bool has_start = doc.contains("start"), has_end = doc.contains("end");
    if (doc.contains("closed") && !doc["closed"].is_boolean())
      fail(key_line("closed"), "'closed' must be true or false");
    const bool closed = doc.value("closed", true);
    if (has_depot && (has_start || has_end))
      fail(key_line(has_start ? "start" : "end"), "a depot and a start or end: give one of them");
    if (has_depot && !closed)
      fail(key_line("closed"),
           "a depot with \"closed\": false (use 'start' for a route that does "
           "not come back)");
    if (doc.contains("closed") && closed && (has_start || has_end))
      fail(key_line("closed"),
           "\"closed\": true with a start or end (a closed route needs a depot)");
    const bool open = has_start || has_end || !closed;

    // The envelope.
    double z_min = -INFINITY, z_max = INFINITY;
    if (doc.contains("envelope")) {
      const json& e = doc["envelope"];
      const int line = key_line("envelope");
      if (dimension_ != 3) fail(line, "'envelope' is for 3D problems");
      if (!e.is_object()) fail(line, "'envelope' must be an object");
      for (const auto& [key, value] : e.items()) {
        if (key == "z_min")
          z_min = number(value, line, "z_min");
        else if (key == "z_max")
          z_max = number(value, line, "z_max");
        else
          fail(line, "unknown envelope key '" + key + "'");
      }
      if (z_min > z_max) fail(line, "the envelope's z_min is above its z_max");
    }
    const bool held = z_min == z_max;

    // The route's own points (a held plane: they must lie on it, and the instance is 2D).
    auto route_point = [&](const std::string& key) {
      Point d = point(doc[key], dimension_, key_line(key), "'" + key + "'");
      if (held) {
        if (d.z != z_min)
          fail(key_line(key), "a " + key + " off the envelope's plane z = " + fmt(z_min) +
                                  " is not supported yet");
        d.z = 0.0;
      }
      return d;
    };
    std::vector<Target> targets;
    if (has_depot) targets.push_back(Target::depot(route_point("depot")));
    if (has_start) targets.push_back(Target::start(route_point("start")));
    if (!doc.contains("targets") || !doc["targets"].is_array() || doc["targets"].empty())
      fail(key_line("targets"), "'targets' must be a non-empty array");
    const json& list = doc["targets"];
    std::vector<Times> times;
    for (std::size_t k = 0; k < list.size(); ++k) {
      ShapePtr shape = read_target(list[k], k);
      times.push_back(read_times(list[k], k));
      if (dimension_ == 3 && held) {
        const std::string where = target_where(k);
        try {
          shape = shape->section_at(z_min);
        } catch (const InputError& e) {
          throw InputError(where + e.what());
        }
        if (!shape)
          throw InputError(where + "holding the plane z = " + fmt(z_min) +
                           " is supported for balls, points and cones with a vertical axis only");
      } else if (dimension_ == 3 && (std::isfinite(z_min) || std::isfinite(z_max))) {
        shape = shapes::clip_to_envelope(std::move(shape), z_min, z_max, target_where(k));
      }
      targets.emplace_back(std::move(shape));
    }
    if (has_end) targets.push_back(Target::end(route_point("end")));
    Problem p{Instance(std::move(targets), held ? 2 : dimension_, name_, open), dimension_,
              held ? std::optional<double>(z_min) : std::nullopt, name_, fleet};
    set_timing(p, times, !open && !has_depot);
    return p;
  }

 private:
  static std::string fmt(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }
  struct Times {
    double earliest = 0.0, latest = INFINITY, service = 0.0;
    bool window = false;
  };

  Times read_times(const json& t, std::size_t k) const {
    Times out;
    const int line = target_line(k);
    if (t.contains("window")) {
      const json& w = t["window"];
      if (!w.is_array() || w.size() != 2)
        fail(line, "target " + std::to_string(k) + ": 'window' must be [earliest, latest]");
      out.earliest = number(w[0], line, "target " + std::to_string(k) + ": the window's earliest");
      out.latest = number(w[1], line, "target " + std::to_string(k) + ": the window's latest");
      if (out.earliest > out.latest)
        fail(line, "target " + std::to_string(k) + ": the window's earliest is after its latest");
      out.window = true;
    }
    if (t.contains("service")) {
      out.service = number(t["service"], line, "target " + std::to_string(k) + ": 'service'");
      if (!(out.service >= 0.0))
        fail(line, "target " + std::to_string(k) + ": 'service' must be >= 0");
    }
    return out;
  }

  // The timing by instance id: windows and service times where a window or the horizon makes
  // times matter (service times alone change nothing). A cycle has no first stop to time from.
  void set_timing(Problem& p, const std::vector<Times>& times, bool cycle) const {
    Timing& timing = p.fleet.timing;
    bool windows = false, service = false;
    std::size_t first_window = 0;
    for (std::size_t k = 0; k < times.size(); ++k) {
      if (times[k].window && !windows) first_window = k;
      windows = windows || times[k].window;
      service = service || times[k].service > 0.0;
    }
    const bool horizon = std::isfinite(timing.horizon);
    if (cycle && (windows || horizon))
      fail(horizon ? key_line("horizon") : target_line(first_window),
           "windows or a horizon need a depot or a start (a cycle has no first stop)");
    if (!windows && !(service && horizon)) return;
    const std::size_t n = p.instance.size();
    timing.earliest.assign(n, 0.0);
    timing.latest.assign(n, INFINITY);
    timing.service.assign(n, 0.0);
    for (std::size_t k = 0; k < times.size(); ++k) {
      const int id = p.instance_id(static_cast<int>(k));
      timing.earliest[id] = times[k].earliest;
      timing.latest[id] = times[k].latest;
      timing.service[id] = times[k].service;
    }
  }

  std::string target_where(std::size_t k) const {
    return name_ + ":" + std::to_string(target_line(k)) + ": target " + std::to_string(k) + ": ";
  }

  class Keys final : public shapes::ShapeJson {
   public:
    Keys(const Reader& r, const json& t, std::size_t k) : r_(r), t_(t), k_(k) {}
    const json& get(const std::string& key) const {
      if (!t_.contains(key)) throw InputError(where() + "'" + key + "' is missing");
      return t_[key];
    }
    double number(const std::string& key) const override {
      const json& v = get(key);
      if (!v.is_number() || !std::isfinite(v.get<double>()))
        throw InputError(where() + "'" + key + "' must be a finite number");
      if (std::abs(v.get<double>()) > io::kLargestMagnitude)
        throw InputError(where() + "'" + key + "' is too large (more than 1e100 in magnitude)");
      return v.get<double>();
    }
    Point point(const std::string& key, int dimension) const override {
      const int d = dimension == 0 ? r_.dimension_ : dimension;
      try {
        return r_.point(get(key), d, r_.target_line(k_), "'" + key + "'");
      } catch (const InputError& e) {
        throw InputError(where() + strip(e.what()));
      }
    }
    std::vector<Point> points(const std::string& key, int dimension) const override {
      const json& v = get(key);
      if (!v.is_array()) throw InputError(where() + "'" + key + "' must be an array of points");
      std::vector<Point> out;
      for (const json& e : v) out.push_back(r_.point(e, dimension, r_.target_line(k_), "a vertex"));
      return out;
    }
    std::string where() const override { return r_.target_where(k_); }

   private:
    std::string strip(const std::string& message) const {  // drop "FILE:LINE: "
      const std::string prefix = r_.name_ + ":" + std::to_string(r_.target_line(k_)) + ": ";
      return message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message;
    }
    const Reader& r_;
    const json& t_;
    std::size_t k_;
  };

  ShapePtr read_target(const json& t, std::size_t k) const {
    const std::string where = target_where(k);
    if (!t.is_object()) throw InputError(where + "a target must be an object");
    if (!t.contains("type") || !t["type"].is_string())
      throw InputError(where + "'type' (point, disk, ball, cone or polygon) is required");
    const std::string type = t["type"].get<std::string>();
    const shapes::ShapeType* found = nullptr;
    for (const shapes::ShapeType& st : shapes::shape_types())
      if (st.name == type) found = &st;
    if (!found) throw InputError(where + "unknown target type '" + type + "'");
    if (found->dimension != 0 && found->dimension != dimension_)
      throw InputError(where + "a " + type + " belongs to a problem of dimension " +
                       std::to_string(found->dimension));
    for (const auto& [key, value] : t.items()) {
      (void)value;
      if (key == "type") continue;
      if (key == "window" || key == "service") continue;  // read_times
      if (std::find(found->keys.begin(), found->keys.end(), key) == found->keys.end())
        throw InputError(where + "unknown key '" + key + "' for a " + type);
    }
    return found->read(Keys(*this, t, k));
  }

  std::string name_, text_;
  io::JsonLines lines_;
  int dimension_ = 2;
};

}  // namespace

bool is_problem_json(const std::string& path) {
  std::ifstream in(path);
  char bom[3] = {};
  if (!(in.read(bom, 3) && bom[0] == '\xEF' && bom[1] == '\xBB' && bom[2] == '\xBF')) {
    in.clear();  // no UTF-8 byte-order mark: read from the start
    in.seekg(0);
  }
  char c = 0;
  while (in.get(c))
    if (!std::isspace(static_cast<unsigned char>(c))) return c == '{';
  return false;
}

Problem read_problem(std::istream& in, const std::string& name) {
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(name + ": read error");
  std::string text = buffer.str();
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // a UTF-8 byte-order mark
  return Reader(name, text).read();
}

Problem read_problem(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  return read_problem(in, path);
}

}  // namespace tspcn
