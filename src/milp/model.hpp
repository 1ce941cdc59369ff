// A mixed-integer program held in memory: what the paper's models are built as, what CBC solves
// and what the LP writer exports (internal).
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace tspcn::milp {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Term {
  int variable;
  double coefficient;
};

struct Variable {
  std::string name;
  double lower = 0.0, upper = kInfinity;
  double objective = 0.0;
  bool integer = false;
};

/// lower <= sum terms <= upper (equal bounds: an equation).
struct Constraint {
  std::string name;
  std::vector<Term> terms;
  double lower = -kInfinity, upper = kInfinity;
};

/// sum linear + sum squares[i].coefficient * x_i^2 <= upper: convex when the squares with a
/// negative coefficient form a second-order cone (x^2 + y^2 - t^2 <= 0 with t >= 0).
struct QuadraticConstraint {
  std::string name;
  std::vector<Term> linear, squares;
  double upper = 0.0;
};

/// A minimisation problem. Names must be unique LP identifiers (letters, digits, '_').
class Model {
 public:
  int add_variable(Variable v) {
    variables_.push_back(std::move(v));
    return static_cast<int>(variables_.size()) - 1;
  }
  int add_binary(std::string name, double objective) {
    return add_variable({std::move(name), 0.0, 1.0, objective, true});
  }
  void add_constraint(Constraint c) { constraints_.push_back(std::move(c)); }
  void add_quadratic(QuadraticConstraint q) { quadratics_.push_back(std::move(q)); }

  const std::vector<Variable>& variables() const { return variables_; }
  const std::vector<Constraint>& constraints() const { return constraints_; }
  const std::vector<QuadraticConstraint>& quadratics() const { return quadratics_; }
  std::size_t binary_count() const {
    std::size_t n = 0;
    for (const auto& v : variables_) n += v.integer;
    return n;
  }

 private:
  std::vector<Variable> variables_;
  std::vector<Constraint> constraints_;
  std::vector<QuadraticConstraint> quadratics_;
};

}  // namespace tspcn::milp
