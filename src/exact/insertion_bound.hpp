// Certified lower bounds for a node's children without solving them (internal).
//
// A child inserts one target into the parent's order at some position. The parent's tour gives
// dual directions for free: each leg's unit direction. For the child, the leg that the new target
// splits is replaced by two directions pointing at the target's best point between the leg's ends;
// every other direction is kept. Any directions of norm at most 1 give a certified lower bound for
// an order (see certified_order_bound), so this is one for the child's whole subtree. It is weaker
// than the child's own optimum, but most children whose optimum reaches the incumbent are caught
// by it: on concentricCircles2 it was at least the pruning level for 210,101 of the 213,989
// children (of 300,000) that a full solve pruned. Only three terms of the parent's certificate
// change, so each position costs O(1) once the parent's is set (tour::SplitCertificate): on
// d493rdmRad the support values and sums (mostly these) took 13 % of the profile before.
#pragma once

#include <vector>

#include "tour/order_certificate.hpp"
#include "tspcn/instance.hpp"

namespace tspcn::exact {

class InsertionBounds {
 public:
  /// bounds[p] = a certified lower bound for every tour visiting `order` with `target` inserted
  /// between positions p and p+1 (cyclically); points[p] = the target's point used for it (the
  /// one minimising the detour between the parent's points p and p+1). `tour` is the parent's tour
  /// (tour[k] in target order[k]).
  void compute(const Instance& instance, const std::vector<int>& order,
               const std::vector<Point>& tour, int target);

  const std::vector<double>& bounds() const { return bounds_; }
  const std::vector<Point>& points() const { return points_; }

 private:
  std::vector<double> bounds_;
  std::vector<Point> points_;
  std::vector<Point> legs_;           // the parent's leg directions
  std::vector<const Shape*> shapes_;  // the parent's
  tour::SplitCertificate certificate_;
};

}  // namespace tspcn::exact
