#pragma once
// The nucleation observables of one criterion run: per frame the cluster-size distribution,
// N(>= n_threshold) and the largest cluster; the threshold-method nucleation rate with its fit
// window; the critical size from growth probabilities; rate and critical size by the
// mean-first-passage-time method. Immutable value; thread-safe to share.

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace coalesce::model {

struct FrameObservables {
    std::int64_t timestep = 0;
    double time = 0.0; // timestep × dt, in the run's time unit
    // (size, number of clusters of that size), ascending by size; vapour is not a cluster.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> sizeDistribution;
    std::uint32_t clustersAtThreshold = 0; // clusters with size >= n_threshold
    std::uint32_t largestCluster = 0;      // 0 when the frame has no cluster
};

// Yasuoka–Matsumoto: J = dN(>= n_threshold)/dt / V over the linear growth regime.
struct NucleationRate {
    bool found = false; // false when no window satisfies the rule; the other numbers are 0
    std::size_t firstFrame = 0;
    std::size_t lastFrame = 0;
    double slope = 0.0;     // clusters per time unit
    double volume = 0.0;    // mean box volume over the window, length units cubed
    double rate = 0.0;      // slope / volume
    double rSquared = 0.0;  // of the least-squares line over the window
    std::string unit;       // the unit of `rate`, e.g. "clusters / (length^3 · timestep)"
    std::string windowRule; // how the window was chosen, for people
};

// Tracked clusters of one size at frame t whose track continues at t+1.
struct GrowthCount {
    std::uint32_t size = 0;
    std::uint32_t grew = 0;
    std::uint32_t unchanged = 0;
    std::uint32_t shrank = 0;

    std::uint32_t total() const { return grew + unchanged + shrank; }
    double growthProbability() const { return total() == 0 ? 0.0 : double(grew) / total(); }
};

// Wedekind, Strey & Reguera (J. Chem. Phys. 2007), the mean-first-passage-time method:
// τ(n) is the first time the largest cluster reaches size n; fitting
// τ(n) = (τ_J / 2) [1 + erf(c (n − n*))] over the fit window gives the rate J = 1 / (τ_J V)
// and the critical size n* at the inflection. One trajectory gives one passage time per size
// (the "mean" over one realisation).
struct FirstPassageTime {
    std::uint32_t size = 0; // n
    double time = 0.0;      // τ(n) in the run's time unit, from the first frame's time
    bool operator==(const FirstPassageTime&) const = default;
};

struct MfptRate {
    bool found = false; // false when the fit fails or the window is too short; numbers then 0
    std::vector<FirstPassageTime> passageTimes; // every size the largest cluster reached, ascending
    std::uint32_t firstSize = 0;                // the fit window, sizes [firstSize, lastSize]
    std::uint32_t lastSize = 0;
    double tauJ = 0.0;         // τ_J, in the run's time unit
    double c = 0.0;            // the erf's steepness, 1 / size
    double criticalSize = 0.0; // n*
    double volume = 0.0;       // mean box volume over the frames up to τ(lastSize), length³
    double rate = 0.0;         // J = 1 / (τ_J V)
    double rSquared = 0.0;     // of the fit over the window
    std::string unit;          // of `rate`, as NucleationRate::unit
    std::string windowRule;    // how the window was chosen, for people
};

struct CriticalSize {
    bool found = false; // false when the growth probability never crosses 0.5
    double size = 0.0;  // n*, linearly interpolated between the two sizes around the crossing
    std::vector<GrowthCount> perSize; // every observed size, ascending, including thin ones
};

class Observables {
public:
    Observables() = default;
    Observables(std::size_t threshold, std::vector<FrameObservables> frames, NucleationRate rate,
                CriticalSize criticalSize, MfptRate mfpt = {});

    std::size_t threshold() const { return threshold_; }
    const std::vector<FrameObservables>& frames() const { return frames_; }
    const NucleationRate& nucleationRate() const { return rate_; }
    const CriticalSize& criticalSize() const { return criticalSize_; }
    // The rate and critical size by the mean-first-passage-time method.
    const MfptRate& mfpt() const { return mfpt_; }

private:
    std::size_t threshold_ = 0;
    std::vector<FrameObservables> frames_;
    NucleationRate rate_;
    CriticalSize criticalSize_;
    MfptRate mfpt_;
};

} // namespace coalesce::model
