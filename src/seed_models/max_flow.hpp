// Maximum flows and minimum cuts of a small directed network (Dinic's algorithm), for separating
// the generalised subtour cuts of T1 from fractional LP solutions (internal). The network is
// built once per LP solution and solved many times with other arcs from the source and to the
// sink.
#pragma once

#include <vector>

namespace tspcn::seed_models {

class FlowNetwork {
 public:
  explicit FlowNetwork(int vertices);

  int vertices() const { return static_cast<int>(first_.size()); }

  /// Adds the arc u -> v of capacity `forward` and v -> u of capacity `backward` (one edge of
  /// the residual network each way); returns the arc's id, for set_capacity.
  int add_arc(int u, int v, double forward, double backward = 0.0);

  /// Removes the arc added last (and its reverse): arcs added for one flow and removed after it.
  void remove_last_arc();

  /// The maximum flow from `source` to `sink` under the current capacities (flows start from
  /// zero each call). Stops early, with a value of at least `enough`, once that much flows.
  double max_flow(int source, int sink, double enough);

  /// After max_flow: the vertices the residual network reaches from the source (a minimum cut's
  /// source side, the smallest one), 1 per vertex inside.
  const std::vector<char>& source_side() const { return reached_; }

 private:
  bool levels(int source, int sink);
  double push(int v, int sink, double limit);

  std::vector<int> first_;  ///< per vertex: its first arc in the adjacency lists, -1 for none
  std::vector<int> next_, head_;
  std::vector<double> capacity_, flow_;
  std::vector<int> level_, cursor_, queue_;
  std::vector<char> reached_;
};

}  // namespace tspcn::seed_models
