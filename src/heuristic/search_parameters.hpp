// The iterated local search's parameters, with what was measured to choose them.
#pragma once

#include <cstddef>

namespace tspcn::heuristic::params {

inline constexpr int kNeighbors = 10;
inline constexpr int kMaxSegment = 120;  // longest segment a perturbation moves
inline constexpr int kWindowMargin =
    3;  // positions re-optimised beyond those a move touched, at least
inline constexpr int kWindowCorners = 2;  // ... and up to this many tour corners beyond them
inline constexpr int kDescentRounds =
    30;  // local search + full re-optimisation rounds at the start
inline constexpr int kCompressRounds = 5;  // compress-and-reinsert rounds after the descent
// Iterations between compress-and-reinsert rounds (the skeleton search), and the iterations of
// each skeleton search. On the 8 hardest Mennell instances at 10 s, 3 seeds, mean gap: period 100,
// 50, 25 gave 1.99, 1.62, 1.47 % (Hilbert start); with cheapest insertion 25 -> 10 gave 1.80 ->
// 1.18 % (bubbles6 3.2 -> 0.0 %), and 5 no better (20 skeleton iterations). Longer skeleton
// searches, less often: on the 20 Mennell instances worst at 1 s, 6 seeds, side by side with
// (20, 10), mean gap 0.91-0.95 %: (30, 10) -0.12, (40, 10) -0.14, (80, 10) -0.06, (40, 20) -0.14
// and on seeds 7-12 -0.02, (60, 20) -0.15, (60, 30) -0.17 and on seeds 7-12 -0.13, (60, 40) -0.10,
// (80, 40) -0.11, (100, 50) -0.03 points (bench/results/screens-1s-skeleton-0ec1751.md). With
// (60, 30), side by side: all 62 at 1 s, seeds 1-3, 0.327 -> 0.282 % (seeds 4-6 0.313 -> 0.298 %);
// at 10 s 0.0507 -> 0.0495 %; the 12 hardest at n/10 s 0.075 -> 0.047 %; usa13509 at 60 s
// 10.449e6 -> 10.411e6.
inline constexpr int kCompressPeriod = 30;
inline constexpr int kSkeletonRounds =
    3;  // local search + re-optimisation rounds of compress_cheaply
inline constexpr int kSkeletonIterations = 60;  // iterations of a skeleton search (compress rounds)
// Largest targets x skeleton size for which the skeleton search runs (one covering check costs
// that; measured on usa13509, 13509 x 3369: 0.3-1.3 s per skeleton iteration, and at 60 s a tour
// 2 % shorter than with the cheap round, 10.68e6 against 10.90e6).
inline constexpr double kMaxSkeletonWork = 1e8;
inline constexpr double kRuinShare = 0.5;  // share of perturbations that ruin and recreate a region
inline constexpr int kRuinSize = 30;       // most targets a ruin removes
// A tour longer than the current one by less than this fraction (shrinking to 0 over the budget)
// is accepted one time in eight: diversification. Without it the search stalls (pcb442_or2:
// 325.685 from 47 s to 180 s, 1.8 % above bks). On the 10 Mennell instances worst at n/10 s,
// 2 seeds, mean gap: 0.001 -> 0.941 %, 0.01 -> 0.718 %, 0.03 -> 0.562 %, 0.06 -> 0.530 %; all 62
// at 10 s, seed 1: 0.251 % (0.001), 0.210 % (0.03), 0.203 % (0.06).
inline constexpr double kAcceptWorse = 0.06;
// ... but where nearly every target is in the skeleton (a corner, or missed by the legs between
// corners), as on the near-point 3D instances, the tour is rigid: 9 in 10 worse tours after a
// move are within 0.3 % of the current one, and one 1-2 % longer, accepted, keeps the search away
// from its best (3D d493_or2, second half of 1000 iterations: the current tour a median 0.16 %
// above the best with 0.06, 0.02 % with 0.01). The 3D d493_or2, rd400_or2 and rd400rdmRad
// (skeletons 87-97 % of the targets) at n/10 s, 3 seeds, mean gap: 0.19 / 0.26 / 0.44 % with
// 0.06, -0.02 / -0.09 / 0.31 % with 0.01, 0.24 / 0.31 / 0.53 % with 0.003. On Mennell 2D only
// concentricCircles1-3 have skeletons above 80 % (the others at most 78 %, rd400rdmRad).
inline constexpr double kAcceptWorseRigid = 0.01;
inline constexpr double kRigidShareFrom = 0.8;  // skeleton share where the threshold starts to fall
inline constexpr double kRigidShareTo = 0.9;    // ... and where it is kAcceptWorseRigid
inline constexpr long kEpochIterations = 200;   // iterations of each island between exchanges
// The population (SolveOptions::population, one thread): its searches take turns of this many
// iterations; after each round the worst is replaced by a crossover child. The 12 hardest Mennell
// instances at 10 s, seeds 1-3, one process per core (mean gap; single search 0.437 %): 3
// searches, turns of 50: 0.244 %; turns of 25: 0.427 %, 100: 0.515 %; 4 searches, turns of 50:
// 0.710 %; 2 searches: 0.467 % (children joined as in DPX, avoiding the parents' edges, which
// measured 0.386 % with 3 searches and turns of 50).
inline constexpr long kGenerationIterations = 50;
// The share of the budget the population runs; then the search holding the shortest tour goes on
// alone. The 12 hardest at 10 s, seeds 4-6 (single search 0.393 %): to the end 0.384 % (bubbles8
// 0.39 -> 0.82 %, bubbles9 0.83 -> 1.41 %: these want one long search), half 0.301 %, 0.3 0.356 %.
// All 62 at 10 s, seeds 1-3, side by side with one search (bench/results/
// mennell-10s-3seeds-population-*.tsv): mean gap 0.1117 -> 0.0936 %, 30 runs shorter, 22 longer
// (pcb442_or10 0.81 -> 0.04 %, rd400_or10 0.68 -> 0 %, d493_or2 0.67 -> 0.25 %; bubbles9
// 0.77 -> 1.22 %, pcb442_or2 0.16 -> 0.72 %, dsj1000_or2 -0.02 -> 0.41 %).
inline constexpr double kPopulationShare = 0.5;
// The population's other searches start only once the first has gone this many iterations
// without a shorter tour (a search still improving keeps the budget). All 62 at 10 s, seeds 1-3,
// side by side with the population from the start (bench/results/mennell-10s-3seeds-lazy.tsv,
// ...-lazy-off-d50c9a4.tsv):
// mean gap 0.0992 -> 0.0933 %, instances whose mean is above 1 % 2 -> 0 (bubbles9 1.23 -> 0.93,
// pcb442_or2 1.19 -> 0.25 %), 23 runs shorter, 25 longer (pcb442_or10 seed 1 stuck again at
// +1.16 %, team4_400 -0.07 -> 0.31 %). The 12 hardest: 0.395 -> 0.312 %.
inline constexpr long kStallIterations = 250;
inline constexpr int kDefaultPopulation = 3;  // SolveOptions::population 0 (automatic)
// Targets above which the heuristic is one search even when a population is asked for (the
// crossover's joins scan all paths when no neighbour's is free).
inline constexpr std::size_t kPopulationLimit = 5000;
inline constexpr std::size_t kHugeInstance = 200000;  // targets; see Search::start
// Targets up to which cheapest insertion gives the first order (else the Hilbert curve). On
// usa13509 at 60 s it gave 11.07e6 against 10.82e6 from the curve; measured better up to 1000.
inline constexpr std::size_t kInsertionLimit = 10000;
inline constexpr double kCompressSolves =
    5;  // full solves a first compress round is reckoned to cost
// With a time limit, first tours are built while they stay within this share of it (see start()).
inline constexpr double kStartShare = 0.2;

}  // namespace tspcn::heuristic::params
