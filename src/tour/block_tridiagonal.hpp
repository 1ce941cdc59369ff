// Solver for the Newton systems of the fixed-order optimizer: symmetric positive definite
// block-tridiagonal systems whose off-diagonal blocks are -L_k for the legs' Hessians L_k.
//
// The plain block Thomas recursion computes P_{k+1} = A_{k+1} - L_k P_k^{-1} L_k, which cancels
// catastrophically when a leg is (nearly) of zero length and L_k ~ I/mu is huge. With
// S_k = P_k - L_k (the pivot without the leg to the next block) the same recursion reads
//   P_{k+1} = own_{k+1} + L_{k+1} + L_k (S_k + L_k)^{-1} S_k,
// a parallel sum of two positive definite matrices, which involves no cancellation.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace tspcn::tour {

template <int D>
class ChainSolver {
 public:
  using Mat = Eigen::Matrix<double, D, D>;

  /// own[k]: the diagonal block k without the legs to blocks k-1 and k+1 of the chain;
  /// leg[k] (k < K-1): the Hessian of the leg between blocks k and k+1. Solves in place for the
  /// right-hand sides rhs[k] (D x C each).
  template <class Rhs>
  void solve(const Mat* own, const Mat* leg, Rhs* rhs, int K) {
    pivot_inv_.resize(K);
    Mat S = own[0];
    for (int k = 0; k < K; ++k) {
      const bool has_next = k + 1 < K;
      const Mat P = has_next ? Mat(S + leg[k]) : S;
      pivot_inv_[k] = P.inverse();
      rhs[k] = pivot_inv_[k] * rhs[k];
      if (has_next) {
        const Mat parallel = leg[k] * (pivot_inv_[k] * S);
        S = own[k + 1] + 0.5 * (parallel + parallel.transpose());
        rhs[k + 1] += leg[k] * rhs[k];
      }
    }
    for (int k = K - 2; k >= 0; --k) rhs[k] += pivot_inv_[k] * (leg[k] * rhs[k + 1]);
  }

 private:
  std::vector<Mat> pivot_inv_;
};

}  // namespace tspcn::tour
