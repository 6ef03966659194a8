#pragma once
// Every artefact indicator of one cluster run (ARCHITECTURE.md §7), with its parameters declared
// once for the CLI and the GUI: flicker (FlickerDetector), recondensation
// (RecondensationDetector) and box spanning (the clusters' ClusterRecord::spanningAxes, found
// while the analysis had the positions). Immutable after construction; detect() is pure and
// may run on any thread, linear in the run's events, flow groups and cluster records.

#include "model/Parameters.h"
#include "model/data/Artefacts.h"
#include "model/data/ClusterRun.h"
#include "model/data/ProgressToken.h"

#include <cstddef>
#include <vector>

namespace coalesce::algorithms {

class ArtefactDetector {
public:
    // flicker_frames, recondensation_fraction, recondensation_window.
    static const std::vector<model::ParameterDescriptor>& parameters();

    // `values` as parsed against parameters().
    explicit ArtefactDetector(const model::ParameterValues& values);
    // The defaults.
    ArtefactDetector();

    // Throws model::Cancelled when `progress` is cancelled.
    model::Artefacts detect(const model::ClusterRun& run, model::ProgressToken& progress) const;

private:
    std::size_t flickerFrames_;
    double recondensationFraction_;
    std::size_t recondensationWindow_;
};

} // namespace coalesce::algorithms
