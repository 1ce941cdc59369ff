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
  double rmax = 0.0;
  for (const Target& t : instance.targets()) rmax = std::max(rmax, t.reach());
  if (n < 2) return child;
  // Grid with cells of size rmax (at least diameter/sqrt(n)): a contained target's anchor lies
  // within big.reach() <= rmax of the big one's anchor.
  const double cell =
      std::max(rmax, instance.diameter() / std::sqrt(static_cast<double>(n))) + 1e-300;
  // Cells are counted from the lowest anchor, so that far-off coordinates (1e15) give small
  // cell numbers (at most about sqrt(n) per axis); the hash wraps in unsigned arithmetic.
  Point low = instance[0].anchor();
  for (const Target& t : instance.targets()) {
    low.x = std::min(low.x, t.anchor().x);
    low.y = std::min(low.y, t.anchor().y);
    low.z = std::min(low.z, t.anchor().z);
  }
  auto key = [](long ix, long iy, long iz) {
    return static_cast<long long>((static_cast<unsigned long long>(ix) * 73856093ULL) ^
                                  (static_cast<unsigned long long>(iy) * 19349663ULL) ^
                                  (static_cast<unsigned long long>(iz) * 83492791ULL));
  };
  auto cell_of = [&](double v, double v0) {
    return static_cast<long>(std::floor((v - v0) / cell));
  };
  auto coord3 = [&](const Point& c) {
    return std::array<long, 3>{cell_of(c.x, low.x), cell_of(c.y, low.y), cell_of(c.z, low.z)};
  };
  std::unordered_map<long long, std::vector<int>> grid;
  for (std::size_t i = 0; i < n; ++i) {
    const Point c = instance[i].anchor();
    const auto [ix, iy, iz] = coord3(c);
    grid[key(ix, iy, iz)].push_back(static_cast<int>(i));
  }
  const int zspan = instance.dimension() == 3 ? 1 : 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Target& big = instance[i];
    const Point c = big.anchor();
    const auto [cx, cy, cz] = coord3(c);
    int best = -1;
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -zspan; dz <= zspan; ++dz) {
          auto it = grid.find(key(cx + dx, cy + dy, cz + dz));
          if (it == grid.end()) continue;
          for (int j : it->second) {
            if (j == static_cast<int>(i)) continue;
            const Target& small = instance[j];
            if (small.role == Target::Role::kFree) continue;  // no route visits F's point
            const bool dominated =
                identical(big, small) ? j < static_cast<int>(i) : contains(big, small);
            if (!dominated) continue;
            if (best < 0 || small.reach() < instance[best].reach()) best = j;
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
