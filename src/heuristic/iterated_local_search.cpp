#include "heuristic/iterated_local_search.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <barrier>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <thread>

#include "exact/greedy_completion.hpp"
#include "heuristic/acceptance.hpp"
#include "heuristic/cheapest_insertion.hpp"
#include "heuristic/construction.hpp"
#include "heuristic/leg_insertion.hpp"
#include "heuristic/local_search.hpp"
#include "heuristic/neighbor_lists.hpp"
#include "heuristic/route_opening.hpp"
#include "heuristic/ruin_and_recreate.hpp"
#include "heuristic/search_parameters.hpp"
#include "heuristic/segment_swap.hpp"
#include "heuristic/shared_edge_crossover.hpp"
#include "heuristic/skeleton_search.hpp"
#include "heuristic/tour_state.hpp"
#include "tspcn/fixed_order_optimizer.hpp"

namespace tspcn::heuristic {
namespace {

using namespace params;  // the parameters of search_parameters.hpp

class Search {
 public:
  Search(const Instance& instance, const std::vector<int>& ids, const SolveOptions& options,
         SearchClock& clock)
      : inst_(instance),
        ids_(ids),
        opt_(options),
        clock_(clock),
        optimizer_(instance),
        rng_(options.seed) {
    for (int id : ids_)
      if (!instance.route().pinned(id)) stops_.push_back(id);
  }

  /// Construction, descent and the first skeleton rounds, from several first orders (see
  /// SolveOptions::starts): the search goes on from the shortest tour. With `random_first` (a
  /// population's other members) the first order is cheapest insertion in a random order.
  void start(bool random_first = false) {
    double started = clock_.seconds();  // the first start's construction counts too
    if (ids_.size() > 3) neighbors_.emplace(inst_, ids_, kNeighbors);
    const bool random = random_first && opt_.initial_order.empty() && ids_.size() > 3;
    tour_.emplace(inst_.size(),
                  ids_.size() <= 3 ? ids_
                  : random         ? random_insertion_order()
                                   : first_order(),
                  inst_.route());
    TourState& tour = *tour_;
    for (int id : ids_) tour.point(id) = inst_[id].anchor();
    if (ids_.size() <= 3) {  // one cyclic order only: the fixed-order optimum is the optimum
      current_ = full_solve(tour, false);
      best_ = tour;
      best_length_ = current_;
      trivial_ = true;
      return;
    }
    // The curve through the centres is a tour already; on huge instances the points are first
    // optimised after the descent's first round (a solve there costs seconds).
    const bool huge = ids_.size() > kHugeInstance;
    const double first_length = huge ? tour.length() : full_solve(tour, false);
    // Until a full solve is timed: about 13 s per million targets here (measured: 9 s at build
    // d68ab5b; 13 s at ef48a26 on 10^6 uniform disks, warm from the curve after a partial descent).
    if (huge) solve_seconds_ = 1.3e-5 * static_cast<double>(ids_.size());
    min_gain_ = 1e-10 * std::max(first_length, 1e-9 * inst_.diameter());
    skeleton_search_.emplace(inst_, ids_, optimizer_, min_gain_);
    acceptance_.emplace(min_gain_);
    local_search_.emplace(MoveContext{inst_, *neighbors_, min_gain_}, inst_.size());
    perturbations_[0] = std::make_unique<SegmentSwap>(kMaxSegment);
    perturbations_[1] = std::make_unique<RuinAndRecreate>(inst_, *neighbors_, kRuinSize);
    best_length_ = descend_and_compress(tour);
    best_ = tour;
    stats_.starts = 1;
    // The other first orders: cheapest insertion of the targets in a random order.
    const bool more = opt_.initial_order.empty() && ids_.size() <= kInsertionLimit;
    for (int k = 1; more && k < opt_.starts && another_start_fits(clock_.seconds() - started);
         ++k) {
      started = clock_.seconds();
      TourState other(inst_.size(), random_insertion_order(), inst_.route());
      full_solve(other, false);
      const double length = descend_and_compress(other);
      ++stats_.starts;
      if (length < best_length_ - min_gain_) best_ = other, best_length_ = length;
    }
    tour = best_;
    current_ = best_length_;
    publish();
  }

  /// Iterates until `until` iterations in all or the stopping rule; returns the stopping rule's
  /// reason, or empty when `until` was reached first.
  std::string iterate(long until) {
    if (trivial_) return "complete";
    TourState& tour = *tour_;
    std::string reason;
    while (iterations_ < until &&
           (reason = clock_.should_stop(iterations_, best_length_)).empty()) {
      if (clock_.out_of_time(solve_seconds_)) {  // time for the last full solve
        reason = "time limit";
        break;
      }
      if (reporter_) clock_.report(iterations_ + progress_offset_, shared_best());
      // Huge tours move paths in place, so the array's start stays put: a random first position
      // each iteration (the search does worse with a fixed start; see TourState::move_path; on
      // team3_300 this alone restored 0 % from 3.2 %). O(n), as is the copy below.
      if (tour.size() > TourState::kRebuildLimit)
        tour.rotate_to(tour.at(std::uniform_int_distribution<int>(0, tour.size() - 1)(rng_)));
      saved_ = tour;
      touched_.clear();
      // Ruin and recreate (kRuinShare of the iterations), else a segment swap.
      const bool ruin = std::uniform_real_distribution<double>(0, 1)(rng_) < kRuinShare;
      perturbations_[ruin ? 1 : 0]->apply(tour, rng_, touched_);
      queue_ = touched_;
      local_search_->run(tour, queue_, touched_);
      double length = reoptimize_touched(tour);
      ++iterations_;
      if (iterations_ % kCompressPeriod == 0 && !clock_.out_of_time(compress_reserve()))
        length = compress_and_reinsert(tour, length);
      if (acceptance_->accept(length, current_, clock_.progress(iterations_ + progress_offset_),
                              rng_)) {
        current_ = length;
        if (current_ < best_length_ - min_gain_) {
          best_ = tour;
          best_length_ = current_;
          ++stats_.improvements;
          publish();
        }
      } else {
        tour = saved_;
      }
    }
    return reason;
  }

  /// Goes on from a new tour through the same targets (a population's child), its points first
  /// those of `points` (a parent): solved, descended and compressed; it becomes this search's
  /// current and best tour (the old best is dropped). Returns its length.
  double restart_from(const std::vector<int>& order, const TourState& points) {
    TourState child(inst_.size(), order, inst_.route());
    for (int id : order) child.point(id) = points.point(id);
    full_solve(child, true);
    const double length = descend_and_compress(child);
    *tour_ = child;
    best_ = child;
    current_ = best_length_ = length;
    publish();
    return length;
  }

  /// The budget's progress and the progress lines count `offset` iterations besides this
  /// search's own (a population's iterations of the other searches).
  void set_progress_offset(long offset) { progress_offset_ = offset; }

  const NeighborLists& neighbors() const { return *neighbors_; }
  bool trivial() const { return trivial_; }
  double best_length() const { return best_length_; }
  long iterations() const { return iterations_; }
  const SolveStatistics& statistics() const { return stats_; }
  const TourState& best() const { return best_; }

  /// Continues from `tour` (another island's best), when it is shorter than this island's best.
  void adopt(const TourState& tour, double length) {
    if (trivial_ || !(length < best_length_ - min_gain_)) return;
    *tour_ = tour;
    best_ = tour;
    current_ = best_length_ = length;
  }

  /// Islands: the shortest length found by any of them (updated by each), and whether this one
  /// calls the progress callback.
  void share(std::atomic<double>* shared_best, bool reporter) {
    shared_best_ = shared_best;
    reporter_ = reporter;
  }

  SearchOutcome finish(const std::string& reason) {
    SearchOutcome out;
    out.statistics.iterations = iterations_;
    out.statistics.improvements = stats_.improvements;
    out.statistics.first_tour_seconds = stats_.first_tour_seconds;
    out.statistics.starts = stats_.starts;
    finish(best_, out, reason);
    return out;
  }

 private:
  // Descent (local search and full re-optimisation rounds), then compress-and-reinsert rounds:
  // returns the tour's length. The first call's descent times the first tour.
  double descend_and_compress(TourState& tour) {
    // The descent stops early at the time limit (large instances): the tour stays valid.
    // Time is kept for the last full solve (finish()) as long as the last one took.
    local_search_->set_stop_check([this, &tour] {
      if (reporter_ && clock_.report_due()) clock_.report(0, reported_length(tour));
      return clock_.out_of_time(solve_seconds_);
    });
    for (int round = 0; round < kDescentRounds && !clock_.out_of_time(solve_seconds_); ++round) {
      touched_.clear();
      const long moves = local_search_->run(tour, tour.order(), touched_);
      if (clock_.out_of_time(solve_seconds_)) break;  // finish() solves the points
      if (moves > 0) full_solve(tour, true);
      if (reporter_) clock_.report(0, reported_length(tour));
      if (moves == 0) break;
    }
    local_search_->set_stop_check(nullptr);
    double length = tour.length();
    if (stats_.starts == 0)
      stats_.first_tour_seconds = clock_.seconds();  // the descent's tour; the rounds improve it
    for (int round = 0; round < kCompressRounds && !clock_.out_of_time(compress_reserve());
         ++round) {
      const double shorter = compress_and_reinsert(tour, length);
      if (shorter >= length) break;
      length = shorter;
    }
    return length;
  }

  // The length the progress line shows while first tours are built: the shortest so far.
  double reported_length(const TourState& tour) const {
    return stats_.starts > 0 ? std::min(tour.length(), shared_best()) : tour.length();
  }

  // Whether another first tour is built, the last one having taken `last_seconds`: with an
  // iteration budget always (the result must not depend on the clock) unless the time is up,
  // else while the starts stay within kStartShare of the time limit.
  bool another_start_fits(double last_seconds) const {
    if (clock_.out_of_time(compress_reserve()) ||  // also the stop flag
        (opt_.target_length > 0.0 && shared_best() <= opt_.target_length))
      return false;
    if (opt_.max_iterations >= 0 || opt_.time_limit <= 0.0) return true;
    return clock_.seconds() + last_seconds <= kStartShare * opt_.time_limit;
  }

  // Cheapest insertion of the targets in a random order, from three of them (points at the
  // centres): a first order unlike the deterministic construction's (an open route's nodes are
  // put in afterwards).
  std::vector<int> random_insertion_order() {
    std::vector<int> shuffled = stops_;
    if (shuffled.size() < 3) return first_order();
    std::shuffle(shuffled.begin(), shuffled.end(), rng_);
    TourState grown(inst_.size(), std::vector<int>(shuffled.begin(), shuffled.begin() + 3));
    for (int id : shuffled) grown.point(id) = inst_[id].anchor();
    for (std::size_t k = 3; k < shuffled.size(); ++k)
      insert_cheapest(inst_, *neighbors_, grown, shuffled[k]);
    return open_route(inst_, grown.order());
  }

  // The user's initial order restricted to the searched targets, else cheapest insertion (a
  // space-filling curve on large instances).
  std::vector<int> first_order() const {
    if (opt_.initial_order.empty())
      return open_route(inst_, stops_.size() <= kInsertionLimit
                                   ? cheapest_insertion_order(inst_, stops_, *neighbors_)
                                   : space_filling_curve_order(inst_, stops_));
    std::vector<char> searched(inst_.size(), 0);
    for (int id : ids_) searched[id] = 1;
    std::vector<int> order;
    for (int id : opt_.initial_order)
      if (searched[id]) order.push_back(id);
    return order;
  }

  double full_solve(TourState& tour, bool warm) {
    const double started = clock_.seconds();
    const std::vector<int>& order = tour.order();
    const OrderOptimum r =
        warm ? optimizer_.solve(order, tour.points_in_order()) : optimizer_.solve(order);
    ++stats_.optimizer_calls;
    stats_.newton_steps += r.newton_steps;
    tour.set_points_in_order(r.points);
    last_bound_ = r.lower_bound;
    if (static_cast<int>(order.size()) == tour.size() &&
        tour.size() == static_cast<int>(ids_.size()))
      solve_seconds_ = clock_.seconds() - started;
    return r.length;
  }

  void publish() {
    if (!shared_best_) return;
    double seen = shared_best_->load();
    while (best_length_ < seen && !shared_best_->compare_exchange_weak(seen, best_length_)) {
    }
  }

  double shared_best() const {
    return shared_best_ ? std::min(best_length_, shared_best_->load()) : best_length_;
  }

  void finish(TourState& tour, SearchOutcome& out, const std::string& reason) {
    const double length = full_solve(tour, tour.size() > 3);
    out.order = tour.order();
    out.points = tour.points_in_order();
    out.length = length;
    out.order_lower_bound = last_bound_;
    out.stop_reason = reason;
    out.statistics.optimizer_calls = stats_.optimizer_calls;
    out.statistics.newton_steps = stats_.newton_steps;
  }

  // Re-optimises the points around the touched targets (a window when they are close together,
  // else the whole tour) and returns the tour's length.
  double reoptimize_touched(TourState& tour) {
    const int n = tour.size();
    positions_.clear();
    for (int id : touched_) positions_.push_back(tour.position(id));
    // Nothing touched (a segment swap that found no place on a tiny open route): the whole tour
    // (before, the arc below was read from an empty list; found by tests/stress/run under TSan).
    if (positions_.empty()) return full_solve(tour, true);
    std::sort(positions_.begin(), positions_.end());
    positions_.erase(std::unique(positions_.begin(), positions_.end()), positions_.end());
    // The shortest cyclic arc holding every touched position: the complement of the widest gap.
    int widest = n - positions_.back() + positions_.front(), arc_start = positions_.front();
    for (std::size_t i = 1; i < positions_.size(); ++i) {
      const int gap = positions_[i] - positions_[i - 1];
      if (gap > widest) widest = gap, arc_start = positions_[i];
    }
    const int arc = n - widest + 1;
    // Extend the window on each side past kWindowCorners corners of the tour: in between, points
    // lie on straight legs through their disks and slide freely when the tour contracts.
    const int before = corner_margin(tour, arc_start, -1, n / 4);
    const int after = corner_margin(tour, arc_start + arc - 1, +1, n / 4);
    if (arc + before + after >= n / 2) return full_solve(tour, true);
    points_ = tour.points_in_order();
    const double length =
        optimizer_.optimize_window(tour.order(), points_, arc_start - before, arc + before + after);
    ++stats_.optimizer_calls;
    tour.set_points_in_order(points_);
    return length;
  }

  // A corner of the tour: a point on its disk's boundary (or a point target) where the tour turns;
  // on an open route also its own nodes and the ends of the path.
  bool is_corner(const TourState& tour, int k) const {
    const int n = tour.size();
    const int id = tour.at(k);
    if (inst_.route().always_corner(tour.pred(id), id, tour.succ(id))) return true;
    const Target& t = inst_[id];
    const Point p = tour.point(tour.at(k));
    if (t.reach() > 0 && t.shape().deep_inside(p, 1e-9)) return false;
    return heuristic::is_corner(t, tour.point(tour.at((k + n - 1) % n)), p,
                                tour.point(tour.at((k + 1) % n)));
  }

  // Seconds to keep free before a compress round: as long as the last one took (before the
  // first, kCompressSolves full solves) plus the last full solve.
  double compress_reserve() const {
    return (compress_seconds_ >= 0.0 ? compress_seconds_ : kCompressSolves * solve_seconds_) +
           solve_seconds_;
  }

  // Improves the tour's skeleton (its corners; the other targets lie on its legs) by a short
  // search of its own, then puts the other targets back on their nearest legs. Keeps the result
  // when it is shorter than `current`; returns the tour's length.
  double compress_and_reinsert(TourState& tour, double current) {
    const double started = clock_.seconds();
    const double length = compress_and_reinsert_untimed(tour, current);
    compress_seconds_ = clock_.seconds() - started;
    return length;
  }

  double compress_and_reinsert_untimed(TourState& tour, double current) {
    int corners = 0;
    for (int k = 0; k < tour.size(); ++k) corners += is_corner(tour, k);
    // Covering checks every target against every leg: too costly on large instances.
    if (static_cast<double>(tour.size()) * corners > kMaxSkeletonWork)
      return compress_cheaply(tour, current);
    const Skeleton whole{tour.order(), tour.points_in_order(), current};
    // The skeleton also keeps the targets its legs would miss: its real size decides (usa13509:
    // 171 turning points, 3369 in the skeleton, 0.3-1.3 s per skeleton iteration).
    const Skeleton skeleton = skeleton_search_->corners_of(whole);
    acceptance_->set_skeleton_share(static_cast<double>(skeleton.order.size()) / tour.size());
    if (static_cast<double>(tour.size()) * static_cast<double>(skeleton.order.size()) >
        kMaxSkeletonWork)
      return compress_cheaply(tour, current);
    // Stops when the time left would not hold the longest skeleton iteration so far (on usa13509
    // up to 1.3 s) and two full solves.
    double last_check = clock_.seconds(), longest_iteration = 0.0;
    const Skeleton best = skeleton_search_->improve(skeleton, kSkeletonIterations, rng_, [&] {
      const double now = clock_.seconds();
      longest_iteration = std::max(longest_iteration, now - last_check);
      last_check = now;
      return clock_.out_of_time(longest_iteration + 2.0 * solve_seconds_);
    });
    if (!(best.length < current - min_gain_)) return current;
    std::vector<int> order = best.order;
    std::vector<Point> points = best.points;
    exact::insert_on_nearest_legs(inst_, ids_, order, points);
    TourState full(inst_.size(), order, inst_.route());
    full.set_points_in_order(points);
    const double length = full_solve(full, true);
    if (!(length < current - min_gain_)) return current;
    tour = full;
    return length;
  }

  // Drops every target that the tour merely passes through, improves the tour of the corners
  // alone (local search, points re-optimised), then puts the dropped targets back where they
  // cost least (near their neighbours): for instances too large for the skeleton search. Keeps the
  // result when it is shorter than `current`; returns the tour's length.
  double compress_cheaply(TourState& tour, double current) {
    active_.clear();
    passive_.clear();
    for (int k = 0; k < tour.size(); ++k)
      (is_corner(tour, k) ? active_ : passive_).push_back(tour.at(k));
    if (active_.size() < 4 || passive_.empty()) return current;
    TourState small(inst_.size(), active_, inst_.route());
    for (int id : active_) small.point(id) = tour.point(id);
    // The corners' own neighbour lists: those of the whole instance name mostly passive targets.
    const NeighborLists corner_neighbors(inst_, active_, kNeighbors);
    const MoveContext context{inst_, corner_neighbors, min_gain_};
    LocalSearch corner_search(context, inst_.size());
    // Stops at the time limit, keeping time for the reinsertion and two full solves.
    corner_search.set_stop_check([this] { return clock_.out_of_time(3.0 * solve_seconds_); });
    for (int round = 0; round < kSkeletonRounds && !clock_.out_of_time(3.0 * solve_seconds_);
         ++round) {
      touched_.clear();
      const long moves = corner_search.run(small, small.order(), touched_);
      full_solve(small, true);
      if (moves == 0) break;
    }
    std::shuffle(passive_.begin(), passive_.end(), rng_);
    insert_all_cheapest(inst_, *neighbors_, small, std::move(passive_));
    passive_.clear();
    const double length = full_solve(small, true);
    if (!(length < current - min_gain_)) return current;
    tour = small;
    return length;
  }

  // Number of positions from `from` (exclusive) in direction `dir` up to and including the
  // kWindowCorners-th corner: a point on its disk's boundary where the tour turns. At most `cap`.
  int corner_margin(const TourState& tour, int from, int dir, int cap) const {
    const int n = tour.size();
    int corners = 0, steps = 0;
    while (steps < cap && corners < kWindowCorners) {
      ++steps;
      const int k = ((from + dir * steps) % n + n) % n;
      if (is_corner(tour, k)) ++corners;
    }
    return std::max(steps, kWindowMargin);
  }

  const Instance& inst_;
  const std::vector<int>& ids_;
  std::vector<int> stops_;  // ids_ but an open route's own nodes
  const SolveOptions& opt_;
  SearchClock& clock_;
  FixedOrderOptimizer optimizer_;
  std::optional<SkeletonSearch> skeleton_search_;
  std::optional<Acceptance> acceptance_;
  std::mt19937_64 rng_;
  double min_gain_ = 0.0;
  double last_bound_ = 0.0;
  double solve_seconds_ = 0.0;      // the last full solve of the whole tour took this long
  double compress_seconds_ = -1.0;  // the last compress round took this long (-1: none yet)
  SolveStatistics stats_;
  std::optional<NeighborLists> neighbors_;
  std::optional<LocalSearch> local_search_;
  std::array<std::unique_ptr<Perturbation>, 2> perturbations_;  // segment swap, ruin and recreate
  std::optional<TourState> tour_;
  TourState best_{0, {}}, saved_{0, {}};
  double current_ = 0.0, best_length_ = 0.0;
  long iterations_ = 0;
  long progress_offset_ = 0;
  bool trivial_ = false, reporter_ = true;
  std::atomic<double>* shared_best_ = nullptr;
  std::vector<int> touched_, queue_, positions_, active_, passive_;
  std::vector<Point> points_;
};

// The shortest of several searches, finished, with the statistics of all of them (searches[i]
// for i < count).
SearchOutcome finish_shortest(std::vector<std::unique_ptr<Search>>& searches, int count,
                              const std::string& reason) {
  int best = 0;
  for (int i = 1; i < count; ++i)
    if (searches[i]->best_length() < searches[best]->best_length()) best = i;
  SearchOutcome out = searches[best]->finish(reason);
  for (int i = 0; i < count; ++i) {
    if (i == best) continue;
    const SolveStatistics& other = searches[i]->statistics();
    out.statistics.iterations += searches[i]->iterations();
    out.statistics.improvements += other.improvements;
    out.statistics.starts += other.starts;
    out.statistics.optimizer_calls += other.optimizer_calls;
    out.statistics.newton_steps += other.newton_steps;
  }
  return out;
}

// The islands: one search per thread from its own seed, exchanging their best tours.
SearchOutcome island_search(const Instance& instance, const std::vector<int>& ids,
                            const SolveOptions& options, SearchClock& clock) {
  const int count = std::max(1, options.threads);
  std::vector<SolveOptions> island_options(count, options);
  std::vector<std::unique_ptr<Search>> islands;
  std::atomic<double> shared_best{std::numeric_limits<double>::infinity()};
  for (int i = 0; i < count; ++i) {
    island_options[i].seed = island_seed(options.seed, i);
    islands.push_back(std::make_unique<Search>(instance, ids, island_options[i], clock));
    islands.back()->share(&shared_best, i == 0);
  }
  // Epochs of kEpochIterations iterations; between them every island continues from the shortest
  // tour (ties: the lowest island), so a fixed seed, thread count and iteration limit give one
  // result.
  std::vector<std::string> reasons(count);
  bool done = false;
  long epoch_end = 0;
  auto exchange = [&]() noexcept {
    int best = 0;
    for (int i = 1; i < count; ++i)
      if (islands[i]->best_length() < islands[best]->best_length()) best = i;
    for (int i = 0; i < count; ++i)
      if (i != best) islands[i]->adopt(islands[best]->best(), islands[best]->best_length());
    done = std::any_of(reasons.begin(), reasons.end(), [](const auto& r) { return !r.empty(); });
    epoch_end += kEpochIterations;
  };
  exchange();  // sets the first epoch's end
  std::barrier sync(count, exchange);
  std::vector<std::thread> threads;
  for (int i = 0; i < count; ++i)
    threads.emplace_back([&, i] {
      Search& island = *islands[i];
      island.start();
      sync.arrive_and_wait();
      while (!done) {
        reasons[i] = island.iterate(epoch_end);
        sync.arrive_and_wait();
      }
    });
  for (auto& t : threads) t.join();
  std::string reason;
  for (const auto& r : reasons)
    if (!r.empty()) reason = r;
  return finish_shortest(islands, count, reason);
}

// The population: searches in one thread, each from its own first tour (cheapest insertion, then
// in random orders) and seed. The first runs alone while it keeps improving; once it has gone
// kStallIterations without a shorter tour the others start, and they take turns of
// kGenerationIterations iterations; after each round the one with the longest best tour goes on
// from a child of the shortest and another (shared_edge_crossover.hpp), descended and
// compressed. From kPopulationShare of the budget on, the search holding the shortest tour goes
// on alone. Deterministic for a fixed seed and iteration limit (the limit counts the iterations
// of all of them).
SearchOutcome population_search(const Instance& instance, const std::vector<int>& ids,
                                const SolveOptions& options, SearchClock& clock, int count) {
  std::vector<SolveOptions> member_options(count, options);
  std::vector<std::unique_ptr<Search>> members;
  std::atomic<double> shared_best{std::numeric_limits<double>::infinity()};
  for (int i = 0; i < count; ++i) {
    member_options[i].seed = island_seed(options.seed, i);
    members.push_back(std::make_unique<Search>(instance, ids, member_options[i], clock));
    members.back()->share(&shared_best, true);
  }
  std::string reason;
  members[0]->start(false);
  if (members[0]->trivial()) return members[0]->finish("complete");
  const int wanted = count;
  count = 1;  // the others start once the first search stalls
  long total = 0;
  const long limit = options.max_iterations;
  // The member that holds the shortest tour (ties: the first).
  auto shortest = [&] {
    int best = 0;
    for (int i = 1; i < count; ++i)
      if (members[i]->best_length() < members[best]->best_length()) best = i;
    return best;
  };
  // One turn of member i: returns false when the search is over.
  auto turn = [&](int i) {
    const long iterations =
        limit >= 0 ? std::min(kGenerationIterations, limit - total) : kGenerationIterations;
    if (iterations <= 0) {
      reason = "iteration limit";
      return false;
    }
    Search& member = *members[i];
    const long before = member.iterations();
    member.set_progress_offset(total - before);
    reason = member.iterate(before + iterations);
    total += member.iterations() - before;
    return reason.empty();
  };
  // The first search alone while it keeps improving: turns of its own until kStallIterations
  // pass without a shorter tour (or the population's share of the budget is spent).
  for (long stalled = 0; stalled < kStallIterations && clock.progress(total) < kPopulationShare;) {
    const double before = members[0]->best_length();
    if (!turn(0)) return finish_shortest(members, 1, reason);
    stalled = members[0]->best_length() < before ? 0 : stalled + kGenerationIterations;
  }
  for (; count < wanted && clock.progress(total) < kPopulationShare; ++count) {
    if (!(reason = clock.should_stop(total, members[0]->best_length())).empty()) break;
    members[count]->start(true);
  }
  std::mt19937_64 rng(island_seed(options.seed, count));
  while (reason.empty()) {
    if (clock.progress(total) >= kPopulationShare) {  // the shortest goes on alone
      const int best = shortest();
      while (turn(best)) {
      }
      break;
    }
    for (int i = 0; i < count && turn(i); ++i) {
    }
    if (!reason.empty()) break;
    const int best = shortest();
    int worst = 0;  // ties: the last
    for (int i = 1; i < count; ++i)
      if (members[i]->best_length() >= members[worst]->best_length()) worst = i;
    if (best == worst) continue;
    int other = std::uniform_int_distribution<int>(0, count - 2)(rng);
    if (other >= best) ++other;
    const std::vector<int> child = shared_edge_crossover(
        members[best]->best(), members[other]->best(), members[best]->neighbors(), rng);
    if (!child.empty()) members[worst]->restart_from(child, members[best]->best());
  }
  return finish_shortest(members, count, reason);
}

}  // namespace

SearchOutcome iterated_local_search(const Instance& instance, const std::vector<int>& ids,
                                    const SolveOptions& options, SearchClock& clock) {
  if (options.threads > 1) return island_search(instance, ids, options, clock);
  if (options.population > 1 && ids.size() > 3 && ids.size() <= kPopulationLimit)
    return population_search(instance, ids, options, clock, options.population);
  Search search(instance, ids, options, clock);
  search.start();
  return search.finish(search.iterate(std::numeric_limits<long>::max()));
}

}  // namespace tspcn::heuristic
