// Writes a Model in CPLEX LP format, readable by CPLEX, Gurobi, CBC, HiGHS, SCIP (internal).
#pragma once

#include <iosfwd>
#include <string>

#include "milp/model.hpp"

namespace tspcn::milp {

/// `comment` lines are written first, each prefixed with "\ ". Coefficients use 17 significant
/// digits; quadratic constraints are written as "name: lin + [ a x ^2 + ... ] <= rhs".
void write_lp(std::ostream& out, const Model& model, const std::string& comment = {});

}  // namespace tspcn::milp
