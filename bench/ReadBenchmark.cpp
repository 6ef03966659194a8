// coalesce_bench_read FILE [--threads N] [--chunk-threads M] [--format KEY]
// Times what a user waits for when reading a trajectory (a LAMMPS dump unless --format
// names another registered format, e.g. mmpld or coalesce-cache): the index scan, then every frame
// parsed into ParticleFrames (positions, velocities, ...), N frames at a time, each frame's
// atom lines split over M threads. Prints one JSON line; mb_per_s counts both phases, the
// same span the peer tools' t_read covers (open -> all frames in memory).

#include "bench/BenchSupport.h"
#include "model/data/Error.h"
#include "model/io/FormatRegistry.h"
#include "model/io/FrameMemoryPolicy.h"
#include "model/io/IndexedFrameSource.h"
#include "model/io/LammpsDumpFormat.h"
#include "model/io/ParallelFrameReader.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

namespace {

using namespace coalesce::model;
namespace bench = coalesce::bench;

double positionSum(const ParticleFrame& frame) {
    double sum = 0.0;
    for (const auto& p : frame.positions)
        sum += p.x + p.y + p.z;
    return sum;
}

constexpr char kSynopsis[] =
    "coalesce_bench_read FILE [--threads N] [--chunk-threads M] [--format KEY]";

} // namespace

int main(int argc, char** argv) {
    // As the application does (app/main.cpp), so the figures are the application's.
    coalesce::model::io::reuseFreedFrameMemory();
    std::string path;
    unsigned threads = 1;
    unsigned chunkThreads = 1;
    std::string formatKey;
    if (!bench::parseArguments(argc, argv, path,
                               {{"--threads", bench::into(threads)},
                                {"--chunk-threads", bench::into(chunkThreads)},
                                {"--format", bench::into(formatKey)}}) ||
        path.empty() || threads == 0 || chunkThreads == 0)
        return bench::usage(kSynopsis);

    try {
        const auto start = std::chrono::steady_clock::now();
        const double cpuStart = bench::cpuSeconds();
        auto file = std::make_shared<const io::RandomAccessFile>(path);
        const io::LammpsDumpFormat lammps(io::LammpsDumpFormat::Options{chunkThreads});
        const io::TrajectoryFormat* format =
            formatKey.empty() ? &lammps : io::formatByKey(formatKey);
        if (format == nullptr)
            throw Error("no such format key", ErrorContext::inFile(path, "--format", formatKey));
        io::FrameIndex index;
        ProgressToken progress;
        format->index(*file, path, index, progress);
        const double tIndex = bench::secondsSince(start);

        const io::IndexedFrameSource source(file, path, index, *format);
        io::ParallelFrameReader reader(source, io::ParallelFrameReader::Options{threads});
        std::size_t atoms = 0;
        bool velocities = true;
        double sumFirst = 0.0, sumLast = 0.0;
        const auto readStart = std::chrono::steady_clock::now();
        reader.run(progress, [&](std::size_t i, std::shared_ptr<const ParticleFrame> frame) {
            atoms += frame->size();
            velocities = velocities && frame->hasVelocities();
            if (i == 0)
                sumFirst = positionSum(*frame);
            if (i + 1 == source.frameCount())
                sumLast = positionSum(*frame);
        });
        const double tRead = bench::secondsSince(readStart);
        const double tCpu = bench::cpuSeconds() - cpuStart;
        const double bytes = static_cast<double>(file->size());
        std::printf("{\"tool\": \"coalesce\", \"threads\": %u, "
                    "\"chunk_threads\": %u, \"frames\": %zu, \"atoms\": %zu, \"has_vel\": %s, "
                    "\"bytes\": %.0f, \"t_index\": %.4f, \"t_read\": %.4f, \"t_total\": %.4f, "
                    "\"t_cpu\": %.4f, \"mb_per_s\": %.1f, \"sum_pos_first\": %.6f, "
                    "\"sum_pos_last\": %.6f%s}\n",
                    threads, chunkThreads, source.frameCount(), atoms,
                    velocities ? "true" : "false", bytes, tIndex, tRead, tIndex + tRead, tCpu,
                    bytes / 1e6 / (tIndex + tRead), sumFirst, sumLast,
                    index.trailingProblem ? ", \"warning\": \"truncated last frame\"" : "");
        return 0;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "coalesce_bench_read: %s\n", error.what());
        return 1;
    }
}
