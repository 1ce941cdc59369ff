// The Newton systems' solver against a dense solve: chains of every length from 1 (so that the
// twist falls on every kind of block), several right-hand sides, and nearly zero-length legs.
#include "tour/block_tridiagonal.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace tspcn::tour {
namespace {

template <int D>
using Mat = Eigen::Matrix<double, D, D>;

// A random symmetric positive semidefinite block: a leg's Hessian I/t - d d^T/(t^2 s) for a
// random leg d, smoothed by mu (t = mu + s, s = sqrt(mu^2 + |d|^2)).
template <int D>
Mat<D> leg_hessian(std::mt19937_64& rng, double length, double mu) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Matrix<double, D, 1> d;
  for (int i = 0; i < D; ++i) d[i] = normal(rng);
  d *= length / d.norm();
  const double s = std::sqrt(mu * mu + d.squaredNorm()), t = mu + s;
  return Mat<D>::Identity() / t - (d * d.transpose()) / (t * t * s);
}

template <int D>
Mat<D> barrier_block(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.1, 2.0);
  Eigen::Matrix<double, D, D> a = Eigen::Matrix<double, D, D>::Random();
  return a * a.transpose() + u(rng) * Mat<D>::Identity();
}

// Solves the chain with ChainSolver and densely; returns the largest relative difference.
template <int D, int C>
double chain_error(int K, std::mt19937_64& rng, bool tiny_legs) {
  std::vector<Mat<D>> own(K), leg(std::max(K - 1, 1));
  std::vector<Eigen::Matrix<double, D, C>> rhs(K);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < K; ++k) own[k] = barrier_block<D>(rng);
  for (int k = 0; k + 1 < K; ++k)
    leg[k] = leg_hessian<D>(rng, tiny_legs && k % 2 == 0 ? 1e-9 : 0.5 + u(rng), 1e-6);
  for (int k = 0; k < K; ++k) rhs[k] = Eigen::Matrix<double, D, C>::Random();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(D * K, D * K), B(D * K, C);
  for (int k = 0; k < K; ++k) {
    A.block<D, D>(D * k, D * k) += own[k];
    B.block<D, C>(D * k, 0) = rhs[k];
  }
  for (int k = 0; k + 1 < K; ++k) {
    A.block<D, D>(D * k, D * k) += leg[k];
    A.block<D, D>(D * (k + 1), D * (k + 1)) += leg[k];
    A.block<D, D>(D * k, D * (k + 1)) -= leg[k];
    A.block<D, D>(D * (k + 1), D * k) -= leg[k];
  }
  const Eigen::MatrixXd X = A.ldlt().solve(B);
  ChainSolver<D> solver;
  solver.solve(own.data(), leg.data(), rhs.data(), K);
  double worst = 0.0;
  for (int k = 0; k < K; ++k)
    worst = std::max(worst, (rhs[k] - X.block<D, C>(D * k, 0)).norm() / std::max(X.norm(), 1e-300));
  return worst;
}

TEST(ChainSolver, MatchesDenseSolveForEveryLength) {
  std::mt19937_64 rng(7);
  for (int K = 1; K <= 40; ++K) {
    EXPECT_LT((chain_error<2, 1>(K, rng, false)), 1e-10) << "K = " << K;
    EXPECT_LT((chain_error<2, 3>(K, rng, false)), 1e-10) << "K = " << K;
    EXPECT_LT((chain_error<3, 1>(K, rng, false)), 1e-10) << "K = " << K;
    EXPECT_LT((chain_error<3, 4>(K, rng, false)), 1e-10) << "K = " << K;
  }
}

TEST(ChainSolver, StaysAccurateWithNearlyZeroLengthLegs) {
  // Every other leg 1e-9 long: its Hessian ~ I/mu = 1e6 I, the case the parallel sums are for.
  std::mt19937_64 rng(11);
  for (int K : {2, 3, 4, 5, 8, 17, 64, 301})
    EXPECT_LT((chain_error<2, 1>(K, rng, true)), 1e-7) << "K = " << K;
}

}  // namespace
}  // namespace tspcn::tour
