// When a tour counts as touching a target it has no point in (internal): within a fraction of
// the instance's diameter. The two searches that ask differ on purpose, and both are here.
#pragma once

namespace tspcn::geometry {

/// The skeleton search: a target this close to a leg of the corners' tour is covered; the full
/// tour then gives it a point on its nearest leg.
inline constexpr double kSkeletonTouch = 1e-9;
/// The exact method's completions: tighter, since the final tour moves the point onto the
/// target and lengthens the tour by up to twice this (against its 1e-6 optimality gap).
inline constexpr double kExactTouch = 1e-10;

}  // namespace tspcn::geometry
