#include "tspcn/route.hpp"

#include <algorithm>
#include <stdexcept>

namespace tspcn {

Route Route::path(int start, int end, int free_node) {
  if ((start < 0 || end < 0) != (free_node >= 0))
    throw std::invalid_argument("Route::path: a free node exactly when an end is free");
  Route r;
  r.open_ = true;
  r.start_ = start;
  r.end_ = end;
  r.free_ = free_node;
  if (start >= 0 && end >= 0)
    r.lock_a_ = end, r.lock_b_ = start;
  else if (start >= 0)
    r.lock_a_ = start, r.lock_b_ = free_node;
  else if (end >= 0)
    r.lock_a_ = end, r.lock_b_ = free_node;
  return r;
}

bool Route::fits(std::span<const int> cycle) const {
  if (!open_) return true;
  const int m = static_cast<int>(cycle.size());
  auto where = [&](int id) {
    return id < 0 ? -2
                  : static_cast<int>(std::find(cycle.begin(), cycle.end(), id) - cycle.begin());
  };
  for (const int id : {start_, end_, free_})
    if (id >= 0 && where(id) == m) return false;
  if (lock_a_ < 0) return true;
  if (m < 2) return false;
  const int a = where(lock_a_), b = where(lock_b_);
  return (a + 1) % m == b || (b + 1) % m == a;
}

std::vector<int> Route::path_of(std::span<const int> cycle) const {
  std::vector<int> out(cycle.begin(), cycle.end());
  if (!open_) return out;
  if (!fits(cycle)) throw std::logic_error("Route::path_of: the cycle does not hold the route");
  const int m = static_cast<int>(cycle.size());
  // Rotate so that the break lies between the last and the first position.
  int cut = 0;  // the first position after the break
  if (free_ >= 0) {
    const int f = static_cast<int>(std::find(out.begin(), out.end(), free_) - out.begin());
    cut = (f + 1) % m;
  } else {
    for (int k = 0; k < m; ++k)
      if (locked(out[k], out[(k + 1) % m])) cut = (k + 1) % m;
  }
  std::rotate(out.begin(), out.begin() + cut, out.end());
  if (free_ >= 0) out.pop_back();  // F is last now
  const bool backwards =
      (start_ >= 0 && out.front() != start_) || (end_ >= 0 && out.back() != end_);
  if (backwards) std::reverse(out.begin(), out.end());
  return out;
}

double Route::length(std::span<const int> cycle, std::span<const Point> points) const {
  const std::size_t m = cycle.size();
  if (m < 2) return 0.0;
  double total = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t j = k + 1 == m ? 0 : k + 1;
    if (!no_leg(cycle[k], cycle[j])) total += distance(points[k], points[j]);
  }
  return total;
}

int Route::break_at(std::span<const int> cycle) const {
  if (!open_) return -1;
  const int m = static_cast<int>(cycle.size());
  for (int k = 0; k < m; ++k) {
    if (cycle[k] == free_) return k;
    if (free_ < 0 && locked(cycle[k], cycle[(k + 1) % m])) return k;
  }
  throw std::logic_error("Route::break_at: the cycle does not hold the route's break");
}

std::vector<int> Route::cycle_of(std::span<const int> path) const {
  std::vector<int> out(path.begin(), path.end());
  if (free_ >= 0) out.push_back(free_);
  return out;
}

}  // namespace tspcn
