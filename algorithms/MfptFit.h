#pragma once
// The nucleation rate and critical size by the mean-first-passage-time method (Wedekind, Strey &
// Reguera, J. Chem. Phys. 126, 134103 (2007); ARCHITECTURE.md §6) from one run's largest cluster
// per frame. Pure functions on values; thread-safe. Times are the frames' times (the run's time
// unit), sizes molecules, volumes length³.
//
// τ(n) is the time of the first frame whose largest cluster has n or more molecules, less the
// first frame's time, for every n from 1 to the largest size reached (so τ is non-decreasing).
// Fit window rule (deterministic), sizes [n_lo, n_hi]:
// - n_lo = max(1, the first frame's largest cluster): the last size whose τ is 0, which anchors
//   the erf's lower asymptote; smaller sizes would only repeat that 0.
// - n_hi = min(n_max, ⌈f · n*⌉) with f = `windowFactor`, iterated: n* starts at the steepest
//   rise of τ(n) (the largest step τ(n+1) − τ(n) over sizes ≥ n_lo, first on ties: the size the
//   largest cluster waited longest to pass, i.e. the barrier), and each fit's n* sets the next
//   n_hi until n_hi repeats one already fitted (at most kMaxWindowIterations fits; the last is
//   kept). The window thus covers the rise and the plateau onset but not the growth regime far
//   beyond, where τ(n) climbs again as the nucleus grows.
// The fit of τ(n) = (τ_J / 2) [1 + erf(c (n − n*))] is Eigen's Levenberg–Marquardt on τ scaled
// by its window maximum, started at τ_J = τ(n_hi) (the plateau: τ → τ_J as n grows), n* as above
// and c = 1.81 / (n₉₀ − n₁₀), from the sizes where τ first reaches 10 % and 90 % of that plateau
// (the erf rises from 10 % to 90 % over 1.81 / c). J = 1 / (τ_J V), V the mean box volume over
// the frames up to τ(n_hi). No rate (found = false, all numbers 0, τ(n) still reported) when the
// window holds fewer than `minSizes` sizes, τ does not rise in it, the fit does not converge, or
// it gives c <= 0, τ_J <= 0 or n* outside the window.

#include "model/data/Observables.h"

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace coalesce::algorithms {

inline constexpr std::size_t kMaxWindowIterations = 32;

struct MfptFitSettings {
    double windowFactor = 2.0; // n_hi = ⌈windowFactor · n*⌉, > 1
    std::size_t minSizes = 5;  // fewer sizes in the window give no rate; at least 4
    std::string unit;          // of the rate, copied into MfptRate::unit
};

// τ(n) for n = 1 .. the largest cluster of any frame; empty when no frame has a cluster.
std::vector<model::FirstPassageTime>
firstPassageTimes(std::span<const model::FrameObservables> frames);

// `volumes[i]` is frame i's box volume (as many as frames, each > 0).
model::MfptRate fitMfpt(std::span<const model::FrameObservables> frames,
                        std::span<const double> volumes, const MfptFitSettings& settings);

} // namespace coalesce::algorithms
