#include "tour/changed_arcs.hpp"

#include <algorithm>

namespace tspcn::tour {

std::vector<Arc> changed_arcs(std::span<const int> positions, int m, int join,
                              const std::function<int(int, int)>& margin) {
  std::vector<Arc> arcs;
  if (positions.empty() || m <= 0) return arcs;
  const int p = static_cast<int>(positions.size());
  // Start after the widest cyclic gap: the clusters then follow one another without wrapping.
  int widest = m - positions[p - 1] + positions[0], start = 0;
  for (int i = 1; i < p; ++i)
    if (positions[i] - positions[i - 1] > widest)
      widest = positions[i] - positions[i - 1], start = i;
  // Unwrapped positions: positions[start] <= u < positions[start] + m.
  auto unwrapped = [&](int i) {
    const int k = positions[(start + i) % p];
    return k < positions[start] ? k + m : k;
  };
  for (int i = 0; i < p;) {
    int j = i;
    while (j + 1 < p && unwrapped(j + 1) - unwrapped(j) <= join) ++j;
    const int first = unwrapped(i), last = unwrapped(j);
    const int before = margin(first % m, -1), after = margin(last % m, +1);
    Arc arc{first - before, last - first + 1 + before + after};
    if (!arcs.empty() && arc.first <= arcs.back().first + arcs.back().count) {  // they meet
      Arc& back = arcs.back();
      back.count = std::max(back.first + back.count, arc.first + arc.count) - back.first;
    } else {
      arcs.push_back(arc);
    }
    i = j + 1;
  }
  // The last arc may reach round to the first one.
  while (arcs.size() > 1 && arcs.back().first + arcs.back().count >= arcs.front().first + m) {
    Arc& front = arcs.front();
    const int end = std::max(front.first + front.count, arcs.back().first + arcs.back().count - m);
    front.first = arcs.back().first - m;
    front.count = end - front.first;
    arcs.pop_back();
  }
  if (total_count(arcs) >= m || (arcs.size() == 1 && arcs[0].count >= m)) return {Arc{0, m}};
  for (Arc& arc : arcs) arc.first = ((arc.first % m) + m) % m;
  return arcs;
}

int total_count(std::span<const Arc> arcs) {
  int total = 0;
  for (const Arc& arc : arcs) total += arc.count;
  return total;
}

}  // namespace tspcn::tour
