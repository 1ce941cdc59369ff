#include "milp/lp_writer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <ostream>
#include <sstream>

namespace tspcn::milp {
namespace {

// LP files have a line limit (CPLEX: 510 characters); long sums are wrapped.
constexpr std::size_t kLineWidth = 200;

std::string number(double v) {
  return fmt::format("{:.17g}", v);
}

class LineWrapper {
 public:
  explicit LineWrapper(std::ostream& out) : out_(out) {}
  void put(const std::string& token) {
    if (width_ + token.size() + 1 > kLineWidth) {
      out_ << "\n   ";
      width_ = 3;
    }
    out_ << ' ' << token;
    width_ += token.size() + 1;
  }
  void start(const std::string& head) {
    out_ << ' ' << head;
    width_ = head.size() + 1;
  }
  void end() { out_ << '\n'; }

 private:
  std::ostream& out_;
  std::size_t width_ = 0;
};

// Writes "3 x + y - 2.5 z" (with `suffix` after each name, e.g. " ^2"); an empty sum as "0 x"
// for the first variable, which every reader accepts.
void put_terms(LineWrapper& line, const Model& model, const std::vector<Term>& terms,
               const char* suffix) {
  bool first = true;
  for (const Term& t : terms) {
    if (t.coefficient == 0.0) continue;
    const bool negative = t.coefficient < 0;
    const double a = std::fabs(t.coefficient);
    line.put(fmt::format("{}{}{}{}", first ? (negative ? "-" : "") : (negative ? "- " : "+ "),
                         a == 1.0 ? "" : number(a) + " ", model.variables()[t.variable].name,
                         suffix));
    first = false;
  }
  if (first && !model.variables().empty()) line.put("0 " + model.variables()[0].name + suffix);
}

}  // namespace

void write_lp(std::ostream& out, const Model& model, const std::string& comment) {
  std::istringstream lines(comment);
  for (std::string l; std::getline(lines, l);) out << "\\ " << l << '\n';
  LineWrapper line(out);
  out << "Minimize\n";
  std::vector<Term> objective;
  for (std::size_t i = 0; i < model.variables().size(); ++i)
    if (model.variables()[i].objective != 0.0)
      objective.push_back({static_cast<int>(i), model.variables()[i].objective});
  line.start("obj:");
  put_terms(line, model, objective, "");
  line.end();
  out << "Subject To\n";
  for (const Constraint& c : model.constraints()) {
    auto row = [&](const std::string& name, const char* sense, double rhs) {
      line.start(name + ":");
      put_terms(line, model, c.terms, "");
      line.put(fmt::format("{} {}", sense, number(rhs)));
      line.end();
    };
    if (c.lower == c.upper) {
      row(c.name, "=", c.lower);
    } else {
      const bool both = std::isfinite(c.lower) && std::isfinite(c.upper);
      if (std::isfinite(c.lower)) row(both ? c.name + "_lo" : c.name, ">=", c.lower);
      if (std::isfinite(c.upper)) row(both ? c.name + "_up" : c.name, "<=", c.upper);
    }
  }
  for (const QuadraticConstraint& q : model.quadratics()) {
    line.start(q.name + ":");
    if (!q.linear.empty()) put_terms(line, model, q.linear, "");
    line.put(q.linear.empty() ? "[" : "+ [");
    put_terms(line, model, q.squares, " ^2");
    line.put(fmt::format("] <= {}", number(q.upper)));
    line.end();
  }
  out << "Bounds\n";
  for (const Variable& v : model.variables()) {
    if (v.integer && v.lower == 0.0 && v.upper == 1.0) continue;  // listed under Binaries
    const bool lo = std::isfinite(v.lower), up = std::isfinite(v.upper);
    if (!lo && !up)
      out << ' ' << v.name << " free\n";
    else if (lo && up && v.lower == v.upper)
      out << ' ' << v.name << " = " << number(v.lower) << '\n';
    else if (!lo)
      out << " -inf <= " << v.name << " <= " << number(v.upper) << '\n';
    else if (up)
      out << ' ' << number(v.lower) << " <= " << v.name << " <= " << number(v.upper) << '\n';
    else if (v.lower != 0.0)
      out << ' ' << v.name << " >= " << number(v.lower) << '\n';
  }
  bool header = false;
  for (const Variable& v : model.variables()) {
    if (!(v.integer && v.lower == 0.0 && v.upper == 1.0)) continue;
    if (!header) out << "Binaries\n", header = true;
    out << ' ' << v.name << '\n';
  }
  header = false;
  for (const Variable& v : model.variables()) {
    if (!v.integer || (v.lower == 0.0 && v.upper == 1.0)) continue;
    if (!header) out << "Generals\n", header = true;
    out << ' ' << v.name << '\n';
  }
  out << "End\n";
}

}  // namespace tspcn::milp
