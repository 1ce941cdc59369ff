// The barrier path-following Newton method behind FixedOrderOptimizer (internal).
//
// Variables are the offsets y_k = p_k - c_k of the free positions of a sequence (c_k: the
// target's anchor), a cycle or, with a missing leg, the chain that the cycle becomes without it.
// For a barrier weight mu the method minimises
//   F(y) = sum_legs [t - mu log t]  (t = mu + sqrt(mu^2 + |d|^2), d the leg vector)
//        - mu sum_free sum_terms log g(y_k)
// the SOC barrier with the leg epigraph variables eliminated in closed form, and each target's
// shape given by its barrier terms (src/shapes/barrier_terms.hpp). Steps are damped by a
// backtracking line search on F, from the longest step that stays inside; at a disk position
// near its boundary the step is curved, round the disk's centre (fill_moves). The gradient of a leg
// term is w = d/t with |w| < 1: the dual directions of the certificate.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <span>
#include <vector>

#include "shapes/barrier_terms.hpp"
#include "tour/block_tridiagonal.hpp"
#include "tour/log1p_ratio.hpp"

namespace tspcn::tour {

template <int D>
class BarrierPath {
 public:
  using Vec = Eigen::Matrix<double, D, 1>;
  using Mat = Eigen::Matrix<double, D, D>;

  using Term = shapes::Term<D>;

  // Problem data, set by the caller before run(): anchors (translated), which positions move,
  // the starting offsets (strictly inside for free positions), and the barrier terms of
  // position k, terms[first_term[k] .. first_term[k + 1]) (add them with add_position).
  std::vector<Vec> c, y;
  std::vector<char> is_free;
  std::vector<Term> terms;
  std::vector<int> first_term;
  // An open chain: the leg from position missing_leg to the next is not there (-1: a cycle).
  int missing_leg = -1;
  // A step goes at most this fraction of the way to the nearest boundary.
  double boundary_fraction = 0.7;

  // Results of the last derivative evaluation.
  std::vector<Vec> w;     // leg directions, |w| < 1
  std::vector<Vec> dual;  // dual estimate of the last Newton step (may need scaling into |w| <= 1)
  double length = 0.0;

  void resize(int m) {
    c.resize(m);
    y.resize(m);
    is_free.resize(m);
    terms.clear();
    first_term.assign(m + 1, 0);
    disk_radius_.assign(m, -1.0);
    missing_leg = -1;
    w.resize(m);
    dual.resize(m);
    leg_hess_.resize(m);
    grad_.resize(m);
    barrier_hess_.resize(m);
    own_.resize(m);
    chain_leg_.resize(m);
    leg_length_.resize(m);
    leg_vector_.resize(m);
    leg_smooth_.resize(m);
    rhs_.resize(m);
    chain_rhs_.resize(m);
    step_.resize(m);
    run_pos_.resize(m);
    curved_.assign(m, 0);
    move_.resize(m);
    norm_.resize(m);
    radial_step_.resize(m);
    unit_.resize(m);
    turn_.resize(m);
    moves_alpha_ = -1.0;
  }
  int size() const { return static_cast<int>(c.size()); }
  /// Sets position k (in increasing k after resize): anchor, free or not, its terms.
  template <class Terms>
  void set_position(int k, const Vec& anchor, bool free, const Terms& position_terms) {
    c[k] = anchor;
    is_free[k] = free;
    y[k].setZero();
    first_term[k] = static_cast<int>(terms.size());
    if (free) terms.insert(terms.end(), position_terms.begin(), position_terms.end());
    first_term[k + 1] = static_cast<int>(terms.size());
    const auto mine = terms_of(k);
    const bool disk = mine.size() == 1 && mine[0].kind == Constraint::kBall && mine[0].c.isZero();
    disk_radius_[k] = disk ? mine[0].r : -1.0;
  }
  std::span<const Term> terms_of(int k) const {
    return {terms.data() + first_term[k], terms.data() + first_term[k + 1]};
  }

  /// Evaluates leg directions and the length at the current y (mu > 0 smooths the directions).
  void evaluate_legs(double mu) {
    const int m = size();
    length = 0.0;
    for (int k = 0; k < m; ++k) {
      const int j = k + 1 == m ? 0 : k + 1;
      if (k == missing_leg) {
        w[k].setZero();
        leg_hess_[k].setZero();
        leg_length_[k] = 0.0;
        continue;
      }
      const Vec d = (c[j] - c[k]) + (y[j] - y[k]);
      const double dd = d.squaredNorm();
      const double s = std::sqrt(mu * mu + dd);
      const double t = mu + s;
      leg_vector_[k] = d;
      leg_smooth_[k] = s;
      const double inv_t = 1.0 / t;
      w[k] = inv_t * d;
      leg_hess_[k] = inv_t * Mat::Identity() - (inv_t * inv_t / s) * (d * d.transpose());
      leg_length_[k] = std::sqrt(dd);
      length += leg_length_[k];
    }
  }

  /// One Newton step at weight mu (after evaluate_legs(mu)): returns the scaled Newton decrement
  /// sqrt(lambda^2 / mu) and moves y by the damped, feasible step.
  double newton_step(double mu) {
    const int m = size();
    for (int k = 0; k < m; ++k) {
      if (!is_free[k]) continue;
      const int prev = k == 0 ? m - 1 : k - 1;
      const double r = disk_radius_[k];
      curved_[k] = 0;
      if (r >= 0.0) {  // a disk or ball around the anchor: the common case, inline
        const double yy = y[k].squaredNorm(), q = r * r - yy;
        const Vec legs = w[prev] - w[k];
        const double inv_q = 1.0 / q, pull = 2.0 * mu * inv_q;  // the barrier's 2 mu / q
        grad_[k] = legs + pull * y[k];
        if (q > kCurvedSlack * r * r) {
          barrier_hess_[k] =
              pull * Mat::Identity() + (2.0 * pull * inv_q) * (y[k] * y[k].transpose());
          continue;
        }
        // Near the boundary the step is curved (see fill_moves): along the boundary the barrier
        // does not change, so its Hessian there (2 mu / q, with the circle's curvature term)
        // cancels, and what bends the path is the legs' pull outward, -legs.u / |y| (clipped at
        // 0; the radial-tangential term g_t / |y|, zero on the central path, is left out).
        const double norm = std::sqrt(yy);
        const Vec u = y[k] / norm;
        const double radial = pull + 2.0 * pull * inv_q * yy;
        const double bend = std::max(0.0, -legs.dot(u) / norm);
        barrier_hess_[k] = bend * Mat::Identity() + (radial - bend) * (u * u.transpose());
        curved_[k] = 1;
        norm_[k] = norm;
        unit_[k] = u;
        continue;
      }
      grad_[k] = w[prev] - w[k];
      barrier_hess_[k].setZero();
      for (const Term& t : terms_of(k))
        shapes::add_barrier<D>(t, y[k], mu, grad_[k], barrier_hess_[k]);
    }
    solve_newton_system();
    for (int k = 0; k < m; ++k)
      if (is_free[k] && curved_[k]) {  // the step's radial part and tangential part per radius
        radial_step_[k] = step_[k].dot(unit_[k]);
        turn_[k] = (step_[k] - radial_step_[k] * unit_[k]) / norm_[k];
      }
    double dec2 = 0.0, alpha_max = 1e300;
    for (int k = 0; k < m; ++k) {
      if (!is_free[k]) continue;
      dec2 -= grad_[k].dot(step_[k]);
      alpha_max = std::min(alpha_max, boundary_step(k));
    }
    if (!std::isfinite(dec2) || !std::isfinite(alpha_max)) return dec2 * 0.0 + NAN;
    const double lambda = std::sqrt(std::max(dec2, 0.0) / mu);
    // Dual estimate from the Newton step: the leg gradients linearised at y + step. Near the
    // central path it closes the gap to O(mu) even where the current gradients do not (stiff,
    // zero-length legs).
    for (int k = 0; k < m; ++k) {
      const int j = k + 1 == m ? 0 : k + 1;
      Vec dd = Vec::Zero();
      if (is_free[j]) dd += step_[j];
      if (is_free[k]) dd -= step_[k];
      dual[k] = w[k] + leg_hess_[k] * dd;
    }
    // Backtracking (Armijo) line search on F, from the longest step that stays inside.
    double alpha = std::min(1.0, boundary_fraction * alpha_max);
    moves_alpha_ = -1.0;
    for (int trial = 0; trial < 40; ++trial, alpha *= 0.5)
      if (change_of_barrier(mu, alpha) <= -0.1 * alpha * dec2) break;
    if (moves_alpha_ != alpha) fill_moves(alpha);
    for (int k = 0; k < m; ++k)
      if (is_free[k]) y[k] += move_[k];
    return lambda;
  }

  /// Forgets the iterate that predict_secant() extrapolates from (at the start of a path).
  void forget_centre() { centred_mu_ = -1.0; }

  /// The secant predictor, before the weight is cut from mu to mu_next (< mu) at an iterate
  /// roughly centred for mu: moves y along the line through the iterate of the last cut, by
  /// (mu_next - mu) / (mu - mu_last) times y - y_last (where the central path is smooth in mu,
  /// nearly y(mu_next) - y(mu)); no linear solve. Remembers this iterate for the next cut.
  void predict_secant(double mu, double mu_next) {
    if (centred_mu_ > mu) {
      const double ratio = (mu_next - mu) / (mu - centred_mu_);
      for (int k = 0; k < size(); ++k) {
        if (!is_free[k]) continue;
        const Vec delta = ratio * (y[k] - centred_y_[k]);
        centred_y_[k] = y[k];
        move_inside(k, delta);
      }
    } else {
      centred_y_ = y;
    }
    centred_mu_ = mu;
  }

  /// The tangent predictor, at the same moment: moves y by (mu_next - mu) dy/dmu, the central
  /// path's tangent from H dy/dmu = -d grad / d mu (H the barrier function's Hessian at mu, with
  /// no curved steps), one more linear solve.
  void predict_tangent(double mu, double mu_next) {
    const int m = size();
    evaluate_legs(mu);
    for (int k = 0; k < m; ++k) {  // d w_k / d mu = -(1 + mu / s) d / t^2, t = mu + s
      if (k == missing_leg) {
        dual[k].setZero();  // dual[] is scratch here; the next Newton step sets it again
        continue;
      }
      const double s = leg_smooth_[k], t = mu + s;
      dual[k] = (-(1.0 + mu / s) / (t * t)) * leg_vector_[k];
    }
    for (int k = 0; k < m; ++k) {
      if (!is_free[k]) continue;
      const int prev = k == 0 ? m - 1 : k - 1;
      curved_[k] = 0;
      Vec dgrad = dual[prev] - dual[k];  // the barrier's part: its gradient at weight 1
      barrier_hess_[k].setZero();
      for (const Term& t : terms_of(k))
        shapes::add_barrier<D>(t, y[k], 1.0, dgrad, barrier_hess_[k]);
      barrier_hess_[k] *= mu;
      grad_[k] = (mu_next - mu) * dgrad;
    }
    solve_newton_system();
    for (int k = 0; k < m; ++k)
      if (is_free[k]) move_inside(k, step_[k]);
  }

  // A predictor moves each position at most this share of the way to its boundary. Measured
  // (optimizer_benchmark, 1000 random disks, cold solves, the tangent): 0.5 / 0.8 / 0.9 / 0.97:
  // 37 / 26 / 26 / 21 Newton steps on the good order.
  static constexpr double kPredictorCap = 0.97;

  // Positions whose slack q = r^2 - |y|^2 is below this share of r^2 take curved steps.
  static constexpr double kCurvedSlack = 0.02;

 private:
  // F(y + alpha * step) - F(y), summed term by term from differences so that it stays accurate
  // when F itself is large (call after newton_step computed step_; the legs' vectors and
  // sqrt(mu^2 + |d|^2) are those evaluate_legs(mu) kept).
  double change_of_barrier(double mu, double alpha) {
    const int m = size();
    fill_moves(alpha);
    double total = 0.0;
    for (int k = 0; k < m; ++k) {
      const int j = k + 1 == m ? 0 : k + 1;
      const bool fk = is_free[k], fj = is_free[j];
      if ((!fk && !fj) || k == missing_leg) continue;
      const Vec& d = leg_vector_[k];
      Vec dd = Vec::Zero();
      if (fj) dd += move_[j];
      if (fk) dd -= move_[k];
      const Vec d_new = d + dd;
      const double s_old = leg_smooth_[k];
      const double s_new = std::sqrt(mu * mu + d_new.squaredNorm());
      const double dt = dd.dot(d + d_new) / (s_old + s_new);
      total += dt - mu * log1p_ratio(dt, mu + s_old);
    }
    for (int k = 0; k < m; ++k) {
      if (!is_free[k]) continue;
      const Vec& dy = move_[k];
      if (const double r = disk_radius_[k]; r >= 0.0) {
        const double q = r * r - y[k].squaredNorm();
        double dq = -dy.dot(2.0 * y[k] + dy);
        if (curved_[k]) {  // the radius changes by alpha s_r exactly
          const double dr = alpha * radial_step_[k];
          dq = -dr * (2.0 * norm_[k] + dr);
        }
        if (q + dq <= 0.0) return 1e300;
        total -= mu * log1p_ratio(dq, q);
        continue;
      }
      for (const Term& t : terms_of(k)) {
        const double q = shapes::slack<D>(t, y[k]);
        const double dq = shapes::slack_change<D>(t, y[k], dy);
        if (q + dq <= 0.0) return 1e300;
        total -= mu * log1p_ratio(dq, q);
      }
    }
    return total;
  }

  // The moves of the free positions for the step alpha: y + alpha step, or for a curved position
  // (near its disk's boundary) the radius |y| + alpha s_r along the direction
  // (u + alpha s_t / |y|) / |...| (u = y / |y|, s_r and s_t the step's radial and tangential
  // parts): the point slides along the boundary instead of leaving it by the tangent, whose
  // curvature loss would hold Newton's steps to about sqrt(q).
  void fill_moves(double alpha) {
    for (int k = 0; k < size(); ++k) {
      if (!is_free[k]) continue;
      if (!curved_[k]) {
        move_[k] = alpha * step_[k];
        continue;
      }
      const Vec along = unit_[k] + alpha * turn_[k];
      move_[k] = ((norm_[k] + alpha * radial_step_[k]) / along.norm()) * along - y[k];
    }
    moves_alpha_ = alpha;
  }

  // y[k] += delta, or as far along delta as kPredictorCap of the way to the boundary (nothing
  // for a delta that is not finite: a singular tangent system leaves the point where it is).
  void move_inside(int k, const Vec& delta) {
    if (!delta.allFinite()) return;
    double alpha = 1e300;
    for (const Term& t : terms_of(k))
      alpha = std::min(alpha, shapes::longest_step<D>(t, y[k], delta));
    y[k] += std::min(1.0, kPredictorCap * alpha) * delta;
  }

  // Largest alpha keeping y + alpha * step (curved: the radius |y| + alpha s_r) inside every term.
  double boundary_step(int k) const {
    if (curved_[k]) {
      const double r = disk_radius_[k], s_r = radial_step_[k];
      return s_r > 0.0 ? (r * r - y[k].squaredNorm()) / ((r + norm_[k]) * s_r) : 1e300;
    }
    if (disk_radius_[k] >= 0.0)
      return shapes::longest_step<D>(terms[first_term[k]], y[k], step_[k]);
    double alpha = 1e300;
    for (const Term& t : terms_of(k))
      alpha = std::min(alpha, shapes::longest_step<D>(t, y[k], step_[k]));
    return alpha;
  }

  // Solves H step = -grad over the free positions: each run of free positions between fixed
  // ones is a chain. With no fixed position the cycle is cut at a border position b: the chain
  // of the others is solved for the right-hand side and for the couplings to b, then b from its
  // Schur complement. b is taken where both legs are longest (their Hessians are smallest).
  void solve_newton_system() {
    const int m = size();
    int first_fixed = -1;
    for (int k = 0; k < m; ++k)
      if (!is_free[k]) {
        first_fixed = k;
        break;
      }
    if (first_fixed >= 0) {
      int K = 0;
      for (int s = 1; s <= m; ++s) {
        const int k = (first_fixed + s) % m;
        if (is_free[k]) run_pos_[K++] = k;
        if ((!is_free[k] || s == m) && K > 0) {
          solve_run(K, false);
          K = 0;
        }
      }
      return;
    }
    if (m == 1) {
      step_[0] = barrier_hess_[0].inverse() * (-grad_[0]);
      return;
    }
    if (missing_leg >= 0) {  // a chain of free positions
      for (int s = 0; s < m; ++s) run_pos_[s] = (missing_leg + 1 + s) % m;
      solve_run(m, false);
      return;
    }
    int border = 0;
    double best = -1.0;
    for (int k = 0; k < m; ++k) {
      const double shortest = std::min(leg_length_[k], leg_length_[k == 0 ? m - 1 : k - 1]);
      if (shortest > best) best = shortest, border = k;
    }
    for (int s = 1; s < m; ++s) run_pos_[s - 1] = (border + s) % m;
    solve_run(m - 1, true);
  }

  // Solves the chain run_pos_[0..K-1]. For a cut cycle the border block is run_pos_[K], coupled
  // to both ends of the chain.
  void solve_run(int K, bool cyclic) {
    const int m = size();
    for (int i = 0; i < K; ++i) {
      const int k = run_pos_[i];
      const int prev = k == 0 ? m - 1 : k - 1;
      own_[i] = barrier_hess_[k];
      if (i == 0) own_[i] += leg_hess_[prev];   // leg to a fixed or the border position
      if (i == K - 1) own_[i] += leg_hess_[k];  // leg to a fixed or the border position
      if (i + 1 < K) chain_leg_[i] = leg_hess_[k];
    }
    if (!cyclic) {  // one right-hand side
      for (int i = 0; i < K; ++i) chain_rhs_[i] = -grad_[run_pos_[i]];
      chain_.solve(own_.data(), chain_leg_.data(), chain_rhs_.data(), K);
      for (int i = 0; i < K; ++i) step_[run_pos_[i]] = chain_rhs_[i];
      return;
    }
    for (int i = 0; i < K; ++i) {
      rhs_[i].setZero();
      rhs_[i].col(0) = -grad_[run_pos_[i]];
    }
    const int b = run_pos_[K - 1] + 1 == m ? 0 : run_pos_[K - 1] + 1;  // the border
    const int before_b = b == 0 ? m - 1 : b - 1;
    // Coupling of the chain's ends to the border: -L for the leg between them (both, K == 1).
    rhs_[0].template rightCols<D>() += leg_hess_[b];
    rhs_[K - 1].template rightCols<D>() += leg_hess_[before_b];
    chain_.solve(own_.data(), chain_leg_.data(), rhs_.data(), K);
    // Border row: (barrier + L_b + L_before) x_b - L_b x_first - L_before x_last = -g_b.
    Mat schur = barrier_hess_[b] + leg_hess_[b] + leg_hess_[before_b];
    Vec rhs_b = -grad_[b];
    schur -= leg_hess_[b] * rhs_[0].template rightCols<D>() +
             leg_hess_[before_b] * rhs_[K - 1].template rightCols<D>();
    rhs_b += leg_hess_[b] * rhs_[0].col(0) + leg_hess_[before_b] * rhs_[K - 1].col(0);
    const Vec xb = schur.inverse() * rhs_b;
    step_[b] = xb;
    for (int i = 0; i < K; ++i)
      step_[run_pos_[i]] = rhs_[i].col(0) + rhs_[i].template rightCols<D>() * xb;
  }

  std::vector<Mat> leg_hess_, barrier_hess_, own_, chain_leg_;
  std::vector<double> leg_length_;
  // Of the last evaluate_legs(mu): each leg's vector d and sqrt(mu^2 + |d|^2).
  std::vector<Vec> leg_vector_;
  std::vector<double> leg_smooth_;
  std::vector<double> disk_radius_;  // >= 0: the position's one term is a disk around its anchor
  std::vector<char> curved_;         // the last Newton step is curved at this position
  std::vector<Vec> move_;            // the moves of fill_moves(moves_alpha_)
  // Of a curved position: |y|, y / |y|, the step's radial part and tangential part / |y|.
  std::vector<double> norm_, radial_step_;
  std::vector<Vec> unit_, turn_;
  double moves_alpha_ = -1.0;
  // The iterate of predict_secant()'s last call, and its weight (-1: none).
  std::vector<Vec> centred_y_;
  double centred_mu_ = -1.0;
  std::vector<Eigen::Matrix<double, D, D + 1>> rhs_;
  std::vector<Vec> chain_rhs_;
  ChainSolver<D> chain_;

  std::vector<Vec> grad_, step_;
  std::vector<int> run_pos_;
};

}  // namespace tspcn::tour
