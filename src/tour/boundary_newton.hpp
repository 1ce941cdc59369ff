// The active-set phase of the fixed-order optimizer (internal): a chain of 2D points with fixed
// ends, or a closed cycle, each free point in a disk, solved on a guessed active set. A free point
// where the chain turns outward from its disk is a corner: it is held on the circle and moves by
// its angle; a free point where the chain runs straight lies on the leg between its neighbouring
// corners and is left out. Newton's method on the corners' angles (a tridiagonal system, a
// step costs O(corners)) converges quadratically from a nearby start, in a few steps where the
// barrier path takes 15 to 60. The result is accepted only where it is the optimum of the chain
// (KKT): every corner still pulled outward by its legs and every left-out point's disk touched
// by its leg; otherwise the caller's barrier method decides.
#pragma once

#include <span>
#include <vector>

#include "tspcn/geometry.hpp"

namespace tspcn::tour {

struct ChainNode {
  Point centre;       ///< a free node's disk centre; a fixed node's point
  double radius = 0;  ///< a free node's disk radius (> 0)
  bool fixed = false;
};

class BoundaryNewton {
 public:
  /// nodes: the chain in order, its first and last fixed (closed: a cycle, a leg from the last
  /// node back to the first, any node fixed or none); points[i] the current point of node i (a
  /// fixed node's own). On success returns true with points[] the optimum (corners on their
  /// circles, straight nodes on their legs, inside their disks up to 1e-12 of the radius); on
  /// failure returns false and leaves points[] as it was.
  bool solve(std::span<const ChainNode> nodes, std::span<Point> points, bool closed = false);

  int steps() const { return steps_; }  ///< Newton steps of the last solve
  /// After a successful solve: the unit direction of the leg from node i to node i + 1 (that of
  /// the corners' leg it lies on: nodes placed at one point still get their leg's direction).
  std::span<const Point> directions() const { return direction_; }

 private:
  bool evaluate(std::span<const ChainNode> nodes, const std::vector<double>& theta);
  // The active nodes' points and normals at the angles theta, and the chain's length. With alpha
  // > 0, theta is the current angles plus alpha times step_: small turns rotate normal_.
  double place(std::span<const ChainNode> nodes, const std::vector<double>& theta,
               std::vector<Point>& at, std::vector<Point>& normal, double alpha = 0.0) const;

  std::vector<int> active_;    // node indices of the active chain: fixed nodes and corners
  std::vector<int> variable_;  // per active node: its corner's variable, -1 when fixed
  std::vector<double> theta_, trial_, grad_, diag_, off_, step_, pivot_, border_;
  std::vector<char> corner_;
  std::vector<double> angle_;
  // Vertices: two corners at one point of both circles (overlapping disks meeting there), held
  // fixed during Newton. Per node: the partner of the vertex it owns (-1: none), whether it is a
  // partner, the vertex's point; per active node: its point when it does not move, the partner
  // of its vertex, and the direction of the zero-length leg between the two.
  std::vector<int> partner_of_;
  std::vector<char> is_partner_;
  std::vector<Point> vertex_at_;
  std::vector<Point> anchor_, vertex_leg_;
  std::vector<int> partner_;
  int merge_ = -1;  // evaluate(): the active leg that became too short between two corners
  std::vector<std::size_t> inward_;  // evaluate(): active corners whose legs pull them inward

  bool make_vertex(std::span<const ChainNode> nodes, std::size_t i, std::size_t j);
  bool closed_ = false;
  double wrap_ = 0.0;  // a cycle of corners only: the coupling of the last variable to the first

  bool newton_step_of(std::size_t vars);
  std::vector<Point> at_, unit_;  // per active node its point; per active leg its direction
  std::vector<Point> normal_;     // per active corner its outward normal at at_
  std::vector<Point> trial_at_, trial_normal_;  // the line search's
  double length_ = 0.0;                         // the chain's length at at_
  std::vector<double> leg_;                     // per active leg its length
  std::vector<Point> direction_;                // per leg of the chain, after a success
  int steps_ = 0;
};

}  // namespace tspcn::tour
