#include "seed_models/arc_model.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace tspcn::seed_models {

int ArcModel::add_arc(std::string name, double cost, int from, int to) {
  const int v = model.add_binary(std::move(name), cost);
  pad();
  tail[v] = from;
  head[v] = to;
  return v;
}

void ArcModel::pad() {
  tail.resize(model.variables().size(), -1);
  head.resize(model.variables().size(), -1);
}

std::vector<int> successors(const ArcModel& arcs, const std::vector<double>& values) {
  std::vector<int> next(arcs.targets, -1);
  for (std::size_t v = 0; v < values.size() && v < arcs.tail.size(); ++v)
    if (arcs.tail[v] >= 0 && values[v] > 0.5) next[arcs.tail[v]] = arcs.head[v];
  for (int i = 0; i < arcs.targets; ++i)
    if (next[i] < 0) throw std::runtime_error("MILP solution leaves a target unvisited");
  return next;
}

std::vector<std::vector<int>> cycles(const std::vector<int>& successor) {
  const int n = static_cast<int>(successor.size());
  std::vector<char> seen(n, 0);
  std::vector<std::vector<int>> out;
  for (int s = 0; s < n; ++s) {
    if (seen[s]) continue;
    std::vector<int> cycle;
    for (int i = s; !seen[i]; i = successor[i]) {
      seen[i] = 1;
      cycle.push_back(i);
    }
    out.push_back(std::move(cycle));
  }
  return out;
}

void add_subtour_cut(ArcModel& arcs, const std::vector<int>& cycle) {
  std::vector<char> in(arcs.targets, 0);
  for (int i : cycle) in[i] = 1;
  milp::Constraint cut{"subtour_" + std::to_string(arcs.model.constraints().size()),
                       {},
                       -milp::kInfinity,
                       static_cast<double>(cycle.size()) - 1.0};
  for (std::size_t v = 0; v < arcs.tail.size(); ++v)
    if (arcs.tail[v] >= 0 && in[arcs.tail[v]] && in[arcs.head[v]])
      cut.terms.push_back({static_cast<int>(v), 1.0});
  arcs.model.add_constraint(std::move(cut));
}

std::vector<int> patch_cycles(std::vector<std::vector<int>> parts,
                              const std::function<double(int, int)>& cost) {
  while (parts.size() > 1) {
    // Merge the first cycle with the cheapest partner: remove a -> a' (first) and b -> b'
    // (partner), add a -> b' and b -> a'.
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_part = 1, best_a = 0, best_b = 0;
    const auto& first = parts[0];
    for (std::size_t p = 1; p < parts.size(); ++p)
      for (std::size_t a = 0; a < first.size(); ++a)
        for (std::size_t b = 0; b < parts[p].size(); ++b) {
          const int u = first[a], u_next = first[(a + 1) % first.size()];
          const int w = parts[p][b], w_next = parts[p][(b + 1) % parts[p].size()];
          const double delta =
              cost(u, w_next) + cost(w, u_next) - cost(u, u_next) - cost(w, w_next);
          if (delta < best) best = delta, best_part = p, best_a = a, best_b = b;
        }
    const auto& other = parts[best_part];
    std::vector<int> merged(first.begin(), first.begin() + best_a + 1);
    for (std::size_t s = 1; s <= other.size(); ++s)
      merged.push_back(other[(best_b + s) % other.size()]);
    merged.insert(merged.end(), first.begin() + best_a + 1, first.end());
    parts.erase(parts.begin() + best_part);
    parts[0] = std::move(merged);
  }
  std::vector<int> order = parts.empty() ? std::vector<int>{} : parts[0];
  const auto zero = std::find(order.begin(), order.end(), 0);
  std::rotate(order.begin(), zero, order.end());
  return order;
}

std::vector<int> order_from(const std::vector<int>& successor) {
  std::vector<int> order;
  int i = 0;
  do {
    order.push_back(i);
    i = successor[i];
  } while (i != 0 && order.size() <= successor.size());
  return order;
}

}  // namespace tspcn::seed_models
