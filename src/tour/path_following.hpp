// Central-path following for BarrierPath: the barrier weight schedule and the loop (internal).
#pragma once

#include <cmath>
#include <functional>

#include "tour/barrier_path.hpp"

namespace tspcn::tour {

// Where the next iterate starts when mu is cut: where it is (kNone), or moved by a predictor
// along the central path (BarrierPath::predict_secant, predict_tangent).
enum class Predictor { kNone, kSecant, kTangent };

// How fast the barrier weight falls. The fast schedule cuts mu by 20 once roughly centred and
// starts each weight from the path's tangent; the safe one, tried when the fast one fails
// (rarely: points jammed against a boundary), by 10 once well centred, with shorter steps and no
// predictor.
struct Schedule {
  double mu_reduction;
  double roughly_centred;  // scaled Newton decrement under which mu is cut
  double boundary_fraction;
  int final_steps = 0;  // steps at the final weight before the path is given up (0: no limit)
  Predictor predictor = Predictor::kNone;
};
// Measured (bench/optimizer_benchmark, 1000 random disks, cold whole solves, random / good
// order; Newton steps): cut by 50 at lambda < 2, no predictor: 38 / 57; the tangent: 23 / 28;
// cut by 20 at lambda < 4 with the tangent: 18 / 21 (1.99 / 3.24 ms -> 1.21 / 1.44 ms).
inline constexpr Schedule kFast{0.05, 4.0, 0.7, 0, Predictor::kTangent};
inline constexpr Schedule kSafe{0.1, 0.5, 0.5};
// A warm start's path: as the fast one, given up after 40 steps at the final weight (centring
// there took about 15 when it worked, before the predictor; measured on team4_400, 77 of 188 warm
// solves of the heuristic's first 300 iterations never centred, 356 steps each before the safe
// path; since the curved steps at disks, 4 of 254, and 49 steps a warm solve in all).
inline constexpr Schedule kFastWarm{0.05, 4.0, 0.7, 40, Predictor::kTangent};
// A window's path (the heuristic's re-optimisation around a move): the secant predictor, no
// linear solve. The tangent measured slower there: 1000 random disks in a good order, windows
// 0.016 ms without a predictor, 0.022 ms with the tangent (most take 5-8 steps, some 20-30: a
// point left against its disk's boundary, its slack only doubling each step). Newton
// steps a window, bubbles9 and its first 200 iterations: 29.6 without a predictor, 23.2 with the
// tangent, 22.4 with the secant (and the cut by 20 at lambda < 4).
inline constexpr Schedule kWindow{0.05, 4.0, 0.7, 0, Predictor::kSecant};
// Closely centred: the dual estimate from the Newton step is feasible (lambda < 1).
inline constexpr double kClosely = 0.5;
// Newton steps in a row with the same decrement after which a path is given up as stuck.
inline constexpr int kStalledSteps = 8;
// Follows the central path from weight mu. mu is cut whenever the iterate is roughly centred,
// down to mu_final; from there it is centred closely (where the Newton-step dual is feasible)
// and the certificate is tried. A window solve (no certificate) stops at mu_final. `give_up`,
// tried at every closely centred iterate, ends the path early when it returns true. `arrived`,
// when given, tells whether the path ended closely centred at mu_final (else it failed: a step
// went wrong or the steps ran out).
template <int D>
int follow_path(tour::BarrierPath<D>& path, double mu, double mu_final, int max_steps,
                const Schedule& schedule, const std::function<bool()>& certified,
                const std::function<bool()>& give_up = {}, bool* arrived = nullptr) {
  path.boundary_fraction = schedule.boundary_fraction;
  int steps = 0, stalled = 0, final_steps = 0;
  double last_lambda = -1.0;
  if (arrived) *arrived = false;
  path.forget_centre();
  auto predict = [&](double next) {
    if (schedule.predictor == Predictor::kSecant) path.predict_secant(mu, next);
    if (schedule.predictor == Predictor::kTangent) path.predict_tangent(mu, next);
  };
  while (steps < max_steps) {
    path.evaluate_legs(mu);
    const double lambda = path.newton_step(mu);
    ++steps;
    if (!std::isfinite(lambda)) break;
    // Stuck: the line search finds no step and the decrement stays put (seen on a warm start,
    // 330 steps at one lambda); the caller's next attempt decides.
    stalled = std::abs(lambda - last_lambda) <= 1e-12 * lambda ? stalled + 1 : 0;
    if (stalled >= kStalledSteps) break;
    last_lambda = lambda;
    if (mu <= mu_final && schedule.final_steps > 0 && ++final_steps > schedule.final_steps) break;
    const bool centred = lambda < kClosely;
    if (mu <= mu_final && centred && (!certified || certified())) {
      if (arrived) *arrived = true;
      break;
    }
    if (centred && give_up && give_up()) break;  // e.g. the bound already prunes the order
    if (mu > mu_final && lambda < schedule.roughly_centred) {
      const double next = std::max(mu * schedule.mu_reduction, mu_final);
      predict(next);
      mu = next;
    } else if (mu <= mu_final && centred) {
      predict(0.1 * mu);
      mu *= 0.1;  // centred at mu_final yet the gap is open: go further
      if (mu < 1e-30) break;
    }
  }
  return steps;
}

}  // namespace tspcn::tour
