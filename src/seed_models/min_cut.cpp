#include "seed_models/min_cut.hpp"

#include <algorithm>

namespace tspcn::seed_models {

std::vector<Cut> light_cuts(const std::vector<double>& weight, int n, double below) {
  std::vector<Cut> found;
  if (n < 2) return found;
  std::vector<double> w(weight);
  std::vector<std::vector<int>> members(n);
  for (int i = 0; i < n; ++i) members[i] = {i};
  std::vector<int> alive(n);
  for (int i = 0; i < n; ++i) alive[i] = i;
  std::vector<double> key(n);
  std::vector<char> added(n);
  while (alive.size() > 1) {
    // Maximum-adjacency order; the last two vertices s, t give the cut of the phase.
    std::fill(added.begin(), added.end(), 0);
    for (int v : alive) key[v] = 0.0;
    int prev = -1, last = -1;
    for (std::size_t step = 0; step < alive.size(); ++step) {
      int pick = alive[0];
      bool none = true;
      for (int v : alive)
        if (!added[v] && (none || key[v] > key[pick])) pick = v, none = false;
      added[pick] = 1;
      prev = last;
      last = pick;
      if (step + 1 == alive.size()) break;
      for (int v : alive)
        if (!added[v]) key[v] += w[pick * n + v];
    }
    if (key[last] < below) found.push_back({members[last], key[last]});
    // Merge last into prev.
    for (int v : alive) {
      w[prev * n + v] += w[last * n + v];
      w[v * n + prev] = w[prev * n + v];
    }
    w[prev * n + prev] = 0.0;
    members[prev].insert(members[prev].end(), members[last].begin(), members[last].end());
    alive.erase(std::find(alive.begin(), alive.end(), last));
  }
  return found;
}

}  // namespace tspcn::seed_models
