// coalesce_bench_diagram_layout [FILE] [--criterion SPEC] [--tracks N] [--groups M]
//                               [--frames F] [--seed S]
// Times the evolution diagram's layout (algorithms/EvolutionLayout) and its weighted crossing
// count (algorithms/DiagramCrossings) against the ID-order baseline. Without FILE on a random
// tracking graph (tests/support/RandomTrackingGraph; default 3·10^5 tracks, 1.2·10^6 groups,
// 151 frames) with every track and group shown; with FILE on the tracks and flow groups of one
// run of SPEC (a run spec, default "distance") over every frame, analysed first (not timed),
// laid out once with the default diagram filter and once with min_track_size=1. Prints one
// JSON line per layout: sizes, what is shown, wall and CPU seconds for the layout, seconds for
// one crossing count, both layouts' weighted crossings and heights, and the load average.

#include "algorithms/ClusterAnalysis.h"
#include "algorithms/ClusterRunRequest.h"
#include "algorithms/DiagramCrossings.h"
#include "algorithms/EvolutionLayout.h"
#include "bench/BenchSupport.h"
#include "model/DiagramFilter.h"
#include "model/DiagramLayout.h"
#include "model/data/Error.h"
#include "model/io/FrameMemoryPolicy.h"
#include "tests/support/RandomTrackingGraph.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <string>
#include <vector>

namespace {

using namespace coalesce;

constexpr char kSynopsis[] = "coalesce_bench_diagram_layout [FILE] [--criterion SPEC] "
                             "[--tracks N] [--groups M] [--frames F] [--seed S]";

void benchmark(const char* source, const model::ClusterTracks& tracks,
               const model::FlowGroups& groups, const std::vector<bool>& shownTracks,
               const std::vector<std::uint32_t>& shownGroups) {
    double load1 = 0.0;
    if (getloadavg(&load1, 1) != 1)
        load1 = -1.0;
    model::ProgressToken progress;
    auto start = std::chrono::steady_clock::now();
    const double cpuStart = bench::cpuSeconds();
    const model::DiagramLayout layout =
        algorithms::computeEvolutionLayout(tracks, groups, shownGroups, shownTracks, progress);
    const double layoutSeconds = bench::secondsSince(start);
    const double layoutCpuSeconds = bench::cpuSeconds() - cpuStart;

    const model::DiagramLayout idOrder = model::idOrderLayout(tracks, shownTracks);
    start = std::chrono::steady_clock::now();
    const double idCrossings = algorithms::weightedCrossings(tracks, groups, shownGroups, idOrder);
    const double crossingsSeconds = bench::secondsSince(start);
    const double layoutCrossings =
        algorithms::weightedCrossings(tracks, groups, shownGroups, layout);

    std::printf("{\"source\": \"%s\", \"tracks\": %zu, \"flow_groups\": %zu, "
                "\"tracks_shown\": %zu, \"groups_shown\": %zu, \"layout_seconds\": %.3f, "
                "\"layout_cpu_seconds\": %.3f, "
                "\"crossings_seconds\": %.3f, \"crossings_weighted_id\": %.0f, "
                "\"crossings_weighted_layout\": %.0f, \"crossings_ratio\": %.3g, "
                "\"height_id\": %.1f, \"height_layout\": %.1f, \"load1\": %.2f}\n",
                source, tracks.trackCount(), groups.groupCount(),
                std::size_t(std::count(shownTracks.begin(), shownTracks.end(), true)),
                shownGroups.size(), layoutSeconds, layoutCpuSeconds, crossingsSeconds, idCrossings,
                layoutCrossings, idCrossings > 0 ? layoutCrossings / idCrossings : 1.0,
                idOrder.height, layout.height, load1);
    std::fflush(stdout);
}

void benchmarkFilters(const char* source, const model::ClusterTracks& tracks,
                      const model::FlowGroups& groups) {
    for (const char* filterText : {"", "min_track_size=1"}) {
        const model::DiagramFilter filter(
            model::parseParameters(model::DiagramFilter::parameters(), filterText, "bench"));
        const std::vector<bool> shown = filter.shownTracks(tracks);
        const std::string label = std::string(source) + (*filterText ? " " : "") + filterText;
        benchmark(label.c_str(), tracks, groups, shown, filter.shownGroups(groups, shown));
    }
}

} // namespace

int main(int argc, char** argv) {
    model::io::reuseFreedFrameMemory();
    std::string path, spec = "distance";
    tests::TrackingGraphSize size{.tracks = 300000, .flowGroups = 1200000, .frames = 151};
    unsigned tracks = unsigned(size.tracks), groups = unsigned(size.flowGroups),
             frames = unsigned(size.frames), seed = 1;
    if (!bench::parseArguments(argc, argv, path,
                               {{"--criterion", bench::into(spec)},
                                {"--tracks", bench::into(tracks)},
                                {"--groups", bench::into(groups)},
                                {"--frames", bench::into(frames)},
                                {"--seed", bench::into(seed)}}))
        return bench::usage(kSynopsis);
    try {
        if (path.empty()) {
            size.tracks = tracks;
            size.flowGroups = groups;
            size.frames = frames;
            const tests::TrackingGraph graph = tests::randomTrackingGraph(size, seed);
            std::vector<std::uint32_t> allGroups(graph.groups.groupCount());
            std::iota(allGroups.begin(), allGroups.end(), 0u);
            benchmark("random", graph.tracks, graph.groups,
                      std::vector<bool>(graph.tracks.trackCount(), true), allGroups);
            return 0;
        }
        const bench::ScratchDirectory cache("coalesce_bench_diagram_layout");
        model::ProgressToken progress;
        const model::Trajectory trajectory = bench::openCold(path, cache, progress);
        const auto run = algorithms::ClusterAnalysis::run(
                             trajectory, trajectory.types,
                             {algorithms::ClusterRunRequest::parse(spec)}, {}, progress)
                             .front();
        benchmarkFilters(spec.c_str(), run->tracks(), run->flowGroups());
    } catch (const std::exception& error) {
        std::fprintf(stderr, "coalesce_bench_diagram_layout: %s\n", error.what());
        return 1;
    }
    return 0;
}
