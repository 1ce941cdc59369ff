#include "heuristic/tour_state.hpp"

#include <algorithm>

namespace tspcn::heuristic {

TourState::TourState(std::size_t target_count, const std::vector<int>& ids)
    : order_(ids), pos_(target_count, -1), point_(target_count) {
  for (int k = 0; k < size(); ++k) pos_[order_[k]] = k;
}

void TourState::reverse_path(int from, int to) {
  const int n = size();
  int i = pos_[from], j = pos_[to];
  int len = (j - i + n) % n + 1;
  if (2 * len > n) {  // reverse the rest instead
    const int ni = (j + 1) % n, nj = (i - 1 + n) % n;
    i = ni, j = nj;
    len = n - len;
  }
  for (int s = 0; s < len / 2; ++s) {
    const int a = (i + s) % n, b = (j - s + n) % n;
    std::swap(order_[a], order_[b]);
    pos_[order_[a]] = a;
    pos_[order_[b]] = b;
  }
}

void TourState::move_path(int first, int last, int after, bool reversed) {
  const int p = pred(first), q = succ(last);
  scratch_.clear();
  for (int cur = q;; cur = succ(cur)) {
    scratch_.push_back(cur);
    if (cur == after) {
      const std::size_t start = scratch_.size();
      for (int s = first;; s = succ(s)) {
        scratch_.push_back(s);
        if (s == last) break;
      }
      if (reversed) std::reverse(scratch_.begin() + start, scratch_.end());
    }
    if (cur == p) break;
  }
  order_.swap(scratch_);
  for (int k = 0; k < size(); ++k) pos_[order_[k]] = k;
}

void TourState::insert_after(int id, int after) {
  const int at = pos_[after] + 1;
  order_.insert(order_.begin() + at, id);
  for (int k = at; k < size(); ++k) pos_[order_[k]] = k;
}

std::vector<Point> TourState::points_in_order() const {
  std::vector<Point> out;
  out.reserve(order_.size());
  for (int id : order_) out.push_back(point_[id]);
  return out;
}

void TourState::set_points_in_order(const std::vector<Point>& points) {
  for (int k = 0; k < size(); ++k) point_[order_[k]] = points[k];
}

double TourState::length() const {
  double total = 0.0;
  for (int k = 0; k < size(); ++k) total += leg(order_[k], order_[k + 1 == size() ? 0 : k + 1]);
  return total;
}

}  // namespace tspcn::heuristic
