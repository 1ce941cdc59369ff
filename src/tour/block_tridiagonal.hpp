// Solver for the Newton systems of the fixed-order optimizer: symmetric positive definite
// block-tridiagonal systems whose off-diagonal blocks are -L_k for the legs' Hessians L_k.
//
// The plain block Thomas recursion computes P_{k+1} = A_{k+1} - L_k P_k^{-1} L_k, which cancels
// catastrophically when a leg is (nearly) of zero length and L_k ~ I/mu is huge. With
// S_k = P_k - L_k (the pivot without the leg to the next block) the same recursion reads
//   P_{k+1} = own_{k+1} + L_{k+1} + L_k (S_k + L_k)^{-1} S_k,
// a parallel sum of two positive definite matrices, which involves no cancellation.
//
// The recursion is serial (each pivot needs the last one's inverse), so it runs from both ends at
// once and meets in the middle (a twisted factorisation): the two halves are independent, and the
// processor overlaps them. The middle block's pivot takes the parallel sums from both sides.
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
    if (K <= 0) return;
    pivot_inv_.resize(K);
    const int twist = K / 2;  // blocks 0 .. twist-1 from the top, K-1 .. twist+1 from the bottom
    // One elimination step: block k's pivot (`pivot`, its parallel sums so far, plus the leg L to
    // block `next`) inverted, its right-hand side solved and passed on to `next`; returns the
    // parallel sum that `next` receives.
    auto eliminate = [&](int k, int next, const Mat& L, const Mat& pivot) -> Mat {
      pivot_inv_[k] = Mat(pivot + L).inverse();
      rhs[k] = pivot_inv_[k] * rhs[k];
      rhs[next] += L * rhs[k];
      const Mat parallel = L * (pivot_inv_[k] * pivot);
      return 0.5 * (parallel + parallel.transpose());
    };
    Mat S = own[0], T = own[K - 1];  // the pivots so far from the top and from the bottom
    Mat from_top = Mat::Zero(), from_bottom = Mat::Zero();
    const int top_steps = twist, bottom_steps = K - 1 - twist;
    for (int i = 0; i < top_steps || i < bottom_steps; ++i) {
      if (i < top_steps) {
        const Mat sum = eliminate(i, i + 1, leg[i], S);
        if (i + 1 == twist)
          from_top = sum;
        else
          S = own[i + 1] + sum;
      }
      if (i < bottom_steps) {
        const int k = K - 1 - i;
        const Mat sum = eliminate(k, k - 1, leg[k - 1], T);
        if (k - 1 == twist)
          from_bottom = sum;
        else
          T = own[k - 1] + sum;
      }
    }
    pivot_inv_[twist] = Mat(own[twist] + from_top + from_bottom).inverse();
    rhs[twist] = pivot_inv_[twist] * rhs[twist];
    for (int i = 1; i <= top_steps || i <= bottom_steps; ++i) {
      if (i <= top_steps) {
        const int k = twist - i;
        rhs[k] += pivot_inv_[k] * (leg[k] * rhs[k + 1]);
      }
      if (i <= bottom_steps) {
        const int k = twist + i;
        rhs[k] += pivot_inv_[k] * (leg[k - 1] * rhs[k - 1]);
      }
    }
  }

 private:
  std::vector<Mat> pivot_inv_;
};

}  // namespace tspcn::tour
