// coalesce_bench_selection [--particles N] [--frames F] [--clusters K] [--repeats R]
// Times what a selection costs on a large run (model/Selection.h, model/SelectionAtFrame.h):
// resolving a track to every particle ever in it, a whole-life track of a droplet and of a
// small cluster; what a Track selection means at one frame; the share of a selection each
// track ever held. The run is synthetic, built in memory and not timed: N particles (default
// 10^5) over F frames (default 1000); every tenth particle is in cluster 1 (a droplet of N/10
// that lives all frames), about a fifth of the others in K − 1 small clusters (default
// K = 1000), which of them changing from frame to frame; cluster k is track k − 1 in every
// frame. Each
// pass runs R times (default 5; the median is reported). Prints one JSON line, ms per pass.

#include "bench/BenchSupport.h"
#include "model/Selection.h"
#include "model/SelectionAtFrame.h"
#include "model/data/ClusterRun.h"

#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>
#include <numeric>
#include <vector>

namespace {

using namespace coalesce;

constexpr char kSynopsis[] =
    "coalesce_bench_selection [--particles N] [--frames F] [--clusters K] [--repeats R]";

struct Size {
    unsigned particles = 100000, frames = 1000, clusters = 1000;
};

// Which cluster particle i is in at frame f (0: none). The first 10 K particles never leave
// their clusters, so that none is ever empty.
std::uint32_t clusterOf(std::uint32_t i, std::uint32_t f, const Size& size) {
    if (i % 10 == 0)
        return 1;
    const std::uint32_t small = 2 + i % (size.clusters - 1);
    if (i < 10 * size.clusters)
        return small;
    // splitmix64 of (particle, frame): which particles are in a cluster changes every frame.
    std::uint64_t x = (std::uint64_t(i) << 32 | f) + 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    x ^= x >> 31;
    return x % 5 == 0 ? small : 0;
}

std::shared_ptr<const model::ClusterRun> syntheticRun(const Size& size) {
    std::vector<std::int64_t> ids(size.particles);
    std::iota(ids.begin(), ids.end(), std::int64_t{1});
    model::ClusterLabelSeries series;
    std::vector<model::ClusterProperties> properties;
    std::vector<std::vector<std::uint32_t>> trackOfCluster;
    std::vector<std::vector<std::uint32_t>> sizesOfTrack(size.clusters);
    std::vector<model::FrameObservables> observables(size.frames);
    std::vector<std::int64_t> timesteps;
    for (std::uint32_t f = 0; f < size.frames; ++f) {
        std::vector<std::uint32_t> labels(size.particles);
        std::vector<std::uint32_t> counts(size.clusters + 1, 0);
        for (std::uint32_t i = 0; i < size.particles; ++i)
            ++counts[labels[i] = clusterOf(i, f, size)];
        series.append(ids, model::ClusterLabels::fromLabels(std::move(labels), size.clusters));
        std::vector<model::ClusterRecord> records(size.clusters);
        std::vector<std::uint32_t> tracks(size.clusters);
        for (std::uint32_t k = 1; k <= size.clusters; ++k) {
            records[k - 1].cluster = k;
            records[k - 1].size = counts[k];
            tracks[k - 1] = k - 1;
            sizesOfTrack[k - 1].push_back(counts[k]);
        }
        properties.emplace_back(std::move(records), "frame " + std::to_string(f));
        trackOfCluster.push_back(std::move(tracks));
        timesteps.push_back(100 * std::int64_t(f));
        observables[f].timestep = timesteps.back();
    }
    model::JaggedArray<std::uint32_t> trackSizes, noCounts;
    model::JaggedArray<model::FlowCounts> flowCounts;
    for (const std::vector<std::uint32_t>& sizes : sizesOfTrack) {
        trackSizes.pushBack(sizes);
        flowCounts.pushBack(std::vector<model::FlowCounts>(sizes.size()));
    }
    const std::vector<std::size_t> firstFrames(size.clusters, 0);
    model::ClusterRunInfo info;
    info.name = "synthetic";
    info.kind = "distance";
    return std::make_shared<const model::ClusterRun>(
        std::move(info), std::move(timesteps), std::move(series), std::move(properties),
        model::ClusterTracks(std::move(trackOfCluster), firstFrames, std::move(trackSizes), {}),
        model::FlowGroups({}, firstFrames, std::move(flowCounts)), model::FlowGroupPositions(),
        model::Observables(10, std::move(observables), {}, {}));
}

// Median wall and CPU milliseconds of `repeats` calls of `pass` (on a busy machine the CPU
// time is what the pass itself took).
struct Timing {
    double wallMs, cpuMs;
};
Timing timed(unsigned repeats, const std::function<void()>& pass) {
    std::vector<double> wall, cpu;
    for (unsigned r = 0; r < repeats; ++r) {
        const auto start = std::chrono::steady_clock::now();
        const double cpuStart = bench::cpuSeconds();
        pass();
        wall.push_back(bench::millisecondsSince(start));
        cpu.push_back(1e3 * (bench::cpuSeconds() - cpuStart));
    }
    return {bench::median(wall), bench::median(cpu)};
}

} // namespace

int main(int argc, char** argv) {
    Size size;
    unsigned repeats = 5;
    std::string unused;
    if (!bench::parseArguments(argc, argv, unused,
                               {{"--particles", bench::into(size.particles)},
                                {"--frames", bench::into(size.frames)},
                                {"--clusters", bench::into(size.clusters)},
                                {"--repeats", bench::into(repeats)}}) ||
        !unused.empty() || size.clusters < 2 || size.frames == 0 || repeats == 0)
        return bench::usage(kSynopsis);
    const auto run = syntheticRun(size);

    model::Selection droplet, small;
    const Timing dropletTrack =
        timed(repeats, [&] { droplet = model::Selection::ofTracks(1, 1, *run, {0}); });
    const Timing smallTrack = timed(
        repeats, [&] { small = model::Selection::ofTracks(1, 1, *run, {size.clusters / 2}); });
    model::SelectionAtFrame at;
    const Timing atFrame = timed(repeats, [&] {
        at = model::selectionAtFrame(droplet, run.get(), 2, *run, size.frames / 2);
    });
    std::vector<double> overlap;
    const Timing trackOverlap =
        timed(repeats, [&] { overlap = model::trackOverlap(droplet, *run); });

    const auto json = [](const char* name, const Timing& t) {
        std::printf("\"%s_ms\": %.2f, \"%s_cpu_ms\": %.2f, ", name, t.wallMs, name, t.cpuMs);
    };
    std::printf("{\"particles\": %u, \"frames\": %u, \"clusters\": %u, \"labels_mb\": %.1f, "
                "\"droplet_track_ids\": %zu, \"small_track_ids\": %zu, "
                "\"at_frame_molecules\": %zu, \"track_overlap_of_droplet\": %.3f, ",
                size.particles, size.frames, size.clusters,
                double(run->labels().memoryBytes()) / 1e6, droplet.particleIds.size(),
                small.particleIds.size(), at.molecules.size(), overlap[0]);
    json("droplet_track", dropletTrack);
    json("small_track", smallTrack);
    json("at_frame", atFrame);
    json("track_overlap", trackOverlap);
    std::printf("\"repeats\": %u}\n", repeats);
    return 0;
}
