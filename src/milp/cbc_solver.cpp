#include "milp/cbc_solver.hpp"

#include <fmt/format.h>

#include <chrono>
#include <coin/CbcModel.hpp>
#include <coin/CbcSolver.hpp>
#include <coin/OsiClpSolverInterface.hpp>
#include <stdexcept>
#include <string>
#include <utility>

#include "milp/cbc_common.hpp"
#include "milp/child_process.hpp"

namespace tspcn::milp {
namespace {

// Runs in the child process.
std::string run_cbc(const Model& model, const CbcOptions& options) {
  const int n = static_cast<int>(model.variables().size());
  OsiClpSolverInterface solver;
  load_model(model, solver);
  solver.messageHandler()->setLogLevel(options.log ? 1 : 0);
  CbcModel cbc(solver);
  CbcSolverUsefulData data;
  CbcMain0(cbc, data);
  stop_on_request(cbc);
  if (!options.start.empty()) {
    if (static_cast<int>(options.start.size()) != n)
      throw std::invalid_argument("CBC start solution has the wrong size");
    std::vector<std::pair<std::string, double>> start;
    start.reserve(n);
    for (int j = 0; j < n; ++j) start.emplace_back(solver.getColName(j), options.start[j]);
    cbc.setMIPStart(start);
  }
  // Limits by the wall clock (CBC counts CPU seconds by default, which run slower than the clock
  // on a busy machine).
  std::vector<std::string> args = {"tspcn", "-timeMode=elapsed",
                                   fmt::format("-log={}", options.log ? 1 : 0),
                                   fmt::format("-slogLevel={}", options.log ? 1 : 0)};
  if (options.time_limit > 0.0) args.push_back(fmt::format("-seconds={:.6f}", options.time_limit));
  args.push_back("-solve");
  args.push_back("-quit");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  CbcMain1(
      static_cast<int>(argv.size()), argv.data(), cbc, [](CbcModel*, int) { return 0; }, data);
  return encode_answer(cbc, n);
}

}  // namespace

CbcResult solve_with_cbc(const Model& model, const CbcOptions& options) {
  if (!model.quadratics().empty())
    throw std::invalid_argument("CBC solves linear models only (this one has quadratic rows)");
  if (!options.start.empty() && options.start.size() != model.variables().size())
    throw std::invalid_argument("CBC start solution has the wrong size");
  const auto start = std::chrono::steady_clock::now();
  const ChildLimits limits = cbc_child_limits(options.time_limit, options.overrun, options.grace,
                                              options.stop, options.memory_mb);
  const ChildOutcome child = run_in_child([&] { return run_cbc(model, options); }, limits);
  CbcResult result = decode_answer(child, static_cast<int>(model.variables().size()));
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace tspcn::milp
