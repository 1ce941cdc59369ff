// A first visiting order: the targets sorted along a Hilbert curve over their centers.
#pragma once

#include <vector>

#include "tspcn/instance.hpp"

namespace tspcn::heuristic {

/// The ids sorted along a Hilbert curve through the bounding box of their centers (x, y).
std::vector<int> space_filling_curve_order(const Instance& instance, std::vector<int> ids);

}  // namespace tspcn::heuristic
