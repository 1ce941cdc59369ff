#include "heuristic/ruin_and_recreate.hpp"

#include <algorithm>

#include "heuristic/leg_insertion.hpp"

namespace tspcn::heuristic {

void RuinAndRecreate::apply(TourState& tour, std::mt19937_64& rng, std::vector<int>& touched) {
  const int n = tour.size();
  std::uniform_int_distribution<int> position(0, n - 1),
      size(3, std::max(3, std::min(most_, n / 3)));
  const int want = size(rng);
  const Route& route = instance_.route();
  removed_.clear();
  int seed = tour.at(position(rng));
  while (route.pinned(seed)) seed = tour.succ(seed);
  removed_.push_back(seed);
  for (std::size_t i = 0; i < removed_.size() && static_cast<int>(removed_.size()) < want; ++i)
    for (int nb : neighbors_.of(removed_[i]))
      if (static_cast<int>(removed_.size()) < want && !route.pinned(nb) &&
          std::find(removed_.begin(), removed_.end(), nb) == removed_.end())
        removed_.push_back(nb);
  kept_.clear();
  for (int id : tour.order())
    if (std::find(removed_.begin(), removed_.end(), id) == removed_.end()) kept_.push_back(id);
  TourState rebuilt(instance_.size(), kept_, tour.route());
  for (int id : kept_) rebuilt.point(id) = tour.point(id);
  std::shuffle(removed_.begin(), removed_.end(), rng);
  for (int id : removed_) insert_cheapest(instance_, neighbors_, rebuilt, id);
  tour = rebuilt;
  for (int id : removed_) touched.insert(touched.end(), {id, tour.pred(id), tour.succ(id)});
}

}  // namespace tspcn::heuristic
