// coalesce_bench_sweep FILE [--sweep SPEC] [--frames N] [--repeats R]
// Times a parameter sweep (default geometric:cutoff=1.3:1.7:0.05,neighbours=3:5, 27 runs)
// computed together, so that the runs of a frame share neighbour searches
// (algorithms/FrameLabelling), against the same runs computed one after another:
//  - "analysis": the whole ClusterAnalysis::run of FILE (reading, labels, tracks, observables),
//    all runs in one call vs one call per run;
//  - "labelling": labelWithEach on the first N frames of FILE held in memory, and on a dense
//    liquid-like frame (32000 jittered fcc sites at density 0.8), all runs at once vs each
//    alone (the median of R repeats).
// Each line also says whether every run's labels were identical both ways. Prints one JSON line
// per measurement: seconds together and alone, and their ratio.

#include "algorithms/ClusterAnalysis.h"
#include "algorithms/ClusterRunRequest.h"
#include "algorithms/FrameLabelling.h"
#include "bench/BenchSupport.h"
#include "model/data/Error.h"
#include "model/io/FrameMemoryPolicy.h"

#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace coalesce;

constexpr char kSynopsis[] = "coalesce_bench_sweep FILE [--sweep SPEC] [--frames N] [--repeats R]";

void report(const char* what, const std::string& source, std::size_t runs, double together,
            double alone, bool identical) {
    std::printf("{\"measure\": \"%s\", \"source\": \"%s\", \"runs\": %zu, \"together_s\": %.4f, "
                "\"alone_s\": %.4f, \"ratio\": %.2f, \"identical\": %s}\n",
                what, source.c_str(), runs, together, alone, alone / together,
                identical ? "true" : "false");
    std::fflush(stdout);
}

// Whole analyses: the runs in one ClusterAnalysis::run against one call per run.
void timeAnalysis(const model::Trajectory& trajectory,
                  const std::vector<algorithms::ClusterRunRequest>& requests) {
    model::ProgressToken progress;
    const algorithms::ClusterAnalysisOptions options;
    auto start = std::chrono::steady_clock::now();
    const auto together =
        algorithms::ClusterAnalysis::run(trajectory, trajectory.types, requests, options, progress);
    const double togetherSeconds = bench::secondsSince(start);
    bool identical = true;
    start = std::chrono::steady_clock::now();
    for (std::size_t r = 0; r < requests.size(); ++r) {
        const auto alone = algorithms::ClusterAnalysis::run(trajectory, trajectory.types,
                                                            {requests[r]}, options, progress);
        for (std::size_t f = 0; f < trajectory.frameCount(); ++f)
            identical = identical && alone.front()->labels().frame(f).labels.labels() ==
                                         together[r]->labels().frame(f).labels.labels();
    }
    report("analysis", trajectory.path, requests.size(), togetherSeconds,
           bench::secondsSince(start), identical);
}

// labelWithEach over `frames`: every use at once against each alone, the median of `repeats`.
void timeLabelling(const std::vector<std::shared_ptr<const model::ParticleFrame>>& frames,
                   const model::ParticleTypes& types,
                   const std::vector<algorithms::CriterionUse>& uses, unsigned repeats,
                   const std::string& source) {
    model::ProgressToken progress;
    std::vector<double> together, alone;
    bool identical = true;
    for (unsigned repeat = 0; repeat <= repeats; ++repeat) {
        double sharedSeconds = 0.0, aloneSeconds = 0.0;
        for (const auto& frame : frames) {
            auto start = std::chrono::steady_clock::now();
            const auto shared = algorithms::labelWithEach(*frame, types, uses, progress, source);
            sharedSeconds += bench::secondsSince(start);
            for (std::size_t u = 0; u < uses.size(); ++u) {
                start = std::chrono::steady_clock::now();
                const auto own =
                    algorithms::labelWithEach(*frame, types, {&uses[u], 1}, progress, source);
                aloneSeconds += bench::secondsSince(start);
                identical = identical && own.front().labels() == shared[u].labels();
            }
        }
        if (repeat > 0) { // the first warms caches and the allocator
            together.push_back(sharedSeconds);
            alone.push_back(aloneSeconds);
        }
    }
    report("labelling", source, uses.size(), bench::median(together), bench::median(alone),
           identical);
}

// Jittered fcc sites at density 0.8 in a periodic cube: a liquid, where every particle has
// about a dozen neighbours within 1.5.
std::shared_ptr<const model::ParticleFrame> denseFrame() {
    constexpr int cells = 20; // 4 sites each: 32000 particles
    const double a = std::cbrt(4.0 / 0.8);
    auto frame = std::make_shared<model::ParticleFrame>();
    frame->box = model::Box::orthogonal({0, 0, 0}, glm::dvec3(cells * a), {true, true, true});
    std::mt19937 rng(7);
    std::normal_distribution<double> jitter(0.0, 0.08 * a);
    const glm::dvec3 sites[4]{{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    for (int x = 0; x < cells; ++x)
        for (int y = 0; y < cells; ++y)
            for (int z = 0; z < cells; ++z)
                for (const glm::dvec3& site : sites) {
                    const glm::dvec3 p = (glm::dvec3(x, y, z) + site) * a +
                                         glm::dvec3(jitter(rng), jitter(rng), jitter(rng));
                    frame->positions.push_back(frame->box.wrap(p));
                    frame->ids.push_back(std::int64_t(frame->ids.size()) + 1);
                }
    frame->typeIndices.assign(frame->positions.size(), 0);
    frame->typeNames = {"1"};
    return frame;
}

} // namespace

int main(int argc, char** argv) {
    model::io::reuseFreedFrameMemory();
    std::string path, sweep = "geometric:cutoff=1.3:1.7:0.05,neighbours=3:5";
    unsigned frameCount = 20, repeats = 3;
    if (!bench::parseArguments(argc, argv, path,
                               {{"--sweep", bench::into(sweep)},
                                {"--frames", bench::into(frameCount)},
                                {"--repeats", bench::into(repeats)}}) ||
        path.empty() || repeats == 0)
        return bench::usage(kSynopsis);
    const bench::ScratchDirectory cache("coalesce_bench_sweep");
    try {
        const std::vector<algorithms::ClusterRunRequest> requests =
            algorithms::ClusterRunRequest::expand(sweep);
        std::vector<algorithms::CriterionUse> uses;
        for (const auto& request : requests)
            uses.push_back({request.criterion, &request.values});
        model::ProgressToken progress;
        const model::Trajectory trajectory = bench::openCold(path, cache, progress);

        std::vector<std::shared_ptr<const model::ParticleFrame>> frames;
        for (std::size_t f = 0; f < std::min<std::size_t>(frameCount, trajectory.frameCount()); ++f)
            frames.push_back(trajectory.frames->readFrame(f));
        timeLabelling(frames, trajectory.types, uses, repeats, path);
        model::ParticleTypes oneType;
        oneType.ensure("1");
        timeLabelling({denseFrame()}, oneType, uses, repeats, "dense fcc, 32000 particles");
        timeAnalysis(trajectory, requests);
    } catch (const std::exception& error) {
        std::fprintf(stderr, "coalesce_bench_sweep: %s\n", error.what());
        return 1;
    }
    return 0;
}
