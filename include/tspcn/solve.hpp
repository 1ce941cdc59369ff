// The solve call: an instance, a stopping rule, a seed and parameters in; a result out.
#pragma once

#include "tspcn/instance.hpp"
#include "tspcn/solve_types.hpp"

namespace tspcn {

/// Solves the instance; throws std::invalid_argument for an unknown method or bad options.
SolveResult solve(const Instance& instance, const SolveOptions& options = {});

/// Semantic version of the library.
const char* version();

}  // namespace tspcn
