#include "heuristic/neighbor_lists.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <utility>

namespace tspcn::heuristic {
namespace {

std::array<double, 3> coordinates(Point p) {
  return {p.x, p.y, p.z};
}

// The targets of `all_ids` but an open route's free-end node: it has no place, so it is nobody's
// neighbour and has none.
std::vector<int> placed(const Instance& instance, const std::vector<int>& all_ids) {
  std::vector<int> ids;
  ids.reserve(all_ids.size());
  for (int id : all_ids)
    if (id != instance.route().free_node()) ids.push_back(id);
  return ids;
}

// The order of every list: by gap (gap_between, target.hpp), then anchor distance, then id.
using Key = std::pair<std::pair<double, double>, int>;

// The targets' anchors and reaches, read once (each is a virtual call; on 10^6 disks reading them
// for every candidate took 12 s of the lists' 12.5).
struct Places {
  std::vector<Point> anchor;
  std::vector<double> reach;
  Places(const Instance& instance, const std::vector<int>& ids)
      : anchor(instance.size()), reach(instance.size()) {
    for (int id : ids) anchor[id] = instance[id].anchor(), reach[id] = instance[id].reach();
  }
  Key key(int i, int j) const {
    const double d = distance(anchor[i], anchor[j]);
    const double gap = d - reach[i] - reach[j];
    return {{gap > 0.0 ? gap : 0.0, d}, j};
  }
};

}  // namespace

NeighborRanking::NeighborRanking(const Instance& instance, const std::vector<int>& all_ids)
    : ranked_(instance.size()) {
  const std::vector<int> ids = placed(instance, all_ids);
  const Places places(instance, ids);
  std::vector<Key> keys;
  for (int id : ids) {
    keys.clear();
    for (int j : ids)
      if (j != id) keys.push_back(places.key(id, j));
    std::sort(keys.begin(), keys.end());
    auto& list = ranked_[id];
    list.reserve(keys.size());
    for (const Key& k : keys) list.push_back(k.second);
  }
}

void NeighborLists::reserve(std::size_t target_count, int k) {
  stride_ = static_cast<std::size_t>(std::max(k, 0));
  entries_.assign(target_count * stride_, -1);
  count_.assign(target_count, 0);
}

NeighborLists::NeighborLists(const NeighborRanking& ranking, std::size_t target_count,
                             const std::vector<int>& ids, int k) {
  reserve(target_count, k);
  std::vector<char> member(target_count, 0);
  for (int id : ids) member[id] = 1;
  for (int id : ids) {
    for (int j : ranking.of(id)) {
      if (count_[id] >= k) break;
      if (member[j]) add(id, j);
    }
  }
}

NeighborLists::NeighborLists(const Instance& instance, const std::vector<int>& all_ids, int k) {
  const std::vector<int> ids = placed(instance, all_ids);
  const int n = static_cast<int>(ids.size());
  k = std::min(k, n - 1);
  reserve(instance.size(), k);
  if (k <= 0) return;
  const Places places(instance, ids);
  // A grid of cubic cells over the anchors (in 3D over z as well: a planar grid there puts every
  // height in one column, and the rings grow until far more candidates than k are seen), about
  // two anchors a cell; rings of cells are searched until k candidates are certainly found.
  std::array<double, 3> low{1e300, 1e300, 1e300}, high{-1e300, -1e300, -1e300};
  double rmax = 0.0;
  for (int id : ids) {
    const auto c = coordinates(places.anchor[id]);
    for (int a = 0; a < 3; ++a) low[a] = std::min(low[a], c[a]), high[a] = std::max(high[a], c[a]);
    rmax = std::max(rmax, places.reach[id]);
  }
  const double side = std::max({high[0] - low[0], high[1] - low[1], high[2] - low[2], 1e-12});
  // The cell's side: the extent's volume over the axes that have one, shared by n / 2 cells.
  double volume = 1.0;
  int axes = 0;
  for (int a = 0; a < 3; ++a)
    if (high[a] - low[a] > 1e-9 * side) volume *= high[a] - low[a], ++axes;
  const double cell =
      axes == 0 ? side : std::max(std::pow(volume / std::max(1.0, n / 2.0), 1.0 / axes), 1e-300);
  std::array<int, 3> count{};
  for (int a = 0; a < 3; ++a)
    count[a] = std::clamp(static_cast<int>(std::ceil((high[a] - low[a]) / cell)), 1, 4 * n + 1);
  auto index = [&](Point p) {
    const auto c = coordinates(p);
    std::array<int, 3> g{};
    for (int a = 0; a < 3; ++a)
      g[a] = std::clamp(static_cast<int>((c[a] - low[a]) / cell), 0, count[a] - 1);
    return g;
  };
  auto flat = [&](int x, int y, int z) {
    return (static_cast<std::size_t>(z) * count[1] + y) * count[0] + x;
  };
  // The grid as one array of (id, anchor) sorted by cell, cell c holding entries
  // first[c] .. first[c + 1] - 1; the targets are visited cell by cell, so that the cells around
  // one are mostly in cache for the next (10^6 disks: 5.5 s with a vector per cell, visited in
  // id order).
  const std::size_t cells = static_cast<std::size_t>(count[0]) * count[1] * count[2];
  std::vector<std::size_t> cell_of(ids.size());
  std::vector<int> first(cells + 1, 0);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const auto g = index(places.anchor[ids[i]]);
    cell_of[i] = flat(g[0], g[1], g[2]);
    ++first[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) first[c + 1] += first[c];
  struct Entry {
    int id;
    Point anchor;
  };
  std::vector<Entry> entries(ids.size());
  {
    std::vector<int> next(first.begin(), first.end() - 1);
    for (std::size_t i = 0; i < ids.size(); ++i)
      entries[next[cell_of[i]]++] = Entry{ids[i], places.anchor[ids[i]]};
  }
  const int widest = std::max({count[0], count[1], count[2]});

  std::vector<Key> cand;
  for (const Entry& e : entries) {
    const int id = e.id;
    const Point at = e.anchor;
    const auto g = index(at);
    cand.clear();
    for (int ring = 0;; ++ring) {
      // The cells at Chebyshev distance `ring` from the target's cell.
      for (int z = std::max(0, g[2] - ring); z <= std::min(count[2] - 1, g[2] + ring); ++z)
        for (int y = std::max(0, g[1] - ring); y <= std::min(count[1] - 1, g[1] + ring); ++y)
          for (int x = std::max(0, g[0] - ring); x <= std::min(count[0] - 1, g[0] + ring); ++x) {
            if (std::max({std::abs(x - g[0]), std::abs(y - g[1]), std::abs(z - g[2])}) != ring)
              continue;
            const std::size_t c = flat(x, y, z);
            for (int m = first[c]; m < first[c + 1]; ++m) {
              const Entry& other = entries[m];
              if (other.id == id) continue;
              const double d = distance(at, other.anchor);
              const double gap = d - places.reach[id] - places.reach[other.id];
              cand.push_back({{gap > 0.0 ? gap : 0.0, d}, other.id});
            }
          }
      // Every target outside the searched rings has anchor distance >= ring * cell, so gap >=
      // ring * cell - r_id - rmax: stop when the k-th gap found is below that.
      const bool all = ring >= widest;
      if (static_cast<int>(cand.size()) >= k || all) {
        std::nth_element(cand.begin(), cand.begin() + std::min<int>(k, cand.size()) - 1,
                         cand.end());
        const double kth = cand[std::min<int>(k, cand.size()) - 1].first.first;
        if (all || kth <= ring * cell - places.reach[id] - rmax) break;
      }
    }
    const auto kept = cand.begin() + std::min<int>(k, cand.size());
    std::partial_sort(cand.begin(), kept, cand.end());
    for (auto it = cand.begin(); it != kept; ++it) add(id, it->second);
  }
}

}  // namespace tspcn::heuristic
