// Exports the paper's models for other solvers (CPLEX, Gurobi, SCIP, HiGHS, CBC).
#pragma once

#include <iosfwd>
#include <string>

#include "tspcn/instance.hpp"

namespace tspcn {

/// Writes model "t0" (the exact model with second-order cone rows) or "t1" (phase one with
/// `arcs` points per circle and MTZ subtour constraints) in CPLEX LP format. Variable names:
/// p_i_j / x_i_j_k_l arcs, seq_i MTZ orders, u_i v_i points, dis_i_j distances (see
/// docs/paper-methods.md). Throws std::invalid_argument for an unknown model or bad `arcs`.
void export_model(std::ostream& out, const Instance& instance, const std::string& model,
                  int arcs = 4);

}  // namespace tspcn
