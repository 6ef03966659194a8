#include "app/CompareCommand.h"

#include "algorithms/PartitionComparison.h"
#include "app/CliSupport.h"
#include "app/RenderSession.h"
#include "model/data/ClusterRun.h"
#include "model/data/Error.h"
#include "model/io/AtomicFileWriter.h"
#include "model/io/ClusterRunFile.h"
#include "model/io/SessionFile.h"
#include "model/io/TrajectoryOpener.h"

#include <array>
#include <charconv>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace coalesce::app {

const char kCompareUsage[] =
    "usage: coalesce compare SESSION_OR_DIR --runs A,B --out DIR\n"
    "  compares two cluster runs of one trajectory frame by frame: from a session\n"
    "  (*.coalesce-session; runs computed again where their results are missing) or an\n"
    "  `coalesce analyze` output folder (DIR/A/results.coalesce-run, DIR/B/...). Over each\n"
    "  frame's particles, every vapour particle its own cluster, writes DIR/frames.csv\n"
    "  (frame,timestep,clusters_a,clusters_b,largest_a,largest_b,ari: the frames of A whose\n"
    "  timestep B has, ari the adjusted Rand index) and DIR/matches.csv\n"
    "  (frame,cluster_a,cluster_b,shared,jaccard: every pair of clusters sharing particles).\n";

namespace {

struct CompareOptions {
    std::string input;
    std::array<std::string, 2> runs;
    std::string out;
};

CompareOptions parseOptions(const std::vector<std::string>& arguments) {
    CompareOptions options;
    std::vector<std::string> inputs;
    std::string runs;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& a = arguments[i];
        const bool hasValue = i + 1 < arguments.size();
        if (a == "--runs" && hasValue)
            runs = arguments[++i];
        else if (a == "--out" && hasValue)
            options.out = arguments[++i];
        else if (a.starts_with("-"))
            throw model::Error("unknown option or missing value: " + a + "\n\n" + kCompareUsage);
        else
            inputs.push_back(a);
    }
    if (inputs.size() != 1 || runs.empty() || options.out.empty())
        throw model::Error(std::string("needs one session or folder, --runs and --out\n\n") +
                           kCompareUsage);
    options.input = inputs.front();
    const std::size_t comma = runs.find(',');
    if (comma == std::string::npos || comma == 0 || comma + 1 == runs.size() ||
        runs.find(',', comma + 1) != std::string::npos)
        throw model::Error("--runs expects two run names, A,B",
                           model::ErrorContext::inFile({}, "--runs", runs));
    options.runs = {runs.substr(0, comma), runs.substr(comma + 1)};
    return options;
}

using Runs = std::array<std::shared_ptr<const model::ClusterRun>, 2>;

Runs runsOfSession(const CompareOptions& options) {
    const RenderedSession session = readRenderedSession(options.input);
    std::optional<model::Trajectory> trajectory;
    const auto open = [&]() -> const model::Trajectory& {
        if (!trajectory)
            runWithProgress(
                "indexing " + session.dataSet.trajectory.path, [&](model::ProgressToken& token) {
                    trajectory = model::io::openTrajectory(session.dataSet.trajectory.path, token);
                });
        return *trajectory;
    };
    Runs runs;
    for (std::size_t k = 0; k < 2; ++k) {
        runs[k] = runNamed(session, options.runs[k], open);
        if (!runs[k])
            throw model::Error("has no run named '" + options.runs[k] + "'",
                               model::ErrorContext::inFile(options.input, "--runs"));
    }
    return runs;
}

// An `analyze --out` folder: DIR/NAME/results.coalesce-run per run.
Runs runsOfFolder(const CompareOptions& options) {
    Runs runs;
    for (std::size_t k = 0; k < 2; ++k) {
        const std::string path =
            (std::filesystem::path(options.input) / options.runs[k] / "results.coalesce-run")
                .string();
        std::error_code error;
        if (!std::filesystem::exists(path, error))
            throw model::Error("has no results of run '" + options.runs[k] + "'",
                               model::ErrorContext::inFile(path));
        runs[k] = model::io::readClusterRunFile(path).run;
        if (runs[k]->info().name != options.runs[k])
            throw model::Error("holds the run '" + runs[k]->info().name + "', not '" +
                                   options.runs[k] + "'",
                               model::ErrorContext::inFile(path));
    }
    return runs;
}

Runs loadRuns(const CompareOptions& options) {
    if (options.input.ends_with(model::io::kSessionFileSuffix))
        return runsOfSession(options);
    std::error_code error;
    if (std::filesystem::is_directory(options.input, error))
        return runsOfFolder(options);
    throw model::Error("is neither a session (*.coalesce-session) nor an analyze output folder",
                       model::ErrorContext::inFile(options.input));
}

// A CSV file written whole or not at all (model/io/AtomicFileWriter.h).
class CsvOutput {
public:
    CsvOutput(const std::string& path, const std::string& header) : writer_(path) {
        text_ = header + '\n';
    }
    template <typename... Fields> void row(const Fields&... fields) {
        bool first = true;
        ((text_ += first ? "" : ",", first = false, append(fields)), ...);
        text_ += '\n';
        if (text_.size() > (1u << 20))
            flush();
    }
    void commit() {
        flush();
        writer_.commit();
    }

private:
    void append(double value) {
        char buffer[32];
        const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
        text_.append(buffer, end);
    }
    template <typename Integer> void append(Integer value) { text_ += std::to_string(value); }
    void flush() {
        writer_.append(text_.data(), text_.size());
        text_.clear();
    }

    model::io::AtomicFileWriter writer_;
    std::string text_;
};

int compareRuns(const CompareOptions& options) {
    const Runs runs = loadRuns(options);
    const model::ClusterRun& a = *runs[0];
    const model::ClusterRun& b = *runs[1];
    std::error_code error;
    std::filesystem::create_directories(options.out, error);
    if (error)
        throw model::Error("cannot be created: " + error.message(),
                           model::ErrorContext::inFile(options.out, "--out"));
    const std::filesystem::path out(options.out);
    CsvOutput frames((out / "frames.csv").string(),
                     "frame,timestep,clusters_a,clusters_b,largest_a,largest_b,ari");
    CsvOutput matches((out / "matches.csv").string(), "frame,cluster_a,cluster_b,shared,jaccard");
    runWithProgress("comparing " + options.runs[0] + " with " + options.runs[1],
                    [&](model::ProgressToken& token) {
                        token.setTotal(a.frameCount());
                        for (std::size_t f = 0; f < a.frameCount(); ++f) {
                            token.throwIfCancelled();
                            const std::int64_t timestep = a.timesteps()[f];
                            if (const auto g = b.frameOfTimestep(timestep)) {
                                const auto frameA = a.labels().frame(f);
                                const auto frameB = b.labels().frame(*g);
                                const algorithms::PartitionComparison c =
                                    algorithms::comparePartitions(
                                        {*frameA.ids, frameA.labels.labels()},
                                        {*frameB.ids, frameB.labels.labels()});
                                frames.row(f, timestep, c.clustersA, c.clustersB, c.largestA,
                                           c.largestB, c.adjustedRandIndex);
                                for (const algorithms::ClusterMatch& m : c.matches)
                                    matches.row(f, m.clusterA, m.clusterB, m.shared, m.jaccard);
                            }
                            token.setDone(f + 1);
                        }
                    });
    frames.commit();
    matches.commit();
    return kExitOk;
}

} // namespace

int runCompareCommand(const std::vector<std::string>& arguments) {
    return runParsed("compare", arguments, &parseOptions, &compareRuns);
}

} // namespace coalesce::app
