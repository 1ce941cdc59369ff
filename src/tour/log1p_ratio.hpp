// log(1 + a/b) for the barrier method's line search, which evaluates it for every leg and every
// position at every trial step (about a tenth of the heuristic's time in libm's log1p, measured
// with perf on bubbles9 at 1 s).
#pragma once

#include <cmath>

namespace tspcn::tour {

/// log(1 + a / b) for b > 0 and a > -b: 2 atanh(z) with z = a / (2b + a), by its series where
/// |z| < 0.005 (the terms left out are below 1e-24 relative; one division instead of a division
/// and a log1p), else std::log1p(a / b). (A wider range, |z| < 0.1 with terms to z^17, measured
/// no faster.)
inline double log1p_ratio(double a, double b) {
  const double z = a / (2.0 * b + a);
  if (std::abs(z) < 0.005) {
    const double s = z * z;
    return 2.0 * z * (1.0 + s * (1.0 / 3 + s * (1.0 / 5 + s * (1.0 / 7 + s / 9))));
  }
  return std::log1p(a / b);
}

}  // namespace tspcn::tour
