// coalesce_bench_cluster FILE [--threads N] [--repeats R] [--criteria a,b,...]
//                             [--cutoff RC] [--neighbours K] [--min-size M]
// Times what labelling one frame with a cluster criterion costs, the first frame of FILE
// (any trajectory format Coalesce reads) held in memory: reading is not timed. Each criterion
// labels the frame once untimed, then R times; the median is reported. --threads N pins the
// process to N of its CPUs, so the criteria's automatic thread count (one per usable core,
// for large frames) becomes N; "threads" in the output is that count. Prints one JSON line per
// criterion: particles, clusters, largest, ms. With --min-size 1 (the default) every connected
// component counts, singletons included: the count scipy's connected_components and LAMMPS' compute
// cluster/atom report.

#include "algorithms/CriterionRegistry.h"
#include "bench/BenchSupport.h"
#include "model/data/ClusterLabelSeries.h"
#include "model/data/Error.h"
#include "model/io/FrameMemoryPolicy.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sched.h>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace coalesce;

constexpr char kSynopsis[] = "coalesce_bench_cluster FILE [--threads N] [--repeats R] "
                             "[--criteria a,b,...] [--cutoff RC] [--neighbours K] [--min-size M]";

cpu_set_t affinity() {
    cpu_set_t current;
    if (sched_getaffinity(0, sizeof current, &current) != 0)
        throw model::Error("cannot read the CPU affinity");
    return current;
}

// Keeps the first `threads` CPUs of the current affinity mask.
void pinToCpus(unsigned threads) {
    const cpu_set_t current = affinity();
    cpu_set_t pinned;
    CPU_ZERO(&pinned);
    unsigned kept = 0;
    for (int cpu = 0; cpu < CPU_SETSIZE && kept < threads; ++cpu)
        if (CPU_ISSET(cpu, &current)) {
            CPU_SET(cpu, &pinned);
            ++kept;
        }
    if (kept < threads)
        throw model::Error("only " + std::to_string(kept) + " CPUs are available",
                           model::ErrorContext::inFile({}, "--threads", std::to_string(threads)));
    if (sched_setaffinity(0, sizeof pinned, &pinned) != 0)
        throw model::Error("cannot set the CPU affinity");
}

std::vector<std::string> split(const std::string& list) {
    std::vector<std::string> out;
    std::stringstream stream(list);
    for (std::string item; std::getline(stream, item, ',');)
        out.push_back(item);
    return out;
}

// The criterion's own defaults, with the shared cut-off (named "rc" by the energy criterion,
// where it is in units of sigma_ij and left alone) and minimum size.
std::string parameterText(std::string_view kind, const std::string& cutoff,
                          const std::string& neighbours, const std::string& minSize) {
    std::string text = "min_size=" + minSize;
    if (kind == "distance" || kind == "geometric")
        text += ",cutoff=" + cutoff;
    if (kind == "geometric")
        text += ",neighbours=" + neighbours;
    return text;
}

} // namespace

int main(int argc, char** argv) {
    // As the application does (app/main.cpp), so the figures are the application's.
    model::io::reuseFreedFrameMemory();
    std::string path, criteria = "distance,geometric", cutoff = "1.5", neighbours = "4",
                      minSize = "1";
    unsigned threads = 0, repeats = 5;
    if (!bench::parseArguments(argc, argv, path,
                               {{"--threads", bench::into(threads)},
                                {"--repeats", bench::into(repeats)},
                                {"--criteria", bench::into(criteria)},
                                {"--cutoff", bench::into(cutoff)},
                                {"--neighbours", bench::into(neighbours)},
                                {"--min-size", bench::into(minSize)}}) ||
        path.empty() || repeats == 0)
        return bench::usage(kSynopsis);

    const bench::ScratchDirectory cache("coalesce_bench_cluster");
    try {
        if (threads != 0)
            pinToCpus(threads);
        const cpu_set_t cpus = affinity();
        const int usable = CPU_COUNT(&cpus);
        model::ProgressToken progress;
        const model::Trajectory trajectory = bench::openCold(path, cache, progress);
        const auto frame = trajectory.frames->readFrame(0);
        for (const std::string& kind : split(criteria)) {
            const algorithms::ClusterCriterion& criterion =
                algorithms::CriterionRegistry::instance().get(kind);
            const model::ParameterValues values =
                criterion.parse(parameterText(kind, cutoff, neighbours, minSize));
            if (kind == "hill" && !frame->hasVelocities()) {
                std::printf("{\"criterion\": \"hill\", \"skipped\": \"no velocities\"}\n");
                continue;
            }
            model::ClusterLabels labels;
            std::vector<double> ms, cpuMs;
            for (unsigned r = 0; r <= repeats; ++r) {
                const double cpuStart = bench::cpuSeconds();
                const auto start = std::chrono::steady_clock::now();
                labels = criterion.label(*frame, trajectory.types, values, progress, path);
                const double took = bench::millisecondsSince(start);
                if (r > 0) { // the first run warms caches and the allocator
                    ms.push_back(took);
                    cpuMs.push_back(1e3 * (bench::cpuSeconds() - cpuStart));
                }
            }
            std::sort(ms.begin(), ms.end());
            const auto& sizes = labels.sizes();
            const std::uint32_t largest =
                sizes.empty() ? 0 : *std::max_element(sizes.begin(), sizes.end());
            std::size_t clustered = 0;
            for (const std::uint32_t size : sizes)
                clustered += size;
            // What a run keeps of each further frame in its compact label store (the ID list
            // is shared while the particle set does not change).
            model::ClusterLabelSeries store;
            store.append(frame->ids, labels);
            const std::size_t oneFrame = store.memoryBytes();
            store.append(frame->ids, labels);
            const std::size_t labelBytes = store.memoryBytes() - oneFrame;
            std::printf("{\"criterion\": \"%s\", \"parameters\": \"%s\", \"threads\": %d, "
                        "\"particles\": %zu, \"clusters\": %zu, \"largest\": %u, "
                        "\"clustered\": %zu, \"repeats\": %u, \"ms_median\": %.2f, "
                        "\"ms_min\": %.2f, \"ms_max\": %.2f, \"cpu_ms_median\": %.2f, "
                        "\"label_bytes_per_frame\": %zu}\n",
                        kind.c_str(), parameterText(kind, cutoff, neighbours, minSize).c_str(),
                        usable, frame->size(), labels.clusterCount(), largest, clustered, repeats,
                        bench::median(ms), ms.front(), ms.back(), bench::median(cpuMs), labelBytes);
            std::fflush(stdout);
        }
    } catch (const std::exception& error) {
        std::fprintf(stderr, "coalesce_bench_cluster: %s\n", error.what());
        return 1;
    }
    return 0;
}
