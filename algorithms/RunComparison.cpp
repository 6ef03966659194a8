#include "algorithms/RunComparison.h"

#include "algorithms/PartitionComparison.h"

#include <optional>

namespace coalesce::algorithms {
namespace {

LabelledFrame labelledFrame(const model::ClusterLabelSeries::Frame& frame) {
    return {*frame.ids, frame.labels.labels()};
}

} // namespace

model::RunComparison compareRuns(const std::vector<const model::ClusterRun*>& runs,
                                 model::ProgressToken& progress) {
    model::RunComparison comparison;
    for (const model::ClusterRun* run : runs)
        comparison.runNames.push_back(run->info().name);
    if (runs.size() < 2)
        return comparison;
    const model::ClusterRun& first = *runs.front();
    progress.setTotal(first.frameCount());
    std::vector<std::size_t> frameOf(runs.size());
    for (std::size_t f = 0; f < first.frameCount(); ++f) {
        progress.throwIfCancelled();
        const std::int64_t timestep = first.timesteps()[f];
        bool everyRunHasIt = true;
        for (std::size_t k = 0; k < runs.size() && everyRunHasIt; ++k) {
            const std::optional<std::size_t> g = runs[k]->frameOfTimestep(timestep);
            everyRunHasIt = g.has_value();
            frameOf[k] = g.value_or(0);
        }
        if (everyRunHasIt) {
            model::FrameComparison row{f, timestep, {}, {}, {}, {}};
            for (std::size_t k = 0; k + 1 < runs.size(); ++k) {
                // Each run's frame is decoded twice at most (as B, then as A): cheaper than
                // keeping every decoded frame of a long sweep.
                PartitionComparison c =
                    comparePartitions(labelledFrame(runs[k]->labels().frame(frameOf[k])),
                                      labelledFrame(runs[k + 1]->labels().frame(frameOf[k + 1])));
                if (k == 0) {
                    row.clusters.push_back(c.clustersA);
                    row.largest.push_back(c.largestA);
                }
                row.clusters.push_back(c.clustersB);
                row.largest.push_back(c.largestB);
                row.adjustedRandIndex.push_back(c.adjustedRandIndex);
                row.matches.push_back(std::move(c.matches));
            }
            comparison.frames.push_back(std::move(row));
        }
        progress.setDone(f + 1);
    }
    return comparison;
}

} // namespace coalesce::algorithms
