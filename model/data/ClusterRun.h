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
#include <span>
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

    // --- members of clusters, tracks and flow groups: stable particle IDs, ascending ---
    // Each throws Error (ErrorKind::OutOfRange, naming the run) for a frame, cluster, track or
    // flow group the run lacks. Entities may be given in any order, repeats allowed.
    std::vector<std::int64_t> clusterMembers(std::size_t frame,
                                             std::span<const std::uint32_t> clusters) const;
    // Every particle ever in any of the tracks: the union over their lives of their clusters'
    // members. Reads only the frames the tracks live in, and there only the clustered
    // particles' labels; long lives in slices of frames on all usable cores.
    std::vector<std::int64_t> trackMembers(std::span<const std::uint32_t> tracks) const;
    // The union of the members of flow groups `groups` (indices into flowGroups()).
    std::vector<std::int64_t> flowGroupMembers(std::span<const std::size_t> groups) const;
    // The clusters of frame `frame` (ascending) whose track is one of `ascendingTracks`; none
    // where no such track lives. Throws like the above for a frame the run lacks.
    std::vector<std::uint32_t>
    clustersOfTracks(std::size_t frame, std::span<const std::uint32_t> ascendingTracks) const;

private:
    // Error (OutOfRange) "run 'NAME' has no ENTITY", e.g. "cluster 7 at frame 3"; `kind` is
    // the field named in its context.
    [[noreturn]] void throwNoSuch(const char* kind, const std::string& entity) const;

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
