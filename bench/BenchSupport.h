#pragma once
// What the benchmark programs share: their `FILE [--option VALUE]...` command line, wall and
// CPU clocks, the median of repeats, and a trajectory opened cold in a scratch directory of its
// own. Single-threaded use from main(); times are in the unit their name says.

#include "model/io/TrajectoryOpener.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <string>
#include <unistd.h>
#include <vector>

namespace coalesce::bench {

// One `--name VALUE` option: `store` takes the value (and may throw on a malformed one).
struct Option {
    const char* name;
    std::function<void(const char*)> store;
};

inline std::function<void(const char*)> into(std::string& target) {
    return [&target](const char* value) { target = value; };
}

inline std::function<void(const char*)> into(unsigned& target) {
    return [&target](const char* value) { target = static_cast<unsigned>(std::stoul(value)); };
}

// Reads `FILE` and the options after argv[0]; false on an unknown option, an option without
// its value, or a second file, where the caller prints its usage.
inline bool parseArguments(int argc, char** argv, std::string& path,
                           std::initializer_list<Option> options) {
    for (int i = 1; i < argc; ++i) {
        const auto option = std::find_if(options.begin(), options.end(), [&](const Option& o) {
            return std::strcmp(argv[i], o.name) == 0;
        });
        if (option != options.end() && i + 1 < argc)
            option->store(argv[++i]);
        else if (option == options.end() && path.empty() && argv[i][0] != '-')
            path = argv[i];
        else
            return false;
    }
    return true;
}

// Prints "usage: SYNOPSIS" to stderr; the exit status of a program called wrongly.
inline int usage(const char* synopsis) {
    std::fprintf(stderr, "usage: %s\n", synopsis);
    return 2;
}

inline double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

inline double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return 1e3 * secondsSince(start);
}

// Process CPU time, all threads: beside the wall time it shows how much a busy machine took.
inline double cpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

inline double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t half = values.size() / 2;
    return values.size() % 2 == 1 ? values[half] : 0.5 * (values[half - 1] + values[half]);
}

// A directory under the system's temporary directory, named after the tool and the process,
// removed with everything in it when the object goes.
class ScratchDirectory {
public:
    explicit ScratchDirectory(const std::string& tool)
        : path_(std::filesystem::temp_directory_path() / (tool + "." + std::to_string(getpid()))) {}
    ~ScratchDirectory() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    ScratchDirectory(const ScratchDirectory&) = delete;
    ScratchDirectory& operator=(const ScratchDirectory&) = delete;

    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

// Opens `path` with its index and inflated copy in `scratch` and no index cache, so that every
// run of a benchmark starts from the same cold state.
inline model::Trajectory openCold(const std::string& path, const ScratchDirectory& scratch,
                                  model::ProgressToken& progress) {
    model::io::OpenOptions options;
    options.cacheDirectory = scratch.path();
    options.useIndexCache = false;
    return model::io::openTrajectory(path, progress, options);
}

} // namespace coalesce::bench
