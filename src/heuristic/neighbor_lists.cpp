#include "heuristic/neighbor_lists.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace tspcn::heuristic {

NeighborLists::NeighborLists(const Instance& instance, const std::vector<int>& all_ids, int k)
    : lists_(instance.size()) {
  // The free-end node of an open route has no place: it is nobody's neighbour and has none.
  std::vector<int> ids;
  ids.reserve(all_ids.size());
  for (int id : all_ids)
    if (id != instance.route().free_node()) ids.push_back(id);
  const int n = static_cast<int>(ids.size());
  k = std::min(k, n - 1);
  if (k <= 0) return;
  // Grid over the anchors; rings of cells are searched until k candidates are certainly found.
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300, rmax = 0.0;
  for (int id : ids) {
    const Point c = instance[id].anchor();
    x0 = std::min(x0, c.x), y0 = std::min(y0, c.y), x1 = std::max(x1, c.x), y1 = std::max(y1, c.y);
    rmax = std::max(rmax, instance[id].reach());
  }
  const double side = std::max({x1 - x0, y1 - y0, 1e-12});
  const int cells = std::max(1, static_cast<int>(std::sqrt(n / 2.0)));
  const double cell = side / cells + 1e-300;
  auto cx = [&](double v) { return std::clamp(static_cast<int>((v - x0) / cell), 0, cells - 1); };
  auto cy = [&](double v) { return std::clamp(static_cast<int>((v - y0) / cell), 0, cells - 1); };
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(cells) * cells);
  for (int id : ids)
    grid[cy(instance[id].anchor().y) * cells + cx(instance[id].anchor().x)].push_back(id);

  std::vector<std::pair<std::pair<double, double>, int>> cand;
  for (int id : ids) {
    const Target& t = instance[id];
    const int gx = cx(t.anchor().x), gy = cy(t.anchor().y);
    cand.clear();
    for (int ring = 0;; ++ring) {
      for (int yy = gy - ring; yy <= gy + ring; ++yy)
        for (int xx = gx - ring; xx <= gx + ring; ++xx) {
          if (std::max(std::abs(yy - gy), std::abs(xx - gx)) != ring) continue;
          if (xx < 0 || yy < 0 || xx >= cells || yy >= cells) continue;
          for (int j : grid[yy * cells + xx]) {
            if (j == id) continue;
            const double cd = distance(t.anchor(), instance[j].anchor());
            cand.push_back({{gap_between(t, instance[j]), cd}, j});
          }
        }
      // Every target outside the searched rings has anchor distance >= ring * cell, so gap >=
      // ring * cell - r_id - rmax: stop when the k-th gap found is below that.
      const bool all = ring >= cells;
      if (static_cast<int>(cand.size()) >= k || all) {
        std::nth_element(cand.begin(), cand.begin() + std::min<int>(k, cand.size()) - 1,
                         cand.end());
        const double kth = cand[std::min<int>(k, cand.size()) - 1].first.first;
        if (all || kth <= ring * cell - t.reach() - rmax) break;
      }
    }
    std::sort(cand.begin(), cand.end());
    auto& list = lists_[id];
    for (int i = 0; i < k && i < static_cast<int>(cand.size()); ++i) list.push_back(cand[i].second);
  }
}

}  // namespace tspcn::heuristic
