#include "exact/open_node.hpp"

namespace tspcn::exact {

OrderLink::OrderLink(std::vector<int> order, std::atomic<std::size_t>* counter)
    : root(std::move(order)), size(static_cast<int>(root.size())), live(counter) {
  live->fetch_add(1, std::memory_order_relaxed);
}

OrderLink::OrderLink(std::shared_ptr<const OrderLink> from, int position, int target)
    : parent(std::move(from)),
      after(position),
      id(target),
      size(parent->size + 1),
      live(parent->live) {
  live->fetch_add(1, std::memory_order_relaxed);
}

OrderLink::~OrderLink() {
  live->fetch_sub(1, std::memory_order_relaxed);
}

void OrderLink::order(std::vector<int>& out, std::vector<const OrderLink*>& chain) const {
  chain.clear();
  for (const OrderLink* l = this; l->parent; l = l->parent.get()) chain.push_back(l);
  const OrderLink* root_link = chain.empty() ? this : chain.back()->parent.get();
  out = root_link->root;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it)
    out.insert(out.begin() + (*it)->after + 1, (*it)->id);
}

PointBlock::PointBlock(std::vector<double> packed, std::atomic<std::size_t>* counter)
    : coordinates(std::move(packed)), live(counter) {
  live->fetch_add(bytes(), std::memory_order_relaxed);
}

PointBlock::~PointBlock() {
  live->fetch_sub(bytes(), std::memory_order_relaxed);
}

void Node::points_into(int dimension, std::vector<Point>& out) const {
  unpack(points->coordinates, dimension, out);
  if (!solved) out.insert(out.begin() + order->after + 1, inserted);
}

std::vector<double> packed(const std::vector<Point>& points, int dimension) {
  std::vector<double> out;
  out.reserve(points.size() * dimension);
  for (const Point& p : points) {
    out.push_back(p.x);
    out.push_back(p.y);
    if (dimension == 3) out.push_back(p.z);
  }
  return out;
}

void unpack(const std::vector<double>& coordinates, int dimension, std::vector<Point>& points) {
  points.resize(coordinates.size() / dimension);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double* c = &coordinates[k * dimension];
    points[k] = Point{c[0], c[1], dimension == 3 ? c[2] : 0.0};
  }
}

}  // namespace tspcn::exact
