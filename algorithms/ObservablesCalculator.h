#pragma once
// Computes a run's nucleation observables (model::Observables): fed each frame's labels in
// order it keeps only that frame's size histogram, so it streams; the growth statistics come
// from the run's ClusterTracks at the end. Not thread-safe (one calculator per run).
//
// Nucleation-rate window rule (deterministic): the window starts at the first rise, the last
// frame before N(>= n_threshold) first increases; it ends at the latest frame e such that the
// least-squares line through frames [start, e] has a positive slope and R² >= fit_r2 and the
// window holds at least fit_min_frames frames. No such e: no rate (found = false).
// Critical size rule: sizes with fewer than growth_min_samples observations are reported but
// skipped; n* lies between the first pair of consecutive kept sizes a < b with
// P(grow | a) < 0.5 <= P(grow | b), interpolated linearly (n* = b when P(b) is exactly 0.5).
// Rate and critical size by the mean-first-passage-time method: algorithms/MfptFit.h, with its
// window rule (mfpt_window, mfpt_min_sizes).

#include "model/Parameters.h"
#include "model/data/ClusterLabels.h"
#include "model/data/ClusterTracks.h"
#include "model/data/Observables.h"

#include <cstdint>
#include <string>
#include <vector>

namespace coalesce::algorithms {

class ObservablesCalculator {
public:
    static const std::vector<model::ParameterDescriptor>& parameters();

    // `values` parsed against parameters(); `source` names the run's trajectory in errors.
    ObservablesCalculator(const model::ParameterValues& values, std::string source);

    // The next frame. Throws model::Error (the calculator is then unchanged) when the timestep
    // does not increase or the box volume is not positive.
    void addFrame(std::int64_t timestep, double boxVolume, const model::ClusterLabels& labels);

    std::size_t frameCount() const { return frames_.size(); }

    // `tracks` of the same frames (ClusterTracker::finish). Throws model::Error when its frame
    // count differs. The calculator is left empty, ready for a new run.
    model::Observables finish(const model::ClusterTracks& tracks);

private:
    model::NucleationRate fitRate() const;
    model::CriticalSize criticalSize(const model::ClusterTracks& tracks) const;

    std::string source_;
    std::uint32_t threshold_ = 0;
    double dt_ = 1.0;
    double minRSquared_ = 0.0;
    std::size_t minFitFrames_ = 0;
    std::uint32_t minGrowthSamples_ = 0;
    double mfptWindowFactor_ = 2.0;
    std::size_t mfptMinSizes_ = 0;
    std::vector<model::FrameObservables> frames_;
    std::vector<double> volumes_;
};

} // namespace coalesce::algorithms
