#include "heuristic/skeleton_search.hpp"

#include <algorithm>
#include <limits>

#include "geometry/touch_tolerance.hpp"
#include "heuristic/neighbor_lists.hpp"
#include "heuristic/tour_state.hpp"
#include "tour/changed_arcs.hpp"
#include "tour/route_legs.hpp"

namespace tspcn::heuristic {
namespace {

constexpr int kNeighbors = 10;
constexpr int kCoverRounds = 4;            // optimise-and-insert rounds of one cover
constexpr int kMostDropped = 3;            // corners a perturbation drops, at most
constexpr std::size_t kInsertionLegs = 6;  // nearest legs where a missing target's detour is tried
constexpr int kWindowMargin = 3;           // positions re-optimised beyond the changed ones
// A search stops after an iteration whose covering grew the skeleton more than this many times:
// the corners stand poorly for the tour, and every iteration re-solves most of it. On
// rotatingDiamonds5 (34 of 680 targets in the skeleton, about 370 put back by each covering, three
// solves of them: 43 ms an iteration, 4 ms on other instances of its size) 200 iterations took
// 0.5 s instead of 5 s; at 1 s (22 instances, seeds 1-3) rotatingDiamonds5 6.55 -> 2.94 %,
// rotatingDiamonds4 0.29 -> 0.005 %, bonus1000 0.29 -> 0.39 %, 17 of the 22 the same tours.
constexpr double kMostCoverGrowth = 6.0;

}  // namespace

bool is_corner(const Target& t, Point a, Point p, Point b) {
  const double la = distance(a, p), lb = distance(p, b);
  if (la <= 0.0 || lb <= 0.0) return t.reach() == 0;
  return dot(p - a, b - p) < (1.0 - 1e-6) * la * lb;
}

SkeletonSearch::SkeletonSearch(const Instance& instance, const std::vector<int>& ids,
                               FixedOrderOptimizer& optimizer, double min_gain)
    : inst_(instance),
      ids_(ids),
      optimizer_(optimizer),
      min_gain_(min_gain),
      tolerance_(geometry::kSkeletonTouch * std::max(instance.diameter(), 1e-300)) {}

Skeleton SkeletonSearch::corners_of(const Skeleton& tour) const {
  const std::size_t m = tour.order.size();
  auto at = [&](std::size_t k) { return tour.points[k % m]; };
  // Runs of (nearly) coinciding points, where overlapping targets meet, are judged together: the
  // run turns between the point before it and the point after it; one member stands for it.
  std::size_t start = 0;  // a run starts here: its point differs from the previous one
  while (start < m && distance(at(start + m - 1), at(start)) <= tolerance_) ++start;
  if (start == m) return tour;  // every point coincides
  std::vector<char> keep(m, 0);
  // An open route's own nodes and the path's ends are always kept.
  const Route& route = inst_.route();
  for (std::size_t k = 0; k < m; ++k) {
    keep[k] =
        route.always_corner(tour.order[(k + m - 1) % m], tour.order[k], tour.order[(k + 1) % m]);
  }
  for (std::size_t k = start; k < start + m;) {
    std::size_t end = k + 1;  // the run is k .. end-1
    while (end < start + m && distance(at(end), at(k)) <= tolerance_) ++end;
    const Point before = at(k + m - 1), after = at(end);
    for (std::size_t r = k; r < end; ++r)
      if (is_corner(inst_[tour.order[r % m]], before, at(r), after)) {
        keep[r % m] = 1;
        break;
      }
    k = end;
  }
  // A dropped target must stay touched by the leg that replaces it; else it is kept too.
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<std::size_t> kept;
    for (std::size_t k = 0; k < m; ++k)
      if (keep[k]) kept.push_back(k);
    if (kept.size() < 3) return tour;  // a degenerate tour: keep it whole
    for (std::size_t i = 0; i < kept.size(); ++i) {
      const std::size_t a = kept[i], b = kept[(i + 1) % kept.size()];
      for (std::size_t k = (a + 1) % m; k != b; k = (k + 1) % m) {
        const Target& t = inst_[tour.order[k]];
        if (t.shape().distance_to_segment(at(a), at(b)) > tolerance_) keep[k] = 1, changed = true;
      }
    }
  }
  Skeleton out;
  for (std::size_t k = 0; k < m; ++k)
    if (keep[k]) out.order.push_back(tour.order[k]), out.points.push_back(at(k));
  out.length = route.length(out.order, out.points);
  return out;
}

Skeleton SkeletonSearch::cover(Skeleton s) {
  changed_.clear();
  return cover_changed(std::move(s));
}

Skeleton SkeletonSearch::cover_changed(Skeleton s, double reject) {
  largest_cover_ = 0;
  for (int round = 0; round <= kCoverRounds; ++round) {
    optimize(s);
    if (s.length >= reject) {  // the covered tour would be no shorter
      s.length = std::numeric_limits<double>::infinity();
      return s;
    }
    const std::size_t before = s.order.size();
    insert_missing(s);
    largest_cover_ = std::max(largest_cover_, s.order.size());
    if (s.order.size() == before) return corners_of(s);  // the optimised tour touches them all
  }
  s.length = std::numeric_limits<double>::infinity();  // still missing targets: not a tour
  return s;
}

void SkeletonSearch::optimize(Skeleton& s) {
  const int m = static_cast<int>(s.order.size());
  arcs_.clear();
  if (!changed_.empty()) {  // each cluster of changed targets, plus margins, as its own window
    position_.assign(inst_.size(), -1);
    for (int k = 0; k < m; ++k) position_[s.order[k]] = k;
    positions_.clear();
    for (int id : changed_)
      if (position_[id] >= 0) positions_.push_back(position_[id]);
    std::sort(positions_.begin(), positions_.end());
    positions_.erase(std::unique(positions_.begin(), positions_.end()), positions_.end());
    arcs_ = tour::changed_arcs(positions_, m, 2 * kWindowMargin + 1,
                               [](int, int) { return kWindowMargin; });
  }
  // The whole skeleton only where the windows would hold four fifths of it (half before: all 62
  // Mennell instances at 10 s, seeds 1-3, side by side, mean gap 0.139 -> 0.124 %, bubbles8
  // 1.02 -> 0.55 %, lin318_or2 0.55 -> 0.18 %; pcb442_or10 0.41 -> 0.78 %, stuck at +1.15 % more
  // often: 5 of 9 seeds against 2 of 9).
  if (arcs_.empty() || 5 * tour::total_count(arcs_) >= 4 * m) {
    const OrderOptimum r = optimizer_.solve(s.order, s.points);
    s.points = r.points;
    s.length = r.length;
    return;
  }
  for (const tour::Arc& arc : arcs_)
    s.length = optimizer_.optimize_window(s.order, s.points, arc.first, arc.count);
}

double SkeletonSearch::distance_to_legs(int id, const Skeleton& s) {
  const Target& t = inst_[id];
  const std::size_t m = s.points.size();
  auto distance_to_leg = [&](std::size_t k) {
    const std::size_t j = (k + 1) % m;
    return tour::distance_to_leg(inst_.route(), t, s.order[k], s.points[k], s.order[j],
                                 s.points[j]);
  };
  const int w = witness_[id];
  if (w >= 0 && position_[w] >= 0) {
    const auto k = static_cast<std::size_t>(position_[w]);
    for (const std::size_t leg : {k, (k + m - 1) % m, (k + 1) % m})
      if (const double d = distance_to_leg(leg); d <= tolerance_) return d;
  }
  double nearest = std::numeric_limits<double>::infinity();
  const Box bounds = t.shape().bounds();
  for (std::size_t k = 0; k < m; ++k) {
    // A leg whose bound is above the tolerance and the nearest distance so far changes nothing.
    const double floor = tour::distance_to_leg_at_least(bounds, s.points[k], s.points[(k + 1) % m]);
    if (floor > tolerance_ && floor >= nearest) continue;
    const double d = distance_to_leg(k);
    if (d <= tolerance_) {
      witness_[id] = s.order[k];
      return d;
    }
    nearest = std::min(nearest, d);
  }
  return nearest;
}

void SkeletonSearch::insert_missing(Skeleton& s) {
  position_.assign(inst_.size(), -1);
  for (std::size_t k = 0; k < s.order.size(); ++k) position_[s.order[k]] = static_cast<int>(k);
  if (witness_.size() != inst_.size()) witness_.assign(inst_.size(), -1);
  missing_.clear();
  for (int id : ids_)
    if (position_[id] < 0)
      if (const double d = distance_to_legs(id, s); d > tolerance_) missing_.push_back({-d, id});
  std::sort(missing_.begin(), missing_.end());
  for (const auto& entry : missing_) {
    const int id = entry.second;
    const Target& t = inst_[id];
    const std::size_t m = s.points.size();
    // The kInsertionLegs nearest legs (ties: the first), kept as a max-heap while the legs are
    // scanned; a leg whose lower bound cannot beat the heap's largest is not measured.
    legs_.clear();
    const Box bounds = t.shape().bounds();
    const Route& route = inst_.route();
    const int f = route.free_node();
    bool touched = false;
    for (std::size_t k = 0; k < m && !touched; ++k) {
      const std::size_t j = (k + 1) % m;
      const bool free_leg = s.order[k] == f || s.order[j] == f;
      if (!free_leg && legs_.size() == kInsertionLegs) {
        const double floor = tour::distance_to_leg_at_least(bounds, s.points[k], s.points[j]);
        if (floor > tolerance_ && std::pair{floor, k} >= legs_.front()) continue;
      }
      const double d =
          tour::distance_to_leg(route, t, s.order[k], s.points[k], s.order[j], s.points[j]);
      touched = d <= tolerance_;  // an earlier insertion's legs reach it
      // A leg next to an open route's free-end node is as near as the leg's other end.
      const double near = s.order[k] == f   ? t.distance_to(s.points[j])
                          : s.order[j] == f ? t.distance_to(s.points[k])
                                            : d;
      if (legs_.size() < kInsertionLegs) {
        legs_.push_back({near, k});
        std::push_heap(legs_.begin(), legs_.end());
      } else if (std::pair{near, k} < legs_.front()) {
        std::pop_heap(legs_.begin(), legs_.end());
        legs_.back() = {near, k};
        std::push_heap(legs_.begin(), legs_.end());
      }
    }
    if (touched) continue;
    std::sort_heap(legs_.begin(), legs_.end());
    const std::size_t tried = legs_.size();
    double best = std::numeric_limits<double>::infinity();
    std::size_t at = 0;
    Point p{};
    for (std::size_t i = 0; i < tried; ++i) {
      const std::size_t k = legs_[i].second, j = (k + 1) % m;
      const auto d = tour::detour_on_leg_below(inst_.route(), t, s.order[k], s.points[k],
                                               s.order[j], s.points[j], best);
      if (d.cost < best) best = d.cost, at = k, p = d.point;
    }
    for (std::size_t k = 0; k < m && !(best < std::numeric_limits<double>::infinity()); ++k) {
      const std::size_t j = (k + 1) % m;  // only the locked edge was near: any other leg
      const auto d = tour::detour_on_leg_below(inst_.route(), t, s.order[k], s.points[k],
                                               s.order[j], s.points[j], best);
      if (d.cost < best) best = d.cost, at = k, p = d.point;
    }
    s.order.insert(s.order.begin() + at + 1, id);
    s.points.insert(s.points.begin() + at + 1, p);
    changed_.push_back(id);
  }
}

void SkeletonSearch::perturb(TourState& tour, std::mt19937_64& rng) {
  const int m = tour.size();
  if (m < 8) return;
  std::uniform_int_distribution<int> position(0, m - 1);
  if ((rng() & 1) == 0) {  // drop a few corners: covering puts back what the tour then misses
    const int drop = std::uniform_int_distribution<int>(1, std::min(kMostDropped, m - 4))(rng);
    std::vector<int> kept = tour.order();
    for (int d = 0; d < drop; ++d) {
      const int k = std::uniform_int_distribution<int>(0, static_cast<int>(kept.size()) - 1)(rng);
      const int size = static_cast<int>(kept.size());
      if (inst_.route().pinned(kept[k])) continue;  // an open route's nodes stay
      touched_.push_back(kept[(k + size - 1) % size]);
      touched_.push_back(kept[(k + 1) % size]);
      kept.erase(kept.begin() + k);
    }
    TourState smaller(inst_.size(), kept, inst_.route());
    for (int id : kept) smaller.point(id) = tour.point(id);
    tour = smaller;
    return;
  }
  // Segments of up to half the skeleton, moved up to as far again: on the 20 Mennell instances
  // worst at 1 s, 6 seeds, side by side with segments of at most 10 corners, mean gap 0.869 ->
  // 0.573 % (seeds 7-12: 0.825 -> 0.585 %; at most 20, 40, 80: -0.14, -0.28, -0.29 points).
  const int longest = std::max(1, (m - 2) / 2);
  std::uniform_int_distribution<int> length(1, longest);
  const int p0 = position(rng), l1 = length(rng), l2 = length(rng);
  const int first = tour.at((p0 + 1) % m), last = tour.at((p0 + l1) % m);
  const int after = tour.at((p0 + l1 + l2) % m);
  const int before = tour.at(p0), next = tour.at((p0 + l1 + l2 + 1) % m);
  if (!tour.removable(before, first) || !tour.removable(last, tour.succ(last)) ||
      !tour.removable(after, next))
    return;  // it would remove an open route's locked edge
  tour.move_path(first, last, after, (rng() & 3) == 0);
  touched_.insert(touched_.end(), {before, first, last, after, next});
}

void SkeletonSearch::local_search(TourState& tour, bool everywhere) {
  if (!ranking_ && ids_.size() <= NeighborRanking::kLimit) ranking_.emplace(inst_, ids_);
  const NeighborLists neighbors =
      ranking_ ? NeighborLists(*ranking_, inst_.size(), tour.order(), kNeighbors)
               : NeighborLists(inst_, tour.order(), kNeighbors);
  const MoveContext context{inst_, neighbors, min_gain_};
  LocalSearch search(context, inst_.size());
  // Only the perturbed region's targets start the search (everywhere: all of them).
  // (a target next to one dropped corner may be dropped itself).
  queue_.clear();
  if (everywhere) queue_ = tour.order();
  for (int id : touched_)
    if (!everywhere && tour.contains(id)) queue_.push_back(id);
  touched_ = queue_;
  search.run(tour, queue_, touched_);
}

Skeleton SkeletonSearch::improve(const Skeleton& start, int iterations, std::mt19937_64& rng,
                                 const std::function<bool()>& stop) {
  Skeleton current = corners_of(start), best = current;
  for (int it = 0; it < iterations && !(stop && stop()); ++it) {
    TourState tour(inst_.size(), current.order, inst_.route());
    for (std::size_t k = 0; k < current.order.size(); ++k)
      tour.point(current.order[k]) = current.points[k];
    touched_.clear();
    if (it > 0) perturb(tour, rng);
    local_search(tour, it == 0);
    Skeleton candidate{tour.order(), tour.points_in_order(), 0.0};
    // Re-optimise where the order changed (the first round: everywhere).
    changed_.clear();
    if (it > 0) changed_ = touched_;
    const double skeleton_size = static_cast<double>(candidate.order.size());
    candidate = cover_changed(std::move(candidate), current.length - min_gain_);
    const bool grown = static_cast<double>(largest_cover_) > kMostCoverGrowth * skeleton_size;
    if (candidate.length < current.length - min_gain_) {
      current = std::move(candidate);
      if (current.length < best.length - min_gain_) best = current;
    }
    if (grown) break;  // the corners stand poorly for this tour
  }
  return best;
}

}  // namespace tspcn::heuristic
