#include "heuristic/local_search.hpp"

#include "heuristic/or_opt.hpp"
#include "heuristic/three_opt.hpp"
#include "heuristic/two_opt.hpp"

namespace tspcn::heuristic {

LocalSearch::LocalSearch(const MoveContext& context, std::size_t target_count)
    : queued_(target_count, 0) {
  operators_.push_back(std::make_unique<TwoOpt>(context));
  operators_.push_back(std::make_unique<OrOpt>(context));
  operators_.push_back(std::make_unique<ThreeOpt>(context));
}

long LocalSearch::run(TourState& tour, const std::vector<int>& queue, std::vector<int>& touched) {
  std::deque<int>& fifo = fifo_;
  fifo.clear();
  for (int id : queue)
    if (!queued_[id]) queued_[id] = 1, fifo.push_back(id);
  long moves = 0;
  for (long taken = 1; !fifo.empty(); ++taken) {
    if (stop_ && taken % 1024 == 0 && stop_()) {
      for (int id : fifo) queued_[id] = 0;
      fifo.clear();
      break;
    }
    const int id = fifo.front();
    fifo.pop_front();
    queued_[id] = 0;
    for (auto& op : operators_) {
      moved_.clear();
      if (!op->improve(tour, id, moved_)) continue;
      ++moves;
      touched.insert(touched.end(), moved_.begin(), moved_.end());
      for (int t : moved_)
        if (!queued_[t]) queued_[t] = 1, fifo.push_back(t);
      if (!queued_[id]) queued_[id] = 1, fifo.push_back(id);
      break;
    }
  }
  return moves;
}

}  // namespace tspcn::heuristic
