// coalesce_bench_tracking FILE [--criterion KIND] [--parameters TEXT] [--repeats R]
// Times the per-run bookkeeping that follows the criteria in `coalesce analyze`: cluster
// tracking, flow-group extraction and observables over every frame of FILE. Labelling every
// frame with the criterion (its defaults, or TEXT) is done first and not timed; the labels are
// kept in a ClusterLabelSeries and decoded up front, so the timed passes are fed exactly what
// ClusterAnalysis feeds them (the tracker the frames' own IDs, the extractor the series' shared,
// sorted ones). Each pass runs R times (the median is reported). Prints one JSON line: sizes of
// the result, ms per pass and per frame, and a checksum of the tracks and flow groups so that
// two builds can be shown to give the same result.

#include "algorithms/ClusterTracker.h"
#include "algorithms/CriterionRegistry.h"
#include "algorithms/FlowGroupExtractor.h"
#include "algorithms/ObservablesCalculator.h"
#include "bench/BenchSupport.h"
#include "model/data/ClusterLabelSeries.h"
#include "model/data/Error.h"
#include "model/io/FrameMemoryPolicy.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace coalesce;

constexpr char kSynopsis[] =
    "coalesce_bench_tracking FILE [--criterion KIND] [--parameters TEXT] [--repeats R]";

// FNV-1a over the values fed to it: a fingerprint of a result, not a security hash.
class Checksum {
public:
    void add(std::uint64_t value) {
        for (int byte = 0; byte < 8; ++byte) {
            hash_ ^= (value >> (8 * byte)) & 0xffu;
            hash_ *= 0x100000001b3ull;
        }
    }
    template <typename Range> void addAll(const Range& values) {
        add(values.size());
        for (const auto value : values)
            add(std::uint64_t(value));
    }
    std::uint64_t value() const { return hash_; }

private:
    std::uint64_t hash_ = 0xcbf29ce484222325ull;
};

std::uint64_t checksum(const model::ClusterTracks& tracks, const model::FlowGroups& flows) {
    Checksum sum;
    for (std::size_t f = 0; f < tracks.frameCount(); ++f)
        sum.addAll(tracks.tracksOfFrame(f));
    for (const model::ClusterTrack& track : tracks.tracks()) {
        sum.add(track.firstFrame);
        sum.addAll(track.sizes);
    }
    for (const model::TrackEvent& event : tracks.events()) {
        sum.add(event.frame);
        sum.add(std::uint64_t(event.kind));
        sum.addAll(event.from);
        sum.addAll(event.to);
    }
    for (const model::FlowGroup& group : flows.groups()) {
        sum.add(group.fromTrack);
        sum.add(group.fromFrame);
        sum.add(group.toTrack);
        sum.add(group.toFrame);
        sum.addAll(group.members);
    }
    for (std::uint32_t t = 0; t < flows.trackCount(); ++t) {
        // Field by field, as the counts were once stored: checksums stay comparable.
        const model::TrackFlows track = flows.trackFlows(t);
        for (const auto field : {&model::FlowCounts::toTracks, &model::FlowCounts::evaporated,
                                 &model::FlowCounts::fromTracks, &model::FlowCounts::condensed}) {
            sum.add(track.frames.size());
            for (const model::FlowCounts& counts : track.frames)
                sum.add(std::uint64_t(counts.*field));
        }
    }
    return sum.value();
}

struct Labelled {
    std::vector<std::int64_t> ids; // frame order, as the tracker gets them
    std::int64_t timestep = 0;
    double volume = 0.0;
    model::ClusterLabels labels;
};

} // namespace

int main(int argc, char** argv) {
    // As the application does (app/main.cpp), so the figures are the application's.
    model::io::reuseFreedFrameMemory();
    std::string path, kind = "distance", parameters;
    unsigned repeats = 3;
    if (!bench::parseArguments(argc, argv, path,
                               {{"--criterion", bench::into(kind)},
                                {"--parameters", bench::into(parameters)},
                                {"--repeats", bench::into(repeats)}}) ||
        path.empty() || repeats == 0)
        return bench::usage(kSynopsis);

    const bench::ScratchDirectory cache("coalesce_bench_tracking");
    try {
        model::ProgressToken progress;
        const model::Trajectory trajectory = bench::openCold(path, cache, progress);
        const algorithms::ClusterCriterion& criterion =
            algorithms::CriterionRegistry::instance().get(kind);
        const model::ParameterValues values = criterion.parse(parameters);

        std::vector<Labelled> frames;
        model::ClusterLabelSeries series;
        std::size_t clusters = 0;
        for (std::size_t f = 0; f < trajectory.frameCount(); ++f) {
            const auto frame = trajectory.frames->readFrame(f);
            Labelled labelled{frame->ids, frame->timestep, frame->box.volume(),
                              criterion.label(*frame, trajectory.types, values, progress, path)};
            series.append(labelled.ids, labelled.labels);
            clusters += labelled.labels.clusterCount();
            frames.push_back(std::move(labelled));
        }
        std::vector<model::ClusterLabelSeries::Frame> decoded;
        for (std::size_t f = 0; f < series.frameCount(); ++f)
            decoded.push_back(series.frame(f));

        const model::ParameterValues observableValues =
            model::parseParameters(algorithms::ObservablesCalculator::parameters(), "", "bench");
        std::vector<double> trackMs, flowMs, observablesMs;
        model::ClusterTracks tracks;
        model::FlowGroups flows;
        for (unsigned r = 0; r < repeats; ++r) {
            // The previous repeat's results are freed here, outside the timed passes.
            tracks = {};
            flows = {};
            auto start = std::chrono::steady_clock::now();
            algorithms::ClusterTracker tracker;
            for (const Labelled& frame : frames)
                tracker.addFrame(frame.ids, frame.labels);
            tracks = tracker.finish();
            trackMs.push_back(bench::millisecondsSince(start));

            start = std::chrono::steady_clock::now();
            algorithms::FlowGroupExtractor extractor(tracks);
            for (const model::ClusterLabelSeries::Frame& frame : decoded)
                extractor.addFrame(*frame.ids, frame.labels);
            flows = extractor.finish();
            flowMs.push_back(bench::millisecondsSince(start));

            start = std::chrono::steady_clock::now();
            algorithms::ObservablesCalculator observables(observableValues, path);
            for (const Labelled& frame : frames)
                observables.addFrame(frame.timestep, frame.volume, frame.labels);
            const model::Observables result = observables.finish(tracks);
            observablesMs.push_back(bench::millisecondsSince(start));
        }
        const double frameCount = double(std::max<std::size_t>(frames.size(), 1));
        const double track = bench::median(trackMs), flow = bench::median(flowMs),
                     observable = bench::median(observablesMs);
        const double total = track + flow + observable;
        std::printf("{\"criterion\": \"%s\", \"frames\": %zu, \"particles\": %zu, "
                    "\"clusters_per_frame\": %.1f, \"tracks\": %zu, \"events\": %zu, "
                    "\"flow_groups\": %zu, \"repeats\": %u, \"tracking_ms\": %.1f, "
                    "\"flow_groups_ms\": %.1f, \"observables_ms\": %.1f, \"total_ms\": %.1f, "
                    "\"ms_per_frame\": %.3f, \"checksum\": \"%016llx\"}\n",
                    kind.c_str(), frames.size(), frames.empty() ? 0 : frames[0].ids.size(),
                    double(clusters) / frameCount, tracks.trackCount(), tracks.events().size(),
                    flows.groups().size(), repeats, track, flow, observable, total,
                    total / frameCount, static_cast<unsigned long long>(checksum(tracks, flows)));
    } catch (const std::exception& error) {
        std::fprintf(stderr, "coalesce_bench_tracking: %s\n", error.what());
        return 1;
    }
    return 0;
}
