#include "fleet/plan_search.hpp"

#include <algorithm>
#include <barrier>
#include <limits>
#include <memory>
#include <thread>

#include "fleet/inter_route_descent.hpp"
#include "fleet/regroup.hpp"
#include "heuristic/iterated_local_search.hpp"

namespace tspcn::fleet {
namespace {

// Targets regrouped per iteration: between these, at most a fifth of them.
constexpr int kFewestRegrouped = 3, kMostRegrouped = 30;
// A plan whose objective is at most this share worse than the current one is accepted (shrinking
// to 0 over the budget), every other iteration; after this many iterations without a new best the
// search goes back to the best.
constexpr double kAcceptWorse = 0.01;
constexpr long kReturnToBest = 100;

class PlanIsland {
 public:
  PlanIsland(const PlanSearchContext& context, const Plan& start, RouteOptimizer& optimizer,
             std::mt19937_64& rng, bool reporter)
      : c_(context),
        optimizer_(optimizer),
        rng_(rng),
        best_(start),
        current_(start),
        best_score_(context.objective.score(start)),
        current_score_(best_score_),
        reporter_(reporter) {}

  /// Iterates until iteration `until` (then returns "") or the stopping rule (then returns why).
  std::string iterate(long until) {
    const Objective& objective = c_.objective;
    const int most = std::clamp(c_.stops / 5, kFewestRegrouped, kMostRegrouped);
    for (;; ++it_) {
      std::string stop =
          c_.clock.should_stop(it_, best_score_.violation > 0.0 ? std::numeric_limits<double>::max()
                                                                : best_score_.objective);
      if (stop.empty() && c_.options.max_iterations < 0 && c_.clock.out_of_time(c_.reserve))
        stop = "time limit";
      if (!stop.empty()) return stop;
      if (it_ >= until) return {};
      if (reporter_) c_.clock.report(it_, best_score_.objective);
      Plan plan = current_;
      const int count = kFewestRegrouped + static_cast<int>(rng_() % (most - kFewestRegrouped + 1));
      const std::vector<int> changed = regroup(plan, objective, c_.legs, c_.neighbors, count, rng_);
      for (int r : changed) optimizer_.optimize_points(plan.routes[r]);
      inter_route_descent(plan, objective, c_.legs, c_.neighbors, optimizer_, rng_, c_.clock);
      const Score s = objective.score(plan);
      ++since_best_;
      if (Objective::better(s, best_score_)) {
        best_ = plan, best_score_ = s, since_best_ = 0;
        ++improvements_;
      }
      const double share = kAcceptWorse * (1.0 - c_.clock.progress(it_));
      if (Objective::better(s, current_score_) ||
          (it_ % 2 == 0 && Objective::within(s, current_score_, share)))
        current_ = std::move(plan), current_score_ = s;
      if (since_best_ >= kReturnToBest)
        current_ = best_, current_score_ = best_score_, since_best_ = 0;
    }
  }

  /// Goes on from another island's best plan, if it is better than this one's.
  void adopt(const Plan& plan, const Score& score) {
    if (!Objective::better(score, best_score_)) return;
    best_ = current_ = plan;
    best_score_ = current_score_ = score;
    since_best_ = 0;
  }

  const Plan& best() const { return best_; }
  const Score& best_score() const { return best_score_; }
  long iterations() const { return it_; }
  long improvements() const { return improvements_; }

 private:
  const PlanSearchContext& c_;
  RouteOptimizer& optimizer_;
  std::mt19937_64& rng_;
  Plan best_, current_;
  Score best_score_, current_score_;
  long it_ = 0, since_best_ = 0, improvements_ = 0;
  bool reporter_;
};

}  // namespace

PlanSearchOutcome search_plans(const PlanSearchContext& context, const Plan& start,
                               RouteOptimizer& optimizer, std::mt19937_64& rng, int threads) {
  const int count = std::max(1, threads);
  const PlanLegs& legs = context.legs;
  // Islands 1, 2, ...: their own optimizer and random numbers.
  std::vector<std::unique_ptr<RouteOptimizer>> optimizers;
  std::vector<std::unique_ptr<std::mt19937_64>> rngs;
  std::vector<std::unique_ptr<PlanIsland>> islands;
  islands.push_back(std::make_unique<PlanIsland>(context, start, optimizer, rng, true));
  for (int i = 1; i < count; ++i) {
    optimizers.push_back(
        std::make_unique<RouteOptimizer>(legs.instance(), legs.ends(), legs.schedule()));
    rngs.push_back(
        std::make_unique<std::mt19937_64>(heuristic::island_seed(context.options.seed, i)));
    islands.push_back(
        std::make_unique<PlanIsland>(context, start, *optimizers.back(), *rngs.back(), false));
  }
  std::vector<std::string> reasons(count);
  if (count == 1) {
    reasons[0] = islands[0]->iterate(std::numeric_limits<long>::max());
  } else {
    bool done = false;
    long epoch_end = 0;
    auto exchange = [&]() noexcept {
      int best = 0;
      for (int i = 1; i < count; ++i)
        if (Objective::better(islands[i]->best_score(), islands[best]->best_score())) best = i;
      for (int i = 0; i < count; ++i)
        if (i != best) islands[i]->adopt(islands[best]->best(), islands[best]->best_score());
      done = std::any_of(reasons.begin(), reasons.end(), [](const auto& r) { return !r.empty(); });
      epoch_end += kPlanEpochIterations;
    };
    exchange();  // sets the first epoch's end
    std::barrier sync(count, exchange);
    std::vector<std::thread> workers;
    for (int i = 0; i < count; ++i)
      workers.emplace_back([&, i] {
        while (!done) {
          reasons[i] = islands[i]->iterate(epoch_end);
          sync.arrive_and_wait();
        }
      });
    for (auto& w : workers) w.join();
  }
  PlanSearchOutcome out;
  int best = 0;
  for (int i = 0; i < count; ++i) {
    if (Objective::better(islands[i]->best_score(), islands[best]->best_score())) best = i;
    if (!reasons[i].empty()) out.stop_reason = reasons[i];
    out.iterations += islands[i]->iterations();
    out.improvements += islands[i]->improvements();
  }
  out.best = islands[best]->best();
  out.score = islands[best]->best_score();
  for (const auto& o : optimizers) {
    out.optimizer_calls += o->optimizer_calls();
    out.newton_steps += o->newton_steps();
  }
  return out;
}

}  // namespace tspcn::fleet
