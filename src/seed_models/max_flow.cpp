#include "seed_models/max_flow.hpp"

#include <algorithm>
#include <limits>

namespace tspcn::seed_models {
namespace {

// Residual capacity below this is none (LP values carry round-off of about 1e-9).
constexpr double kTiny = 1e-12;

}  // namespace

FlowNetwork::FlowNetwork(int vertices)
    : first_(vertices, -1), level_(vertices), cursor_(vertices), reached_(vertices, 0) {}

int FlowNetwork::add_arc(int u, int v, double forward, double backward) {
  const int arc = static_cast<int>(head_.size());
  // Arc 2k is u -> v, 2k + 1 its reverse v -> u: arc ^ 1 is the other direction.
  head_.push_back(v), capacity_.push_back(forward), next_.push_back(first_[u]), first_[u] = arc;
  head_.push_back(u), capacity_.push_back(backward), next_.push_back(first_[v]),
      first_[v] = arc + 1;
  flow_.resize(head_.size(), 0.0);
  return arc;
}

void FlowNetwork::remove_last_arc() {
  const int arc = static_cast<int>(head_.size()) - 2;
  first_[head_[arc + 1]] = next_[arc];  // arc leaves head_[arc + 1] (its reverse's head)
  first_[head_[arc]] = next_[arc + 1];
  for (auto* v : {&head_, &next_}) v->resize(arc);
  capacity_.resize(arc);
  flow_.resize(arc);
}

bool FlowNetwork::levels(int source, int sink) {
  std::fill(level_.begin(), level_.end(), -1);
  queue_.clear();
  queue_.push_back(source);
  level_[source] = 0;
  for (std::size_t k = 0; k < queue_.size(); ++k) {
    const int u = queue_[k];
    for (int a = first_[u]; a >= 0; a = next_[a])
      if (level_[head_[a]] < 0 && capacity_[a] - flow_[a] > kTiny) {
        level_[head_[a]] = level_[u] + 1;
        queue_.push_back(head_[a]);
      }
  }
  return level_[sink] >= 0;
}

double FlowNetwork::push(int v, int sink, double limit) {
  if (v == sink) return limit;
  for (int& a = cursor_[v]; a >= 0; a = next_[a]) {
    const int w = head_[a];
    const double room = capacity_[a] - flow_[a];
    if (level_[w] != level_[v] + 1 || room <= kTiny) continue;
    const double pushed = push(w, sink, std::min(limit, room));
    if (pushed > 0.0) {
      flow_[a] += pushed;
      flow_[a ^ 1] -= pushed;
      return pushed;
    }
  }
  return 0.0;
}

double FlowNetwork::max_flow(int source, int sink, double enough) {
  std::fill(flow_.begin(), flow_.end(), 0.0);
  double total = 0.0;
  while (total < enough && levels(source, sink)) {
    cursor_ = first_;
    while (total < enough) {
      const double pushed = push(source, sink, std::numeric_limits<double>::infinity());
      if (pushed <= 0.0) break;
      total += pushed;
    }
  }
  // The source side: what the last level graph reached (levels() ran on the final residual
  // network unless `enough` stopped the loop, when the side is not needed).
  for (int u = 0; u < vertices(); ++u) reached_[u] = level_[u] >= 0 ? 1 : 0;
  return total;
}

}  // namespace tspcn::seed_models
