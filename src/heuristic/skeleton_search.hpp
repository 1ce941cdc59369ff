// Search over a tour's skeleton: the targets where it turns. Every other target lies on a leg
// between corners, so a skeleton stands for a whole tour: its points are optimised and the targets
// its tour misses are inserted (farthest first, where cheapest) until it touches them all.
#pragma once

#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "heuristic/local_search.hpp"
#include "heuristic/neighbor_lists.hpp"
#include "tour/changed_arcs.hpp"
#include "tspcn/fixed_order_optimizer.hpp"
#include "tspcn/instance.hpp"

namespace tspcn::heuristic {

/// A closed tour through some targets that touches all of them (within the search's tolerance).
struct Skeleton {
  std::vector<int> order;
  std::vector<Point> points;  ///< points[k] lies in order[k]
  double length = 0.0;
};

class SkeletonSearch {
 public:
  /// `ids`: every target the tour must touch. `min_gain`: the smallest improvement that counts.
  SkeletonSearch(const Instance& instance, const std::vector<int>& ids,
                 FixedOrderOptimizer& optimizer, double min_gain);

  /// Improves `start` (a covering tour) by `iterations` rounds of perturbation, local search with
  /// the points fixed, re-optimisation and covering; returns the shortest skeleton seen (at worst
  /// `start` reduced to its corners). Stops early after an iteration whose covering grew the
  /// skeleton more than six times (each iteration would re-solve most of the tour).
  /// `stop`, when set, is asked before each iteration (e.g. the time limit).
  Skeleton improve(const Skeleton& start, int iterations, std::mt19937_64& rng,
                   const std::function<bool()>& stop = {});

  /// Keeps only the corners (where the tour turns) and the targets that the legs between them
  /// would not touch.
  Skeleton corners_of(const Skeleton& tour) const;

  /// Optimises the points and inserts the targets the tour misses until it touches them all
  /// (a few rounds: optimising may move a leg off a target it touched); drops the non-corners.
  Skeleton cover(Skeleton skeleton);

 private:
  /// Inserts every target the tour misses, farthest first, where its detour is least (points
  /// fixed; the detour is tried on the legs nearest to it).
  void insert_missing(Skeleton& skeleton);
  /// Distance from target `id` (not in `skeleton`) to the skeleton's legs: exact when more than
  /// the tolerance, else that of a leg touching it. position_ must hold the skeleton's positions.
  /// The leg that touched it last (witness_) and its two neighbours are tried first: most targets
  /// stay on the same leg from one call to the next.
  double distance_to_legs(int id, const Skeleton& skeleton);
  /// cover() that re-optimises only around the targets in changed_ (all of them when empty), and
  /// gives up (length infinity) as soon as an optimised round is no shorter than `reject`: covering
  /// only adds targets, and through more targets in the same order no tour is shorter (drop the
  /// extra points and the legs shortcut them), so the covered tour would be rejected too. (The
  /// windows optimise locally, so a later round can come out shorter: 200 iterations, seed 1, gave
  /// the same tours on 97 of the 104 Mennell 2D and 3D rows, the other 7 within -0.14 to +0.13 %;
  /// pcb442_or2 at 400 iterations took 16 % fewer instructions.)
  Skeleton cover_changed(Skeleton skeleton,
                         double reject = std::numeric_limits<double>::infinity());
  /// Optimises the points near the targets in changed_ (a window around each cluster of them; the
  /// whole tour when none are named or when the windows would hold four fifths of it) and sets the
  /// length.
  void optimize(Skeleton& skeleton);
  /// Perturbs the order; the targets next to the change are appended to touched_.
  void perturb(TourState& tour, std::mt19937_64& rng);
  void local_search(TourState& tour, bool everywhere);

  const Instance& inst_;
  const std::vector<int>& ids_;
  FixedOrderOptimizer& optimizer_;
  double min_gain_;
  double tolerance_;
  std::vector<int> touched_, queue_, changed_, position_, positions_;
  std::vector<int> witness_;  ///< per target: the first corner of the leg that last touched it
  std::optional<NeighborRanking> ranking_;  ///< of ids_, built at the first local search (small n)
  std::vector<std::pair<double, int>> missing_;
  std::vector<std::pair<double, std::size_t>> legs_;
  std::vector<tour::Arc> arcs_;
  std::size_t largest_cover_ = 0;  ///< the largest tour of the last cover_changed()
};

/// Whether the point `p` of target `t` between `a` and `b` is a corner: the tour turns there by
/// more than about 0.1 degree (at an optimum such a point is on its disk's boundary).
bool is_corner(const Target& t, Point a, Point p, Point b);

}  // namespace tspcn::heuristic
