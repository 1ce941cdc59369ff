// The branch and bound's open nodes (internal): a partial visiting order, stored as a link to its
// parent's order, and its points packed as numbers.
#pragma once

#include <atomic>
#include <cstddef>
#include <memory>
#include <vector>

#include "tspcn/geometry.hpp"

namespace tspcn::exact {

// A node's order, shared with its descendants: its parent's order with one target inserted
// (the root holds its whole order). Links live as long as a descendant does; `live` counts them.
// Links may be made and freed on any thread (the counter is atomic); order() only reads.
struct OrderLink {
  std::shared_ptr<const OrderLink> parent;
  std::vector<int> root;  // the root's order (the root only)
  int after = 0;          // the target went in after this position of the parent's order
  int id = -1;
  int size = 0;
  std::atomic<std::size_t>* live = nullptr;

  OrderLink(std::vector<int> order, std::atomic<std::size_t>* counter);
  OrderLink(std::shared_ptr<const OrderLink> from, int position, int target);
  OrderLink(const OrderLink&) = delete;
  OrderLink& operator=(const OrderLink&) = delete;
  ~OrderLink();

  // The order, rebuilt from the root: O(size x depth).
  void order(std::vector<int>& out, std::vector<const OrderLink*>& chain) const;
};
// Bytes a link holds beyond its root order (the object and its shared control block).
constexpr std::size_t kLinkBytes = sizeof(OrderLink) + 32;

// A solved node's points, `dimension` numbers each, shared with its unsolved children (each of
// which adds one point). `live` sums the bytes of the blocks alive (atomic: made and freed on any
// thread).
struct PointBlock {
  std::vector<double> coordinates;
  std::atomic<std::size_t>* live = nullptr;

  PointBlock(std::vector<double> packed, std::atomic<std::size_t>* counter);
  PointBlock(const PointBlock&) = delete;
  PointBlock& operator=(const PointBlock&) = delete;
  ~PointBlock();
  std::size_t bytes() const { return sizeof(PointBlock) + 32 + coordinates.capacity() * 8; }
};

struct Node {
  // Solved: its own bound, or the smallest of its children's insertion bounds once looked ahead.
  // Not solved yet (a child put on the heap as it was made): its insertion bound or its
  // parent's, the larger; its points are the parent's with the new target's insertion point.
  double bound;
  long serial;
  std::shared_ptr<const OrderLink> order;
  // Solved: its points. Not solved: its parent's, `inserted` going in after position
  // order->after (the warm start of its solve).
  std::shared_ptr<const PointBlock> points;
  Point inserted{};
  bool solved = true;
  bool looked_ahead = false;
  // Once looked ahead: the farthest and second farthest untouched targets its scan found (the
  // same points give the same scan: not repeated when it comes off the heap again).
  int farthest = -1, second = -1;
  int size() const { return order->size; }
  // Its own bytes (the order links and point blocks it shares are counted apart).
  static constexpr std::size_t bytes() { return sizeof(Node); }
  // Its points: the block's, with `inserted` put in where an unsolved node's target went.
  void points_into(int dimension, std::vector<Point>& out) const;
};

// An open node on the heap, with the keys it is ordered by beside it (comparing them does not
// touch the node: a heap of millions stays in fewer cache lines).
struct OpenEntry {
  double bound;
  int size;
  long serial;
  std::unique_ptr<Node> node;
};

// Heap order: smallest bound first; among equal bounds the deeper node, then the older.
struct LaterFirst {
  bool operator()(const OpenEntry& a, const OpenEntry& b) const {
    if (a.bound != b.bound) return a.bound > b.bound;
    if (a.size != b.size) return a.size < b.size;
    return a.serial > b.serial;
  }
};

std::vector<double> packed(const std::vector<Point>& points, int dimension);
void unpack(const std::vector<double>& coordinates, int dimension, std::vector<Point>& points);

}  // namespace tspcn::exact
