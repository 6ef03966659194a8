#include "app/AnalyzeCommand.h"

#include "algorithms/ClusterAnalysis.h"
#include "algorithms/FlowGroupFilter.h"
#include "app/CliSupport.h"
#include "model/data/Error.h"
#include "model/io/ClusterRunCsvWriter.h"
#include "model/io/ClusterRunFile.h"
#include "model/io/TrajectoryOpener.h"

#include <charconv>
#include <filesystem>
#include <iostream>

namespace coalesce::app {
namespace {

constexpr const char* kUsage =
    "usage: coalesce analyze TRAJ --criterion KIND:KEY=VALUE,... [--criterion ...] --out DIR\n"
    "                        [--observables KEY=VALUE,...] [--flow-filter KEY=VALUE,...]\n"
    "                        [--threads N]\n"
    "  writes DIR/NAME/ per run (NAME from name=, default the kind): labels.csv, clusters.csv,\n"
    "  tracks.csv, events.csv, flowgroups.csv, track_flows.csv, observables.csv,\n"
    "  size_distribution.csv, growth.csv and results.coalesce-run.\n"
    "  `coalesce help criteria` lists every criterion and parameter.\n";

constexpr const char* kResultsFileName = "results.coalesce-run";

struct AnalyzeArguments {
    std::string trajectory;
    std::vector<std::string> criteria;
    std::string out;
    std::string observables;
    std::string flowFilter;
    unsigned threads = 0;
};

// nullopt after printing the usage: a usage error, not a data error.
std::optional<AnalyzeArguments> parseArguments(const std::vector<std::string>& arguments) {
    AnalyzeArguments parsed;
    std::vector<std::string> files;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& a = arguments[i];
        const bool hasValue = i + 1 < arguments.size();
        if (a == "--criterion" && hasValue)
            parsed.criteria.push_back(arguments[++i]);
        else if (a == "--out" && hasValue)
            parsed.out = arguments[++i];
        else if (a == "--observables" && hasValue)
            parsed.observables = arguments[++i];
        else if (a == "--flow-filter" && hasValue)
            parsed.flowFilter = arguments[++i];
        else if (a == "--threads" && hasValue) {
            const std::string& v = arguments[++i];
            const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), parsed.threads);
            if (ec != std::errc() || end != v.data() + v.size() || parsed.threads > 1024)
                throw model::Error("--threads expects a number of threads from 0 (one per core) "
                                   "to 1024",
                                   model::ErrorContext::inFile({}, "--threads", v));
        } else if (a.starts_with("-")) {
            std::cerr << "coalesce analyze: unknown option or missing value: " << a << "\n\n"
                      << kUsage;
            return std::nullopt;
        } else
            files.push_back(a);
    }
    if (files.size() != 1 || parsed.criteria.empty() || parsed.out.empty()) {
        std::cerr << kUsage;
        return std::nullopt;
    }
    parsed.trajectory = files.front();
    return parsed;
}

void printSummary(const model::ClusterRun& run, const std::string& folder) {
    std::uint32_t largest = 0;
    for (const auto& frame : run.observables().frames())
        largest = std::max(largest, frame.largestCluster);
    std::cout << run.info().name << " (" << run.info().title << "): " << run.frameCount()
              << " frames, " << run.tracks().trackCount() << " tracks, "
              << run.flowGroups().groups().size() << " flow groups, largest cluster " << largest;
    const model::NucleationRate& rate = run.observables().nucleationRate();
    if (rate.found)
        std::cout << ", nucleation rate " << rate.rate << " " << rate.unit << " (frames "
                  << rate.firstFrame << "-" << rate.lastFrame << ")";
    const model::CriticalSize& critical = run.observables().criticalSize();
    if (critical.found)
        std::cout << ", critical size " << critical.size;
    std::cout << "\n  -> " << folder << "\n";
}

} // namespace

int runAnalyzeCommand(const std::vector<std::string>& arguments) {
    const std::optional<AnalyzeArguments> parsed = parseArguments(arguments);
    if (!parsed)
        return kExitUsage;
    // Every spec and parameter is checked before the (long) work starts.
    std::vector<algorithms::ClusterRunRequest> requests;
    for (const std::string& spec : parsed->criteria)
        requests.push_back(algorithms::ClusterRunRequest::parse(spec));
    const algorithms::FlowGroupFilter filter(model::parseParameters(
        algorithms::FlowGroupFilter::parameters(), parsed->flowFilter, "flow-filter"));
    algorithms::ClusterAnalysisOptions options{parsed->observables, parsed->threads};

    model::Trajectory trajectory;
    runWithProgress("indexing " + parsed->trajectory, [&](model::ProgressToken& token) {
        trajectory = model::io::openTrajectory(parsed->trajectory, token);
    });
    for (const auto& warning : trajectory.warnings)
        std::cerr << "warning: " << warning << '\n';

    std::vector<std::shared_ptr<const model::ClusterRun>> runs;
    runWithProgress("clustering", [&](model::ProgressToken& token) {
        runs = algorithms::ClusterAnalysis::run(trajectory, trajectory.types, requests, options,
                                                token);
    });

    for (const auto& run : runs) {
        const std::filesystem::path folder = std::filesystem::path(parsed->out) / run->info().name;
        std::error_code error;
        std::filesystem::create_directories(folder, error);
        if (error)
            throw model::Error("cannot create the output folder: " + error.message(),
                               model::ErrorContext::inFile(folder.string()));
        runWithProgress("writing " + folder.string(), [&](model::ProgressToken& token) {
            model::io::writeClusterRunCsv(
                *run, folder.string(),
                [&filter](const model::FlowGroup& group) { return filter.keeps(group); }, token);
        });
        model::io::writeClusterRunFile(
            *run, model::io::stampOf(parsed->trajectory, trajectory.frameCount()),
            (folder / kResultsFileName).string());
        printSummary(*run, folder.string());
    }
    return kExitOk;
}

} // namespace coalesce::app
