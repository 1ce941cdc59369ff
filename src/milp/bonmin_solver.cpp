#include "milp/bonmin_solver.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <BonBonminSetup.hpp>
#include <BonCbc.hpp>
#include <BonTMINLP.hpp>
#include <BonTNLPSolver.hpp>
#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <stdexcept>

#include "milp/child_process.hpp"

namespace tspcn::milp {
namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr double kIpoptInfinity = 1e19;

double finite(double v) {
  return std::isinf(v) ? (v > 0 ? kIpoptInfinity : -kIpoptInfinity) : v;
}

// One nonlinear row: its linear part, and either positive squares or a cone (squares of
// `cone`, minus the variable `apex`).
struct NonlinearRow {
  std::vector<Term> linear;
  std::vector<Term> squares;  // positive squares (a convex quadratic row)
  std::vector<int> cone;      // the cone's variables (empty: a quadratic row)
  int apex = -1;
  double upper = 0.0;
};

class ModelTminlp final : public Bonmin::TMINLP {
 public:
  ModelTminlp(const Model& model, double eps) : model_(model), eps_(eps) {
    for (const QuadraticConstraint& q : model.quadratics()) {
      NonlinearRow row;
      row.linear = q.linear;
      row.upper = q.upper;
      std::vector<Term> negative;
      for (const Term& s : q.squares) (s.coefficient < 0 ? negative : row.squares).push_back(s);
      if (!negative.empty()) {  // a cone: unit squares, one negative
        if (negative.size() != 1 || negative[0].coefficient != -1.0 || q.upper != 0.0 ||
            !q.linear.empty() || model.variables()[negative[0].variable].lower < 0.0)
          throw std::invalid_argument("solve_minlp: row " + q.name + " is not a convex cone");
        for (const Term& s : row.squares) {
          if (s.coefficient != 1.0)
            throw std::invalid_argument("solve_minlp: row " + q.name + " is not a convex cone");
          row.cone.push_back(s.variable);
        }
        row.squares.clear();
        row.apex = negative[0].variable;
        row.upper = eps_;
      }
      rows_.push_back(std::move(row));
    }
    // Jacobian: the linear rows, then the nonlinear rows (linear part, squares or cone, apex).
    const int linear_rows = static_cast<int>(model.constraints().size());
    for (int r = 0; r < linear_rows; ++r)
      for (const Term& t : model.constraints()[r].terms) jac_.push_back({r, t.variable});
    for (std::size_t k = 0; k < rows_.size(); ++k) {
      const int r = linear_rows + static_cast<int>(k);
      std::map<int, int> seen;
      auto add = [&](int v) {
        if (seen.emplace(v, static_cast<int>(jac_.size())).second) jac_.push_back({r, v});
      };
      for (const Term& t : rows_[k].linear) add(t.variable);
      for (const Term& t : rows_[k].squares) add(t.variable);
      for (int v : rows_[k].cone) add(v);
      if (rows_[k].apex >= 0) add(rows_[k].apex);
    }
    row_begin_.assign(linear_rows + rows_.size() + 1, 0);
    for (const auto& e : jac_) ++row_begin_[e.first + 1];
    for (std::size_t r = 1; r < row_begin_.size(); ++r) row_begin_[r] += row_begin_[r - 1];
    // Hessian (lower triangle): diagonal entries of the squares, the cones' blocks.
    for (const NonlinearRow& row : rows_) {
      for (const Term& t : row.squares) hess_index(t.variable, t.variable);
      for (int a : row.cone)
        for (int b : row.cone) hess_index(a, b);
    }
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    Ipopt::TNLP::IndexStyleEnum& style) override {
    n = static_cast<Index>(model_.variables().size());
    m = static_cast<Index>(model_.constraints().size() + rows_.size());
    nnz_jac = static_cast<Index>(jac_.size());
    nnz_h = static_cast<Index>(hess_.size());
    style = Ipopt::TNLP::C_STYLE;
    return true;
  }
  bool get_variables_types(Index n, VariableType* types) override {
    for (Index i = 0; i < n; ++i) {
      const Variable& v = model_.variables()[i];
      types[i] = !v.integer ? CONTINUOUS : (v.lower == 0.0 && v.upper == 1.0 ? BINARY : INTEGER);
    }
    return true;
  }
  bool get_variables_linearity(Index n, Ipopt::TNLP::LinearityType* types) override {
    std::vector<char> nonlinear(n, 0);
    for (const NonlinearRow& row : rows_) {
      for (const Term& t : row.squares) nonlinear[t.variable] = 1;
      for (int v : row.cone) nonlinear[v] = 1;
    }
    for (Index i = 0; i < n; ++i)
      types[i] = nonlinear[i] ? Ipopt::TNLP::NON_LINEAR : Ipopt::TNLP::LINEAR;
    return true;
  }
  bool get_constraints_linearity(Index m, Ipopt::TNLP::LinearityType* types) override {
    const Index linear_rows = static_cast<Index>(model_.constraints().size());
    for (Index r = 0; r < m; ++r)
      types[r] = r < linear_rows ? Ipopt::TNLP::LINEAR : Ipopt::TNLP::NON_LINEAR;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index i = 0; i < n; ++i) {
      xl[i] = finite(model_.variables()[i].lower);
      xu[i] = finite(model_.variables()[i].upper);
    }
    const Index linear_rows = static_cast<Index>(model_.constraints().size());
    for (Index r = 0; r < m; ++r) {
      if (r < linear_rows) {
        gl[r] = finite(model_.constraints()[r].lower);
        gu[r] = finite(model_.constraints()[r].upper);
      } else {
        gl[r] = -kIpoptInfinity;
        gu[r] = rows_[r - linear_rows].upper;
      }
    }
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    for (Index i = 0; i < n; ++i) {  // inside the bounds, else 0
      const Variable& v = model_.variables()[i];
      x[i] = std::clamp(0.0, finite(v.lower), finite(v.upper));
      if (std::isfinite(v.lower) && std::isfinite(v.upper)) x[i] = 0.5 * (v.lower + v.upper);
    }
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    f = 0.0;
    for (Index i = 0; i < n; ++i) f += model_.variables()[i].objective * x[i];
    return true;
  }
  bool eval_grad_f(Index n, const Number*, bool, Number* g) override {
    for (Index i = 0; i < n; ++i) g[i] = model_.variables()[i].objective;
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    for (Index r = 0; r < m; ++r) eval_row(r, x, g[r]);
    return true;
  }
  bool eval_gi(Index, const Number* x, bool, Index r, Number& g) override {
    eval_row(r, x, g);
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index m, Index, Index* rows, Index* cols,
                  Number* values) override {
    if (!values) {
      for (std::size_t k = 0; k < jac_.size(); ++k)
        rows[k] = jac_[k].first, cols[k] = jac_[k].second;
      return true;
    }
    for (Index r = 0; r < m; ++r) row_gradient(r, x, values + row_begin_[r]);
    return true;
  }
  bool eval_grad_gi(Index, const Number* x, bool, Index r, Index& count, Index* cols,
                    Number* values) override {
    const int begin = row_begin_[r], end = row_begin_[r + 1];
    count = end - begin;
    if (!values) {
      for (int k = begin; k < end; ++k) cols[k - begin] = jac_[k].second;
      return true;
    }
    row_gradient(r, x, values);
    return true;
  }
  bool eval_h(Index, const Number* x, bool, Number, Index, const Number* lambda, bool, Index,
              Index* rows, Index* cols, Number* values) override {
    if (!values) {
      for (const auto& [pair, k] : hess_map_) rows[k] = pair.first, cols[k] = pair.second;
      return true;
    }
    std::fill(values, values + hess_.size(), 0.0);
    const std::size_t linear_rows = model_.constraints().size();
    for (std::size_t q = 0; q < rows_.size(); ++q) {
      const NonlinearRow& row = rows_[q];
      const double l = lambda[linear_rows + q];
      for (const Term& t : row.squares)
        values[hess_map_.at({t.variable, t.variable})] += l * 2.0 * t.coefficient;
      if (row.apex >= 0) {
        const double norm = cone_norm(row, x);
        for (int a : row.cone)
          for (int b : row.cone) {
            if (a < b) continue;
            const double h = (a == b ? 1.0 / norm : 0.0) - x[a] * x[b] / (norm * norm * norm);
            values[hess_map_.at({a, b})] += l * h;
          }
      }
    }
    return true;
  }
  // The solution is read from Bonmin::Bab afterwards.
  void finalize_solution(Bonmin::TMINLP::SolverReturn, Index, const Number*, Number) override {}
  const BranchingInfo* branchingInfo() const override { return nullptr; }
  const SosInfo* sosConstraints() const override { return nullptr; }

 private:
  // Row r's Jacobian entries (jac_[row_begin_[r] ..]) into out[0 ..].
  void row_gradient(Index r, const Number* x, Number* out) const {
    const int begin = row_begin_[r], end = row_begin_[r + 1];
    std::fill(out, out + (end - begin), 0.0);
    const Index linear_rows = static_cast<Index>(model_.constraints().size());
    if (r < linear_rows) {
      int k = 0;
      for (const Term& t : model_.constraints()[r].terms) out[k++] = t.coefficient;
      return;
    }
    const NonlinearRow& row = rows_[r - linear_rows];
    auto at = [&](int v) -> Number& {  // a short row: a linear search
      int k = begin;
      while (jac_[k].second != v) ++k;
      return out[k - begin];
    };
    for (const Term& t : row.linear) at(t.variable) += t.coefficient;
    for (const Term& t : row.squares) at(t.variable) += 2.0 * t.coefficient * x[t.variable];
    if (row.apex >= 0) {
      const double norm = cone_norm(row, x);
      for (int v : row.cone) at(v) += x[v] / norm;
      at(row.apex) += -1.0;
    }
  }
  double cone_norm(const NonlinearRow& row, const Number* x) const {
    double s = eps_ * eps_;
    for (int v : row.cone) s += x[v] * x[v];
    return std::sqrt(s);
  }
  void eval_row(Index r, const Number* x, Number& g) const {
    const Index linear_rows = static_cast<Index>(model_.constraints().size());
    g = 0.0;
    if (r < linear_rows) {
      for (const Term& t : model_.constraints()[r].terms) g += t.coefficient * x[t.variable];
      return;
    }
    const NonlinearRow& row = rows_[r - linear_rows];
    for (const Term& t : row.linear) g += t.coefficient * x[t.variable];
    for (const Term& t : row.squares) g += t.coefficient * x[t.variable] * x[t.variable];
    if (row.apex >= 0) g += cone_norm(row, x) - x[row.apex];
  }
  void hess_index(int a, int b) {
    if (a < b) std::swap(a, b);
    if (hess_map_.emplace(std::make_pair(a, b), static_cast<int>(hess_.size())).second)
      hess_.push_back({a, b});
  }

  const Model& model_;
  double eps_;
  std::vector<NonlinearRow> rows_;
  std::vector<std::pair<int, int>> jac_, hess_;  // jac_ row by row, rows in order
  std::vector<int> row_begin_;
  std::map<std::pair<int, int>, int> hess_map_;
};

// Bonmin's Cbc loop prints its messages whatever its log levels say: without `log`, stdout goes
// to /dev/null while it runs (and comes back when this goes out of scope).
class QuietStdout {
 public:
  explicit QuietStdout(bool quiet) {
    if (!quiet) return;
    std::cout.flush();
    std::fflush(stdout);
    saved_ = dup(STDOUT_FILENO);
    const int null = open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null >= 0) dup2(null, STDOUT_FILENO);
    if (null >= 0) close(null);
  }
  ~QuietStdout() {
    if (saved_ < 0) return;
    std::cout.flush();
    std::fflush(stdout);
    dup2(saved_, STDOUT_FILENO);
    close(saved_);
  }
  QuietStdout(const QuietStdout&) = delete;
  QuietStdout& operator=(const QuietStdout&) = delete;

 private:
  int saved_ = -1;
};

// Runs in the child process.
MinlpResult solve_here(const Model& model, const MinlpOptions& options) {
  Ipopt::SmartPtr<ModelTminlp> tminlp = new ModelTminlp(model, options.cone_epsilon);
  Bonmin::BonminSetup bonmin;
  bonmin.initializeOptionsAndJournalist();
  auto opts = bonmin.options();
  opts->SetStringValue("bonmin.algorithm", options.algorithm);
  opts->SetIntegerValue("bonmin.bb_log_level", options.log ? 1 : 0);
  opts->SetIntegerValue("bonmin.nlp_log_level", 0);
  opts->SetIntegerValue("bonmin.lp_log_level", 0);
  opts->SetIntegerValue("bonmin.milp_log_level", 0);
  opts->SetIntegerValue("bonmin.oa_log_level", 0);
  opts->SetIntegerValue("print_level", 0);
  opts->SetStringValue("sb", "yes");  // no Ipopt banner
  if (options.time_limit > 0.0) {     // also each NLP's own limit: the root solve can be long
    opts->SetNumericValue("bonmin.time_limit", options.time_limit);
    opts->SetNumericValue("max_cpu_time", options.time_limit);
  }
  bonmin.initialize(Ipopt::GetRawPtr(tminlp));
  if (!options.log) {  // also the logs of the root and of Cbc's branch and bound
    bonmin.setIntParameter(Bonmin::BabSetupBase::BabLogLevel, 0);
    bonmin.setIntParameter(Bonmin::BabSetupBase::RootLogLevel, 0);
  }
  // A stop request becomes the SIGINT that Bonmin's branch and bound handles itself: it ends at
  // its next node with its best solution. (Failing the NLP evaluations instead makes Bonmin throw
  // through code that cannot pass an exception on: it aborts.)
  on_stop_request_also([] { std::raise(SIGINT); });
  Bonmin::Bab bb;
  MinlpResult out;
  try {
    const QuietStdout quiet(!options.log);
    bb(bonmin);
  } catch (Bonmin::TNLPSolver::UnsolvedError* e) {  // Bonmin throws it by pointer
    delete e;
    if (stop_requested()) return out;  // no answer: the caller asked for the stop
    throw std::runtime_error("Bonmin: an NLP could not be solved");
  }
  out.nodes = bb.numNodes();
  out.bound = bb.bestBound();
  if (bb.bestSolution()) {
    out.x.assign(bb.bestSolution(), bb.bestSolution() + model.variables().size());
    out.objective = bb.bestObj();
  }
  switch (bb.mipStatus()) {
    case Bonmin::Bab::FeasibleOptimal:
      out.status = "optimal";
      break;
    case Bonmin::Bab::ProvenInfeasible:
      out.status = "infeasible";
      break;
    case Bonmin::Bab::Feasible:
      out.status = "feasible";
      break;
    default:
      out.status = out.x.empty() ? "none" : "feasible";
      break;
  }
  return out;
}

// The answer of the Bonmin process: the status, the numbers, then the solution.
std::string encode(const MinlpResult& r) {
  AnswerWriter out;
  out.put_all(std::vector<char>(r.status.begin(), r.status.end()));
  out.put(r.objective).put(r.bound).put(r.nodes).put_all(r.x);
  return out.take();
}

MinlpResult decode(const std::string& bytes) {
  AnswerReader in(bytes, "Bonmin process");
  MinlpResult r;
  const std::vector<char> status = in.get_all<char>();
  r.status.assign(status.begin(), status.end());
  r.objective = in.get<double>();
  r.bound = in.get<double>();
  r.nodes = in.get<long>();
  r.x = in.get_all<double>();
  return r;
}

}  // namespace

MinlpResult solve_minlp(const Model& model, const MinlpOptions& options) {
  ChildLimits limits;
  limits.seconds = options.time_limit > 0.0 ? options.time_limit + 0.05 : 0.0;
  limits.stop = options.stop;
  limits.grace = 0.25;
  limits.memory_mb = options.memory_mb;
  const ChildOutcome child =
      run_in_child([&] { return encode(solve_here(model, options)); }, limits);
  if (child.end == ChildOutcome::End::failed)
    throw std::runtime_error("Bonmin failed: " + child.failure +
                             (child.failure == "out of memory" ? " (raise --memory-limit)" : ""));
  if (child.end == ChildOutcome::End::killed) return MinlpResult{};  // no answer in time
  MinlpResult r = decode(child.answer);
  if (child.asked && r.status == "optimal") r.status = "feasible";  // stopped: proves nothing
  return r;
}

}  // namespace tspcn::milp
