#include "heuristic/enumeration.hpp"

#include <algorithm>
#include <stdexcept>

#include "tspcn/fixed_order_optimizer.hpp"

namespace tspcn::heuristic {

SearchOutcome enumerate_orders(const Instance& instance, const std::vector<int>& ids) {
  if (ids.empty() || ids.size() > kMaxEnumerated)
    throw std::invalid_argument("enumerate_orders: too many targets");
  FixedOrderOptimizer optimizer(instance);
  SearchOutcome out;
  std::vector<int> order = ids;
  std::sort(order.begin() + 1, order.end());
  double bound = 1e300;
  out.length = 1e300;
  do {
    if (order.size() > 3 && order[1] > order.back()) continue;  // each cycle in one direction
    if (!instance.route().fits(order)) continue;                // an open route's locked edge apart
    const OrderOptimum r = optimizer.solve(order);
    ++out.statistics.optimizer_calls;
    out.statistics.newton_steps += r.newton_steps;
    bound = std::min(bound, r.lower_bound);
    if (r.length < out.length) {
      out.length = r.length;
      out.order = order;
      out.points = r.points;
    }
  } while (std::next_permutation(order.begin() + 1, order.end()));
  out.order_lower_bound = bound;
  out.stop_reason = "complete";
  return out;
}

}  // namespace tspcn::heuristic
