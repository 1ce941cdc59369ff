#include "heuristic/tour_state.hpp"

#include <algorithm>
#include <stdexcept>

namespace tspcn::heuristic {

TourState::TourState(std::size_t target_count, const std::vector<int>& ids, const Route& route)
    : order_(ids), pos_(target_count, -1), point_(target_count), route_(route) {
  for (int k = 0; k < size(); ++k) {
    if (pos_[order_[k]] >= 0) throw std::logic_error("TourState: a target appears twice");
    pos_[order_[k]] = k;
  }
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
  if (size() > kRebuildLimit) {
    move_path_in_place(first, last, after, reversed);
    return;
  }
  // Rebuilds the array starting right after the path (O(n)): the search's tuning was measured
  // with this layout, and it does worse when the array's start stays put (see the header).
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
      if (reversed)
        std::reverse(scratch_.begin() + static_cast<std::ptrdiff_t>(start), scratch_.end());
    }
    if (cur == p) break;
  }
  order_.swap(scratch_);
  for (int k = 0; k < size(); ++k) pos_[order_[k]] = k;
}

void TourState::move_path_in_place(int first, int last, int after, bool reversed) {
  // The cycle is [S][G1][G2] with S = first..last, G1 = succ(last)..after, G2 the rest; the move
  // gives [G1][S'][G2], the same cycle as [S'][G2][G1]: rewrite whichever of S+G1 or G2+S is
  // shorter, in place (cost O(that span), not O(n)).
  const int n = size();
  const int ps = pos_[first], pl = pos_[last], pa = pos_[after];
  const int seg = (pl - ps + n) % n + 1;
  const int g1 = (pa - pl + n) % n;
  const int g2 = n - seg - g1;
  scratch_.clear();
  auto append_segment = [&] {
    const std::size_t from = scratch_.size();
    for (int i = 0; i < seg; ++i) scratch_.push_back(order_[(ps + i) % n]);
    if (reversed)
      std::reverse(scratch_.begin() + static_cast<std::ptrdiff_t>(from), scratch_.end());
  };
  int start;
  if (g1 <= g2) {
    start = ps;
    for (int i = 1; i <= g1; ++i) scratch_.push_back(order_[(pl + i) % n]);
    append_segment();
  } else {
    start = (pa + 1) % n;
    append_segment();
    for (int i = 0; i < g2; ++i) scratch_.push_back(order_[(start + i) % n]);
  }
  for (std::size_t i = 0; i < scratch_.size(); ++i) {
    const int k = static_cast<int>((static_cast<std::size_t>(start) + i) % n);
    order_[k] = scratch_[i];
    pos_[scratch_[i]] = k;
  }
}

void TourState::rotate_to(int id) {
  std::rotate(order_.begin(), order_.begin() + pos_[id], order_.end());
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
