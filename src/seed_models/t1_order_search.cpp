#include "seed_models/t1_order_search.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

namespace tspcn::seed_models {

double t1_order_length(const std::vector<std::vector<Point>>& points,
                       const std::vector<int>& order) {
  const std::size_t m = order.size();
  if (m < 2) return 0.0;
  constexpr double kNone = std::numeric_limits<double>::infinity();
  const std::vector<Point>& first = points[order[0]];
  const std::vector<Point>& last = points[order[m - 1]];
  double best = kNone;
  std::vector<double> at, next;
  for (std::size_t s = 0; s < first.size(); ++s) {
    // at[k]: the shortest path from candidate s of the first target to candidate k of this one.
    at.assign(first.size(), kNone);
    at[s] = 0.0;
    for (std::size_t p = 1; p < m; ++p) {
      const std::vector<Point>& from = points[order[p - 1]];
      const std::vector<Point>& to = points[order[p]];
      next.assign(to.size(), kNone);
      for (std::size_t l = 0; l < to.size(); ++l)
        for (std::size_t k = 0; k < from.size(); ++k)
          next[l] = std::min(next[l], at[k] + norm(from[k] - to[l]));
      std::swap(at, next);
    }
    for (std::size_t l = 0; l < last.size(); ++l)
      best = std::min(best, at[l] + norm(last[l] - first[s]));
  }
  return best;
}

std::vector<int> improve_t1_order(const std::vector<std::vector<Point>>& points,
                                  std::vector<int> order, double seconds) {
  const int m = static_cast<int>(order.size());
  if (m < 4) return order;  // every cyclic order of three targets is the same tour
  const auto start = std::chrono::steady_clock::now();
  auto out_of_time = [&] {
    return seconds > 0.0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >=
               seconds;
  };
  double length = t1_order_length(points, order);
  std::vector<int> trial;
  // Takes `trial` when it is shorter by more than rounding.
  auto take = [&] {
    const double l = t1_order_length(points, trial);
    if (l >= length - 1e-9 * length) return false;
    order = trial;
    length = l;
    return true;
  };
  for (bool improved = true; improved && !out_of_time();) {
    improved = false;
    // 2-opt: reverse positions i..j (the first target stays first).
    for (int i = 1; i < m - 1 && !out_of_time(); ++i)
      for (int j = i + 1; j < m; ++j) {
        trial = order;
        std::reverse(trial.begin() + i, trial.begin() + j + 1);
        improved |= take();
      }
    // Or-opt: move positions i..i+len-1 to after position `to` of the rest, either way round.
    for (int len = 1; len <= 3 && !out_of_time(); ++len)
      for (int i = 1; i + len <= m; ++i) {
        std::vector<int> segment(order.begin() + i, order.begin() + i + len);
        std::vector<int> rest(order.begin(), order.begin() + i);
        rest.insert(rest.end(), order.begin() + i + len, order.end());
        bool moved = false;
        for (int to = 0; to < static_cast<int>(rest.size()) && !moved; ++to)
          for (int reversed = 0; reversed < 2 && !moved; ++reversed) {
            if (to == i - 1 && !reversed) continue;  // the same order
            trial.assign(rest.begin(), rest.begin() + to + 1);
            if (reversed)
              trial.insert(trial.end(), segment.rbegin(), segment.rend());
            else
              trial.insert(trial.end(), segment.begin(), segment.end());
            trial.insert(trial.end(), rest.begin() + to + 1, rest.end());
            moved = take();
          }
        improved |= moved;  // the next segment is taken from the new order
      }
  }
  return order;
}

}  // namespace tspcn::seed_models
