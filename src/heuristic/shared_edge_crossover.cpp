#include "heuristic/shared_edge_crossover.hpp"

#include <algorithm>
#include <limits>

namespace tspcn::heuristic {

std::vector<int> shared_edge_crossover(const TourState& a, const TourState& b,
                                       const NeighborLists& neighbors, std::mt19937_64& rng) {
  const int n = a.size();
  auto shared = [&](int u, int v) { return b.succ(u) == v || b.pred(u) == v; };
  int start = -1;  // a position right after an edge of `a` that `b` lacks
  for (int k = 0; k < n && start < 0; ++k)
    if (!shared(a.at(k), a.at((k + 1) % n))) start = (k + 1) % n;
  if (start < 0) return {};
  // The paths: runs of `a` from `start` on, split where an edge is not shared; path f is
  // sequence[begin[f] .. begin[f + 1] - 1].
  std::vector<int> sequence(n), begin;
  for (int k = 0; k < n; ++k) {
    sequence[k] = a.at((start + k) % n);
    if (k == 0 || !shared(sequence[k - 1], sequence[k])) begin.push_back(k);
  }
  const int paths = static_cast<int>(begin.size());
  begin.push_back(n);
  const int id_bound = *std::max_element(sequence.begin(), sequence.end()) + 1;
  std::vector<int> path_of(id_bound, -1);  // for a path's two ends only
  for (int f = 0; f < paths; ++f)
    path_of[sequence[begin[f]]] = path_of[sequence[begin[f + 1] - 1]] = f;
  std::vector<char> used(paths, 0);
  std::vector<int> child;
  child.reserve(n);
  // Appends path f entered at its end `entry` (forwards from its first target, else backwards);
  // returns the target it leaves from.
  auto append = [&](int f, int entry) {
    used[f] = 1;
    const int first = begin[f], last = begin[f + 1] - 1;
    if (sequence[first] == entry)
      for (int k = first; k <= last; ++k) child.push_back(sequence[k]);
    else
      for (int k = last; k >= first; --k) child.push_back(sequence[k]);
    return child.back();
  };
  const int first_path = std::uniform_int_distribution<int>(0, paths - 1)(rng);
  int at = append(first_path, sequence[begin[first_path]]);
  for (int joined = 1; joined < paths; ++joined) {
    const Point from = a.point(at);
    int best = -1;
    double best_distance = std::numeric_limits<double>::infinity();
    auto consider = [&](int end) {
      if (end >= id_bound || path_of[end] < 0 || used[path_of[end]]) return;
      const double d = distance(from, a.point(end));
      if (d < best_distance) best = end, best_distance = d;
    };
    for (int nb : neighbors.of(at)) consider(nb);
    if (best < 0)
      for (int f = 0; f < paths; ++f)
        if (!used[f]) consider(sequence[begin[f]]), consider(sequence[begin[f + 1] - 1]);
    at = append(path_of[best], best);
  }
  return child;
}

}  // namespace tspcn::heuristic
