#include "geometry/dominance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace tspcn::geometry {
namespace {

// Target `big` contains target `small` (with a margin so that a point of `small` computed with
// rounding still lies inside `big`).
bool contains(const Target& big, const Target& small) {
  return big.shape().contains_shape(small.shape());
}

bool identical(const Target& a, const Target& b) {
  return a.shape().same_as(b.shape());
}

}  // namespace

std::vector<int> find_dominating_children(const Instance& instance) {
  const std::size_t n = instance.size();
  std::vector<int> child(n, -1);
  if (n < 2) return child;
  // Anchors and reaches read once (each a virtual call): a target inside another has its anchor
  // within the other's reach of the other's anchor, which rules out almost every pair before the
  // shapes are compared.
  std::vector<Point> anchor(n);
  std::vector<double> reach(n);
  double rmax = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    anchor[i] = instance[i].anchor(), reach[i] = instance[i].reach();
    rmax = std::max(rmax, reach[i]);
  }
  // Grid with cells of size rmax (at least diameter/sqrt(n)): a contained target's anchor lies
  // within big.reach() <= rmax of the big one's anchor.
  const double cell =
      std::max(rmax, instance.diameter() / std::sqrt(static_cast<double>(n))) + 1e-300;
  // Cells are counted from the lowest anchor, so that far-off coordinates (1e15) give small
  // cell numbers (at most about sqrt(n) per axis).
  Point low = anchor[0];
  for (const Point& a : anchor)
    low.x = std::min(low.x, a.x), low.y = std::min(low.y, a.y), low.z = std::min(low.z, a.z);
  using Cell = std::array<long, 3>;
  auto cell_of = [&](double v, double v0) {
    return static_cast<long>(std::floor((v - v0) / cell));
  };
  auto coord3 = [&](const Point& c) {
    return Cell{cell_of(c.x, low.x), cell_of(c.y, low.y), cell_of(c.z, low.z)};
  };
  struct CellHash {
    std::size_t operator()(const Cell& c) const {  // wraps in unsigned arithmetic
      return (static_cast<std::size_t>(c[0]) * 73856093ULL) ^
             (static_cast<std::size_t>(c[1]) * 19349663ULL) ^
             (static_cast<std::size_t>(c[2]) * 83492791ULL);
    }
  };
  // The targets sorted by cell (then id), each cell a range of them; the targets are visited in
  // that order, so that the cells around one are mostly in cache for the next (10^6 disks: 7.5 s
  // with a vector per hashed cell, visited in id order, and the shapes asked for every pair).
  struct Member {
    Cell cell;
    int id;
  };
  std::vector<Member> sorted(n);
  for (std::size_t i = 0; i < n; ++i) sorted[i] = Member{coord3(anchor[i]), static_cast<int>(i)};
  std::sort(sorted.begin(), sorted.end(), [](const Member& a, const Member& b) {
    return a.cell != b.cell ? a.cell < b.cell : a.id < b.id;
  });
  std::unordered_map<Cell, std::pair<std::size_t, std::size_t>, CellHash> range;
  for (std::size_t m = 0; m < n;) {
    std::size_t e = m;
    while (e < n && sorted[e].cell == sorted[m].cell) ++e;
    range[sorted[m].cell] = {m, e};
    m = e;
  }
  const int zspan = instance.dimension() == 3 ? 1 : 0;
  for (const Member& member : sorted) {
    const int i = member.id;
    const Target& big = instance[i];
    const Point c = anchor[i];
    const double within = reach[i] * (1.0 + 1e-9) + 1e-300;
    const auto [cx, cy, cz] = member.cell;
    int best = -1;
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -zspan; dz <= zspan; ++dz) {
          auto it = range.find(Cell{cx + dx, cy + dy, cz + dz});
          if (it == range.end()) continue;
          for (std::size_t m = it->second.first; m < it->second.second; ++m) {
            const int j = sorted[m].id;
            if (j == i || distance(c, anchor[j]) > within) continue;
            const Target& small = instance[j];
            if (small.role == Target::Role::kFree) continue;  // no route visits F's point
            const bool dominated = identical(big, small) ? j < i : contains(big, small);
            if (!dominated) continue;
            if (best < 0 || reach[j] < reach[best]) best = j;
          }
        }
    if (!big.is_stop()) best = -1;  // the route's own points are never dropped
    child[i] = best;
  }
  // Resolve chains: follow child links to a kept target (links go to strictly smaller or
  // lower-index identical targets, so there are no cycles).
  for (std::size_t i = 0; i < n; ++i) {
    int j = child[i];
    while (j >= 0 && child[j] >= 0) j = child[j];
    child[i] = j;
  }
  return child;
}

}  // namespace tspcn::geometry
