// Readers for the benchmark formats (Mennell .cetsp, Behdani x-y files) and the native CSV.
#include <algorithm>
#include <cctype>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

#include "io/number_parser.hpp"
#include "tspcn/io.hpp"
#include "tspcn/shapes.hpp"

namespace tspcn {
namespace {

struct Line {
  int number;
  std::string text;  // trimmed, without the line end
};

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

std::vector<std::string> split_fields(const std::string& s, bool commas_too) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : s) {
    if (std::isspace(static_cast<unsigned char>(ch)) || (commas_too && ch == ',')) {
      if (!cur.empty()) out.push_back(std::move(cur)), cur.clear();
    } else {
      cur += ch;
    }
  }
  if (!cur.empty()) out.push_back(std::move(cur));
  return out;
}

[[noreturn]] void fail(const std::string& name, int line, const std::string& what) {
  throw InputError(name + ":" + std::to_string(line) + ": " + what);
}

double number_at(const std::string& name, int line, const std::string& field) {
  if (auto v = io::parse_finite_double(field)) {
    if (std::abs(*v) > io::kLargestMagnitude)
      fail(name, line, "'" + field + "' is too large (more than 1e100 in magnitude)");
    return *v;
  }
  fail(name, line, "'" + field + "' is not a finite number");
}

double checked_radius(const std::string& name, int line, double r) {
  if (r < 0.0) fail(name, line, "negative radius " + std::to_string(r));
  return r;
}

// A disk (z dropped) or, with --3d, a ball.
Target disk_target(Point c, double r, const ReadOptions& opt) {
  if (!opt.three_d) c.z = 0.0;
  return Target(opt.three_d ? shapes::ball(c, r) : shapes::disk(c, r));
}

Target depot_target(Point p, const ReadOptions& opt) {
  if (!opt.three_d) p.z = 0.0;
  return Target::depot(p);
}

// "//Depot is X, Y, Z" or "//Depot: X, Y, Z" (case-insensitive), as the benchmark files write it.
bool parse_depot_comment(const std::string& name, const Line& line, Point& depot) {
  static const std::regex head(R"(^//\s*depot(\s+is|:)?\s*(.*)$)", std::regex::icase);
  std::smatch m;
  if (!std::regex_match(line.text, m, head)) return false;
  const std::string rest = m[2].str();
  if (rest.empty() || !(std::isdigit(static_cast<unsigned char>(rest[0])) || rest[0] == '-' ||
                        rest[0] == '+' || rest[0] == '.'))
    return false;  // a comment about a depot, not a depot position
  std::vector<std::string> parts;
  std::stringstream ss(rest);
  std::string part;
  while (std::getline(ss, part, ',')) parts.push_back(trim(part));
  if (parts.size() != 3) fail(name, line.number, "depot comment must be '//Depot: X, Y, Z'");
  depot = {number_at(name, line.number, parts[0]), number_at(name, line.number, parts[1]),
           number_at(name, line.number, parts[2])};
  return true;
}

Instance read_mennell(const std::string& name, const std::vector<Line>& data,
                      const std::vector<Line>& comments, const ReadOptions& opt) {
  std::vector<Target> targets;
  std::optional<Point> depot;
  int depot_line = 0;
  for (const Line& c : comments) {
    Point p;
    if (!parse_depot_comment(name, c, p)) continue;
    if (depot)
      fail(name, c.number,
           "a second depot comment (the first is on line " + std::to_string(depot_line) + ")");
    depot = p, depot_line = c.number;
  }
  if (depot && !opt.no_depot) targets.push_back(depot_target(*depot, opt));
  for (const Line& l : data) {
    const auto f = split_fields(l.text, true);
    if (f.size() < 4 || f.size() > 5)
      fail(name, l.number,
           "expected 'x y z r [demand]', found " + std::to_string(f.size()) + " fields");
    const Point c{number_at(name, l.number, f[0]), number_at(name, l.number, f[1]),
                  number_at(name, l.number, f[2])};
    double r = checked_radius(name, l.number, number_at(name, l.number, f[3]));
    if (f.size() == 5) number_at(name, l.number, f[4]);  // demand: unused, but must be a number
    if (opt.radius) r = *opt.radius;
    targets.push_back(disk_target(c, r, opt));
  }
  return Instance(std::move(targets), opt.three_d ? 3 : 2, name);
}

Instance read_behdani(const std::string& name, const std::vector<Line>& data,
                      const ReadOptions& opt) {
  if (!opt.radius) fail(name, data.front().number, "this format gives no radius; pass --radius R");
  std::vector<Target> targets;
  bool first = true;
  for (const Line& l : data) {
    const auto f = split_fields(l.text, true);
    if (f.size() != 2) fail(name, l.number, "expected 'x y'");
    const Point p{number_at(name, l.number, f[0]), number_at(name, l.number, f[1]), 0.0};
    if (first) {
      first = false;
      if (!opt.no_depot) targets.push_back(depot_target(p, opt));
      continue;
    }
    targets.push_back(disk_target(p, *opt.radius, opt));
  }
  return Instance(std::move(targets), opt.three_d ? 3 : 2, name);
}

// Native CSV: a header naming the columns x, y, [z,] r and optionally type (disk|depot).
Instance read_csv(const std::string& name, const std::vector<Line>& data, const ReadOptions& opt) {
  std::vector<std::string> header;
  for (const auto& h : split_fields(data.front().text, true)) {
    std::string lower = h;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    header.push_back(lower);
  }
  auto column = [&](const std::string& key) -> int {
    auto it = std::find(header.begin(), header.end(), key);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  const int cx = column("x"), cy = column("y"), cz = column("z"), cr = column("r"),
            ctype = column("type");
  if (cx < 0 || cy < 0 || (cr < 0 && !opt.radius))
    fail(name, data.front().number, "CSV header must name the columns x, y and r");
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] != "x" && header[i] != "y" && header[i] != "z" && header[i] != "r" &&
        header[i] != "type")
      fail(name, data.front().number, "unknown CSV column '" + header[i] + "'");
  std::vector<Target> targets;
  std::optional<Target> depot;
  for (std::size_t k = 1; k < data.size(); ++k) {
    const Line& l = data[k];
    const auto f = split_fields(l.text, true);
    if (f.size() != header.size())
      fail(name, l.number,
           "expected " + std::to_string(header.size()) + " fields, found " +
               std::to_string(f.size()));
    const Point c{number_at(name, l.number, f[cx]), number_at(name, l.number, f[cy]),
                  cz >= 0 ? number_at(name, l.number, f[cz]) : 0.0};
    double r = cr >= 0 ? checked_radius(name, l.number, number_at(name, l.number, f[cr])) : 0.0;
    const std::string type = ctype >= 0 ? f[ctype] : "disk";
    if (type == "depot") {
      if (depot) fail(name, l.number, "a second depot");
      if (r != 0.0) fail(name, l.number, "the depot must have radius 0");
      depot = depot_target(c, opt);
      continue;
    }
    if (type != "disk") fail(name, l.number, "type must be 'disk' or 'depot', not '" + type + "'");
    if (opt.radius) r = *opt.radius;
    targets.push_back(disk_target(c, r, opt));
  }
  if (depot && !opt.no_depot) targets.insert(targets.begin(), *depot);
  return Instance(std::move(targets), opt.three_d ? 3 : 2, name);
}

}  // namespace

static Instance read_closed(std::istream& in, const std::string& name, const ReadOptions& opt) {
  if (opt.radius &&
      !(std::isfinite(*opt.radius) && *opt.radius >= 0.0 && *opt.radius <= io::kLargestMagnitude))
    throw InputError(name + ": --radius must be a finite number >= 0 (at most 1e100)");
  std::vector<Line> data, comments;
  int hash_comment = 0;  // the first `#` line: the native format's comments only
  std::string raw;
  int number = 0;
  while (std::getline(in, raw)) {
    ++number;
    if (number == 1 && raw.rfind("\xEF\xBB\xBF", 0) == 0) raw.erase(0, 3);  // a UTF-8 BOM
    // A CR ends a line only before the LF (CRLF): one inside a line is refused rather than read
    // as a space, as the independent checker reads it as a line end (found by tests/mutation/run).
    if (const auto cr = raw.find('\r'); cr != std::string::npos && cr + 1 < raw.size())
      fail(name, number, "a carriage return (CR) inside the line");
    // So are the other characters that end a line for the checker (Python's splitlines): vertical
    // tab, form feed, the file/group/record separators, NEL, and the line and paragraph separators.
    for (const char* breaker :
         {"\x0b", "\x0c", "\x1c", "\x1d", "\x1e", "\xC2\x85", "\xE2\x80\xA8", "\xE2\x80\xA9"})
      if (raw.find(breaker) != std::string::npos)
        fail(name, number,
             "a line-breaking control character (form feed, vertical tab, ...) inside the line");
    std::string s = trim(raw);
    if (s.empty()) continue;
    if (s.rfind("//", 0) == 0) {
      comments.push_back({number, s});
    } else if (s[0] == '#') {
      if (hash_comment == 0) hash_comment = number;  // native-format comment
    } else {
      data.push_back({number, s});
    }
  }
  if (in.bad()) throw InputError(name + ": read error");
  if (data.empty()) throw InputError(name + ": no data lines (empty file?)");
  const auto first = split_fields(data.front().text, true);
  if (first.empty()) fail(name, data.front().number, "no fields, only separators");
  std::string lead = first.front();
  std::transform(lead.begin(), lead.end(), lead.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  const bool header = lead == "x" || lead == "y" || lead == "z" || lead == "r" || lead == "type";
  if (header) {
    if (data.size() < 2) fail(name, data.front().number, "CSV header but no data rows");
    return read_csv(name, data, opt);
  }
  if (hash_comment > 0)
    fail(name, hash_comment,
         "'#' comments are for the CSV format with a header; Mennell and Behdani files use '//'");
  if (first.size() >= 4) return read_mennell(name, data, comments, opt);
  if (first.size() == 2) return read_behdani(name, data, opt);
  fail(name, data.front().number,
       "unknown format: expected 'x y z r [demand]' (Mennell), 'x y' (Behdani) or a CSV header");
}

// The route the options ask for: a closed tour, or an open path from the depot (or the start,
// or a free start) to the end (or a free end).
static Instance with_route(Instance closed, const std::string& name, const ReadOptions& opt) {
  if (!opt.open && !opt.start && !opt.end) return closed;
  std::vector<Target> targets = closed.targets();
  const bool depot = closed.has_depot();
  if (opt.start && depot)
    throw InputError(name +
                     ": --start with a depot in the file: the route starts at the depot "
                     "(add --no-depot to start elsewhere)");
  auto checked = [&](Point p, const char* flag) {
    if (!opt.three_d && p.z != 0.0)
      throw InputError(name + ": " + flag + " has a z, but the instance is 2D (add --3d)");
    return p;
  };
  if (depot) targets.front() = Target::start(targets.front().anchor());
  if (opt.start) targets.insert(targets.begin(), Target::start(checked(*opt.start, "--start")));
  if (opt.end) targets.push_back(Target::end(checked(*opt.end, "--end")));
  return Instance(std::move(targets), closed.dimension(), closed.name(), true);
}

Instance read_instance(std::istream& in, const std::string& name, const ReadOptions& opt) {
  return with_route(read_closed(in, name, opt), name, opt);
}

Instance read_instance(const std::string& path, const ReadOptions& opt) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  return read_instance(in, path, opt);
}

}  // namespace tspcn
