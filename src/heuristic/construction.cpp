#include "heuristic/construction.hpp"

#include <algorithm>
#include <cstdint>

namespace tspcn::heuristic {
namespace {

// Index of cell (x, y) along the Hilbert curve of a 2^order x 2^order grid.
std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y, int order) {
  const std::uint32_t n = 1u << order;
  std::uint64_t d = 0;
  for (std::uint32_t s = n / 2; s > 0; s /= 2) {
    const std::uint32_t rx = (x & s) ? 1 : 0;
    const std::uint32_t ry = (y & s) ? 1 : 0;
    d += static_cast<std::uint64_t>(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {  // rotate the quadrant (only the bits below s matter from here on)
      if (rx == 1) {
        x = n - 1 - x;
        y = n - 1 - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

}  // namespace

std::vector<int> space_filling_curve_order(const Instance& instance, std::vector<int> ids) {
  if (ids.size() < 3) return ids;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (int id : ids) {
    const Point c = instance[id].anchor();
    x0 = std::min(x0, c.x), y0 = std::min(y0, c.y), x1 = std::max(x1, c.x), y1 = std::max(y1, c.y);
  }
  constexpr int kOrder = 16;
  const double side = std::max({x1 - x0, y1 - y0, 1e-300});
  const double scale = ((1u << kOrder) - 1) / side;
  std::vector<std::pair<std::uint64_t, int>> keyed;
  keyed.reserve(ids.size());
  for (int id : ids) {
    const Point c = instance[id].anchor();
    const auto gx = static_cast<std::uint32_t>((c.x - x0) * scale);
    const auto gy = static_cast<std::uint32_t>((c.y - y0) * scale);
    keyed.push_back({hilbert_index(gx, gy, kOrder), id});
  }
  std::sort(keyed.begin(), keyed.end());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = keyed[i].second;
  return ids;
}

}  // namespace tspcn::heuristic
