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
#include "model/data/Error.h"
#include "model/io/FrameMemoryPolicy.h"
#include "model/io/TrajectoryOpener.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <sched.h>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

using namespace coalesce;

int usage() {
    std::fprintf(stderr, "usage: coalesce_bench_cluster FILE [--threads N] [--repeats R] "
                         "[--criteria a,b,...] [--cutoff RC] [--neighbours K] [--min-size M]\n");
    return 2;
}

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

// Process CPU time, all threads: beside the wall time it shows how much a busy machine took.
double cpuMilliseconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t half = values.size() / 2;
    return values.size() % 2 == 1 ? values[half] : 0.5 * (values[half - 1] + values[half]);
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
    for (int i = 1; i < argc; ++i) {
        const bool hasValue = i + 1 < argc;
        if (std::strcmp(argv[i], "--threads") == 0 && hasValue)
            threads = static_cast<unsigned>(std::stoul(argv[++i]));
        else if (std::strcmp(argv[i], "--repeats") == 0 && hasValue)
            repeats = static_cast<unsigned>(std::stoul(argv[++i]));
        else if (std::strcmp(argv[i], "--criteria") == 0 && hasValue)
            criteria = argv[++i];
        else if (std::strcmp(argv[i], "--cutoff") == 0 && hasValue)
            cutoff = argv[++i];
        else if (std::strcmp(argv[i], "--neighbours") == 0 && hasValue)
            neighbours = argv[++i];
        else if (std::strcmp(argv[i], "--min-size") == 0 && hasValue)
            minSize = argv[++i];
        else if (path.empty() && argv[i][0] != '-')
            path = argv[i];
        else
            return usage();
    }
    if (path.empty() || repeats == 0)
        return usage();

    std::error_code ignored;
    const std::filesystem::path cache = std::filesystem::temp_directory_path() /
                                        ("coalesce_bench_cluster." + std::to_string(getpid()));
    try {
        if (threads != 0)
            pinToCpus(threads);
        const cpu_set_t cpus = affinity();
        const int usable = CPU_COUNT(&cpus);
        model::io::OpenOptions options;
        options.cacheDirectory = cache;
        options.useIndexCache = false;
        model::ProgressToken progress;
        const model::Trajectory trajectory = model::io::openTrajectory(path, progress, options);
        const auto frame = trajectory.frames->readFrame(0);
        for (const std::string& kind : split(criteria)) {
            const algorithms::ClusterCriterion& criterion =
                algorithms::CriterionRegistry::instance().get(kind);
            const model::ParameterValues values =
                criterion.parse(parameterText(kind, cutoff, neighbours, minSize));
            if (kind == "energy" && !frame->hasVelocities()) {
                std::printf("{\"criterion\": \"energy\", \"skipped\": \"no velocities\"}\n");
                continue;
            }
            model::ClusterLabels labels;
            std::vector<double> ms, cpuMs;
            for (unsigned r = 0; r <= repeats; ++r) {
                const double cpuStart = cpuMilliseconds();
                const auto start = std::chrono::steady_clock::now();
                labels = criterion.label(*frame, trajectory.types, values, progress, path);
                const std::chrono::duration<double, std::milli> took =
                    std::chrono::steady_clock::now() - start;
                if (r > 0) { // the first run warms caches and the allocator
                    ms.push_back(took.count());
                    cpuMs.push_back(cpuMilliseconds() - cpuStart);
                }
            }
            std::sort(ms.begin(), ms.end());
            const auto& sizes = labels.sizes();
            const std::uint32_t largest =
                sizes.empty() ? 0 : *std::max_element(sizes.begin(), sizes.end());
            std::size_t clustered = 0;
            for (const std::uint32_t size : sizes)
                clustered += size;
            std::printf("{\"criterion\": \"%s\", \"parameters\": \"%s\", \"threads\": %d, "
                        "\"particles\": %zu, \"clusters\": %zu, \"largest\": %u, "
                        "\"clustered\": %zu, \"repeats\": %u, \"ms_median\": %.2f, "
                        "\"ms_min\": %.2f, \"ms_max\": %.2f, \"cpu_ms_median\": %.2f}\n",
                        kind.c_str(), parameterText(kind, cutoff, neighbours, minSize).c_str(),
                        usable, frame->size(), labels.clusterCount(), largest, clustered, repeats,
                        median(ms), ms.front(), ms.back(), median(cpuMs));
            std::fflush(stdout);
        }
    } catch (const std::exception& error) {
        std::fprintf(stderr, "coalesce_bench_cluster: %s\n", error.what());
        std::filesystem::remove_all(cache, ignored);
        return 1;
    }
    std::filesystem::remove_all(cache, ignored);
    return 0;
}
