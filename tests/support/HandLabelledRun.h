#pragma once
// A run's cluster labels, tracks and timesteps from hand-made frames, for tests of what reads
// two runs' labels together (track anchors, aligned layouts): each frame a group per particle
// (IDs 1..n in order; 0 = in no cluster, equal groups one cluster), tracked by ClusterTracker.

#include "algorithms/ClusterTracker.h"
#include "algorithms/TrackAnchors.h"
#include "tests/support/GroupedFrame.h"

#include <cstdint>
#include <vector>

namespace coalesce::tests {

struct HandLabelledRun {
    model::ClusterLabelSeries labels;
    model::ClusterTracks tracks;
    std::vector<std::int64_t> timesteps;

    algorithms::LabelledTracks parts() const { return {labels, tracks, timesteps}; }
};

inline HandLabelledRun handLabelledRun(const std::vector<std::vector<int>>& frames,
                                       std::vector<std::int64_t> timesteps) {
    HandLabelledRun run;
    algorithms::ClusterTracker tracker;
    for (const std::vector<int>& groups : frames) {
        std::vector<std::int64_t> ids(groups.size());
        for (std::size_t i = 0; i < ids.size(); ++i)
            ids[i] = std::int64_t(i) + 1;
        const model::ClusterLabels labels = labelsOfGroups(groups);
        run.labels.append(ids, labels);
        tracker.addFrame(ids, labels);
    }
    run.tracks = tracker.finish();
    run.timesteps = std::move(timesteps);
    return run;
}

} // namespace coalesce::tests
