#include "heuristic/iterated_local_search.hpp"

#include <algorithm>
#include <atomic>
#include <barrier>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <thread>

#include "exact/greedy_completion.hpp"
#include "heuristic/cheapest_insertion.hpp"
#include "heuristic/construction.hpp"
#include "heuristic/local_search.hpp"
#include "heuristic/neighbor_lists.hpp"
#include "heuristic/route_opening.hpp"
#include "heuristic/skeleton_search.hpp"
#include "heuristic/tour_state.hpp"
#include "tour/route_legs.hpp"
#include "tspcn/fixed_order_optimizer.hpp"

namespace tspcn::heuristic {
namespace {

constexpr int kNeighbors = 10;
constexpr int kMaxSegment = 120;    // longest segment a perturbation moves
constexpr int kWindowMargin = 3;    // positions re-optimised beyond those a move touched, at least
constexpr int kWindowCorners = 2;   // ... and up to this many tour corners beyond them
constexpr int kDescentRounds = 30;  // local search + full re-optimisation rounds at the start
constexpr int kCompressRounds = 5;  // compress-and-reinsert rounds after the descent
// Iterations between compress-and-reinsert rounds (the skeleton search). On the 8 hardest Mennell
// instances at 10 s, 3 seeds, mean gap: period 100, 50, 25 gave 1.99, 1.62, 1.47 % (Hilbert start);
// with cheapest insertion 25 -> 10 gave 1.80 -> 1.18 % (bubbles6 3.2 -> 0.0 %), and 5 no better.
constexpr int kCompressPeriod = 10;
constexpr int kSkeletonRounds = 3;  // local search + re-optimisation rounds of compress_cheaply
constexpr int kSkeletonIterations = 20;  // iterations of a skeleton search (compress rounds)
// Largest targets x skeleton size for which the skeleton search runs (one covering check costs
// that; measured on usa13509, 13509 x 3369: 0.3-1.3 s per skeleton iteration, and at 60 s a tour
// 2 % shorter than with the cheap round, 10.68e6 against 10.90e6).
constexpr double kMaxSkeletonWork = 1e8;
constexpr double kRuinShare = 0.5;  // share of perturbations that ruin and recreate a region
constexpr int kRuinSize = 30;       // most targets a ruin removes
// A tour longer than the current one by less than this fraction (shrinking to 0 over the budget)
// is accepted one time in eight: diversification. Without it the search stalls (pcb442_or2:
// 325.685 from 47 s to 180 s, 1.8 % above bks). On the 10 Mennell instances worst at n/10 s,
// 2 seeds, mean gap: 0.001 -> 0.941 %, 0.01 -> 0.718 %, 0.03 -> 0.562 %, 0.06 -> 0.530 %; all 62
// at 10 s, seed 1: 0.251 % (0.001), 0.210 % (0.03), 0.203 % (0.06).
constexpr double kAcceptWorse = 0.06;
constexpr long kEpochIterations = 200;         // iterations of each island between exchanges
constexpr std::size_t kHugeInstance = 200000;  // targets; see Search::start
// Targets up to which cheapest insertion gives the first order (else the Hilbert curve). On
// usa13509 at 60 s it gave 11.07e6 against 10.82e6 from the curve; measured better up to 1000.
constexpr std::size_t kInsertionLimit = 10000;
constexpr double kCompressSolves = 5;  // full solves a first compress round is reckoned to cost
// With a time limit, first tours are built while they stay within this share of it (see start()).
constexpr double kStartShare = 0.2;

// Island i's seed: island 0 keeps the user's seed (one thread is the plain search).
std::uint64_t island_seed(std::uint64_t seed, int island) {
  return seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(island);
}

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
  /// SolveOptions::starts): the search goes on from the shortest tour.
  void start() {
    double started = clock_.seconds();  // the first start's construction counts too
    if (ids_.size() > 3) neighbors_.emplace(inst_, ids_, kNeighbors);
    tour_.emplace(inst_.size(), ids_.size() <= 3 ? ids_ : first_order(), inst_.route());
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
    // Until a full solve is timed: about 10 s per million targets here (measured: 9 s).
    if (huge) solve_seconds_ = 1e-5 * static_cast<double>(ids_.size());
    min_gain_ = 1e-10 * std::max(first_length, 1e-9 * inst_.diameter());
    skeleton_search_.emplace(inst_, ids_, optimizer_, min_gain_);
    local_search_.emplace(MoveContext{inst_, *neighbors_, min_gain_}, inst_.size());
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
      if (reporter_) clock_.report(iterations_, shared_best());
      // Huge tours move paths in place, so the array's start stays put: a random first position
      // each iteration (the search does worse with a fixed start; see TourState::move_path; on
      // team3_300 this alone restored 0 % from 3.2 %). O(n), as is the copy below.
      if (tour.size() > TourState::kRebuildLimit)
        tour.rotate_to(tour.at(std::uniform_int_distribution<int>(0, tour.size() - 1)(rng_)));
      saved_ = tour;
      touched_.clear();
      if (std::uniform_real_distribution<double>(0, 1)(rng_) < kRuinShare)
        ruin_and_recreate(tour);
      else
        perturb(tour);
      queue_ = touched_;
      local_search_->run(tour, queue_, touched_);
      double length = reoptimize_touched(tour);
      ++iterations_;
      if (iterations_ % kCompressPeriod == 0 && !clock_.out_of_time(compress_reserve()))
        length = compress_and_reinsert(tour, length);
      const double progress = clock_.progress(iterations_);
      const double threshold = kAcceptWorse * (1.0 - progress) * current_;
      const bool shorter = length < current_ - min_gain_;
      if (shorter || (length < current_ + threshold && (rng_() & 7) == 0)) {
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
    for (std::size_t k = 3; k < shuffled.size(); ++k) insert_cheapest(grown, shuffled[k]);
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

  // Swaps two adjacent random segments (a double bridge kept local), sometimes reversing one.
  // On an open route a draw that would remove the locked edge is drawn again (a few times).
  void perturb(TourState& tour) {
    const int n = tour.size();
    const int longest = std::max(1, std::min(kMaxSegment, (n - 2) / 2));
    std::uniform_int_distribution<int> position(0, n - 1), length(1, longest);
    int p0, l1, l2;
    for (int draw = 0;; ++draw) {
      p0 = position(rng_);
      l1 = length(rng_), l2 = length(rng_);
      if (tour.removable(tour.at(p0), tour.at((p0 + 1) % n)) &&
          tour.removable(tour.at((p0 + l1) % n), tour.at((p0 + l1 + 1) % n)) &&
          tour.removable(tour.at((p0 + l1 + l2) % n), tour.at((p0 + l1 + l2 + 1) % n)))
        break;
      if (draw == 8) return;
    }
    const int first = tour.at((p0 + 1) % n), last = tour.at((p0 + l1) % n);
    const int after = tour.at((p0 + l1 + l2) % n);
    const int before = tour.at(p0), next = tour.at((p0 + l1 + l2 + 1) % n);
    const bool reversed = (rng_() & 3) == 0;
    tour.move_path(first, last, after, reversed);
    touched_.insert(touched_.end(), {before, first, last, after, next, tour.succ(after)});
  }

  // Removes a random target and up to kRuinSize of its nearest targets (neighbours of
  // neighbours), then reinserts them one by one, in random order, where each costs least.
  void ruin_and_recreate(TourState& tour) {
    const int n = tour.size();
    std::uniform_int_distribution<int> position(0, n - 1),
        size(3, std::max(3, std::min(kRuinSize, n / 3)));
    const int want = size(rng_);
    const Route& route = inst_.route();
    removed_.clear();
    int seed = tour.at(position(rng_));
    while (route.pinned(seed)) seed = tour.succ(seed);  // an open route's nodes stay
    removed_.push_back(seed);
    for (std::size_t i = 0; i < removed_.size() && static_cast<int>(removed_.size()) < want; ++i)
      for (int nb : neighbors_->of(removed_[i]))
        if (static_cast<int>(removed_.size()) < want && !route.pinned(nb) &&
            std::find(removed_.begin(), removed_.end(), nb) == removed_.end())
          removed_.push_back(nb);
    kept_.clear();
    for (int id : tour.order())
      if (std::find(removed_.begin(), removed_.end(), id) == removed_.end()) kept_.push_back(id);
    TourState rebuilt(inst_.size(), kept_, inst_.route());
    for (int id : kept_) rebuilt.point(id) = tour.point(id);
    std::shuffle(removed_.begin(), removed_.end(), rng_);
    for (int id : removed_) insert_cheapest(rebuilt, id);
    tour = rebuilt;
    for (int id : removed_) touched_.insert(touched_.end(), {id, tour.pred(id), tour.succ(id)});
  }

  // Re-optimises the points around the touched targets (a window when they are close together,
  // else the whole tour) and returns the tour's length.
  double reoptimize_touched(TourState& tour) {
    const int n = tour.size();
    positions_.clear();
    for (int id : touched_) positions_.push_back(tour.position(id));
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
    const Route& route = inst_.route();
    if (route.pinned(id) || route.no_leg(tour.pred(id), id) || route.no_leg(id, tour.succ(id)))
      return true;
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
    insert_all_cheapest(small, passive_);
    const double length = full_solve(small, true);
    if (!(length < current - min_gain_)) return current;
    tour = small;
    return length;
  }

  // Inserts every target of `ids` (none on the tour) on the leg of `tour` next to one of its
  // neighbours where its detour is least, in waves: all targets with a neighbour on the tour at
  // once (several on one leg in their order along it), then those with a neighbour among the
  // inserted, ... O(n log n) per wave, not O(n) per target.
  void insert_all_cheapest(TourState& tour, std::vector<int> ids) {
    struct Pending {
      int after;
      double along;
      int id;
      Point point;
    };
    std::vector<Pending> pending;
    std::vector<int> alone, order;
    while (!ids.empty()) {
      pending.clear();
      alone.clear();
      for (int id : ids) {
        const LegChoice leg = cheapest_leg_near(tour, id);
        if (leg.after < 0) {
          alone.push_back(id);
          continue;
        }
        const Point pa = tour.point(leg.after), pb = tour.point(tour.succ(leg.after));
        const double len2 = dot(pb - pa, pb - pa);
        const double along = len2 > 0.0 ? dot(leg.point - pa, pb - pa) / len2 : 0.0;
        pending.push_back({leg.after, along, id, leg.point});
      }
      if (pending.empty()) {  // no neighbour on the tour: one is put on its best leg of all,
        insert_cheapest(tour, alone.back());  // which gives the next wave its neighbours
        alone.pop_back();
        ids.swap(alone);
        continue;
      }
      std::sort(pending.begin(), pending.end(), [&](const Pending& x, const Pending& y) {
        if (x.after != y.after) return tour.position(x.after) < tour.position(y.after);
        return x.along != y.along ? x.along < y.along : x.id < y.id;
      });
      order.clear();
      std::size_t next = 0;
      for (int id : tour.order()) {
        order.push_back(id);
        for (; next < pending.size() && pending[next].after == id; ++next)
          order.push_back(pending[next].id);
      }
      TourState grown(inst_.size(), order, inst_.route());
      for (int id : tour.order()) grown.point(id) = tour.point(id);
      for (const Pending& p : pending) grown.point(p.id) = p.point;
      tour = std::move(grown);
      ids.swap(alone);
    }
  }

  // Where a target goes: after `after` (-1: nowhere yet), at `point`, at this extra length.
  struct LegChoice {
    int after = -1;
    double cost = std::numeric_limits<double>::infinity();
    Point point{};
  };

  // Keeps the leg after `a` in `best` when the detour through target `id`'s disk is shorter there.
  void try_leg(const TourState& tour, int id, int a, LegChoice& best) const {
    const int b = tour.succ(a);
    const auto d = tour::detour_on_leg(tour.route(), inst_[id], a, tour.point(a), b, tour.point(b));
    if (d.cost < best.cost) best = {a, d.cost, d.point};
  }

  // The leg next to one of `id`'s neighbours on the tour where its detour is least (after = -1
  // when none of them is on the tour).
  LegChoice cheapest_leg_near(const TourState& tour, int id) const {
    LegChoice best;
    for (int nb : neighbors_->of(id))
      if (tour.contains(nb)) try_leg(tour, id, nb, best), try_leg(tour, id, tour.pred(nb), best);
    return best;
  }

  // Inserts `id` on the leg where the detour through its disk is shortest (legs next to its
  // neighbours; all legs when none of them is on the tour).
  void insert_cheapest(TourState& tour, int id) {
    LegChoice best = cheapest_leg_near(tour, id);
    if (best.after < 0)
      for (int a : tour.order()) try_leg(tour, id, a, best);
    tour.insert_after(id, best.after);
    tour.point(id) = best.point;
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
  std::mt19937_64 rng_;
  double min_gain_ = 0.0;
  double last_bound_ = 0.0;
  double solve_seconds_ = 0.0;      // the last full solve of the whole tour took this long
  double compress_seconds_ = -1.0;  // the last compress round took this long (-1: none yet)
  SolveStatistics stats_;
  std::optional<NeighborLists> neighbors_;
  std::optional<LocalSearch> local_search_;
  std::optional<TourState> tour_;
  TourState best_{0, {}}, saved_{0, {}};
  double current_ = 0.0, best_length_ = 0.0;
  long iterations_ = 0;
  bool trivial_ = false, reporter_ = true;
  std::atomic<double>* shared_best_ = nullptr;
  std::vector<int> touched_, queue_, positions_, active_, passive_, removed_, kept_;
  std::vector<Point> points_;
};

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
  int best = 0;
  for (int i = 1; i < count; ++i)
    if (islands[i]->best_length() < islands[best]->best_length()) best = i;
  std::string reason;
  for (const auto& r : reasons)
    if (!r.empty()) reason = r;
  SearchOutcome out = islands[best]->finish(reason);
  for (int i = 0; i < count; ++i) {
    if (i == best) continue;
    const SolveStatistics& other = islands[i]->statistics();
    out.statistics.iterations += islands[i]->iterations();
    out.statistics.improvements += other.improvements;
    out.statistics.starts += other.starts;
    out.statistics.optimizer_calls += other.optimizer_calls;
    out.statistics.newton_steps += other.newton_steps;
  }
  return out;
}

}  // namespace

SearchOutcome iterated_local_search(const Instance& instance, const std::vector<int>& ids,
                                    const SolveOptions& options, SearchClock& clock) {
  if (options.threads > 1) return island_search(instance, ids, options, clock);
  Search search(instance, ids, options, clock);
  search.start();
  return search.finish(search.iterate(std::numeric_limits<long>::max()));
}

}  // namespace tspcn::heuristic
