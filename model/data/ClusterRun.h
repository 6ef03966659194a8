#pragma once
// The complete result of one criterion run over a trajectory (ARCHITECTURE.md §2, §5, §6): what was
// run (criterion kind, canonical parameters, name), per frame the labels and cluster
// geometry, the tracks with their events, the flow groups with their mean positions and the
// nucleation observables.
// Built once by algorithms::ClusterAnalysis; immutable afterwards and shared as
// std::shared_ptr<const ClusterRun>: re-running with other parameters makes a new run.

#include "model/data/ClusterLabelSeries.h"
#include "model/data/ClusterProperties.h"
#include "model/data/ClusterTracks.h"
#include "model/data/FlowGroupPositions.h"
#include "model/data/FlowGroups.h"
#include "model/data/Observables.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace coalesce::model {

struct ClusterRunInfo {
    std::string name;                 // unique among a trajectory's runs; the CLI's output folder
    std::string kind;                 // the criterion's kind, e.g. "geometric"
    std::string parameters;           // every criterion parameter, canonical "key=value,..." text
    std::string title;                // for people, e.g. "geometric d=1.5 n≥4"
    bool molecules = false;           // atoms grouped by mol ID before clustering
    std::string observableParameters; // canonical text of the observables' parameters
    std::string trajectoryPath;
    // The spec the CLI and the session accept to repeat the run: "kind:parameters,name=..."
    // (a RunSpec). Throws Error when the kind is empty or the parameters repeat a key, which
    // no analysis makes and the results file reader refuses.
    std::string spec() const;
};

class ClusterRun {
public:
    // Throws Error when the per-frame parts disagree in frame count (timesteps, labels,
    // properties, tracks, observables), a frame's properties miss clusters or the flow groups'
    // positions are not one per group.
    ClusterRun(ClusterRunInfo info, std::vector<std::int64_t> timesteps, ClusterLabelSeries labels,
               std::vector<ClusterProperties> properties, ClusterTracks tracks,
               FlowGroups flowGroups, FlowGroupPositions flowGroupPositions,
               Observables observables);

    const ClusterRunInfo& info() const { return info_; }
    std::size_t frameCount() const { return timesteps_.size(); }
    const std::vector<std::int64_t>& timesteps() const { return timesteps_; }
    // The frame index with this timestep, if the run has one.
    std::optional<std::size_t> frameOfTimestep(std::int64_t timestep) const;
    const ClusterLabelSeries& labels() const { return labels_; }
    const ClusterProperties& properties(std::size_t frame) const { return properties_.at(frame); }
    const ClusterTracks& tracks() const { return tracks_; }
    // Every flow group, unfiltered: views and writers apply a model::FlowGroupFilter.
    const FlowGroups& flowGroups() const { return flowGroups_; }
    // Per group of flowGroups(), where its molecules were at its two ends.
    const FlowGroupPositions& flowGroupPositions() const { return flowGroupPositions_; }
    const Observables& observables() const { return observables_; }
    // Size change of cluster `cluster` of `frame` since the previous frame of its track;
    // nullopt for a cluster whose track is born at this frame.
    std::optional<std::int64_t> growth(std::size_t frame, std::uint32_t cluster) const;

private:
    ClusterRunInfo info_;
    std::vector<std::int64_t> timesteps_;
    ClusterLabelSeries labels_;
    std::vector<ClusterProperties> properties_;
    ClusterTracks tracks_;
    FlowGroups flowGroups_;
    FlowGroupPositions flowGroupPositions_;
    Observables observables_;
};

} // namespace coalesce::model
