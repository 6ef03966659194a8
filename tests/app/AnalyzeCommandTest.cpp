// `coalesce analyze` and `coalesce help criteria` run as a user or a script would: the
// output folders and CSV contracts, labels identical to the independent references, errors
// that list what is valid, and Ctrl-C.
#include "model/io/SessionFile.h"
#include "tests/algorithms/ReferencePartitions.h"
#include "tests/support/CoalesceProcess.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>
#include <map>
#include <sstream>

using namespace coalesce;

namespace {

const QString kDemo = QStringLiteral(COALESCE_TEST_DATA_DIR "/dev-small/traj.dump.gz");
const std::string kData = COALESCE_TEST_DATA_DIR "/dev-small/";

std::vector<std::string> readLines(const QString& path) {
    std::ifstream in(path.toStdString());
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    return lines;
}

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream in(line);
    for (std::string field; std::getline(in, field, ',');)
        fields.push_back(field);
    if (!line.empty() && line.back() == ',')
        fields.emplace_back();
    return fields;
}

// Per frame, labels.csv's (ids, clusters) in file order; checks the order on the way.
struct FrameRows {
    std::vector<std::int64_t> ids;
    std::vector<std::int64_t> clusters;
};
std::vector<FrameRows> readLabels(const QString& path) {
    const std::vector<std::string> lines = readLines(path);
    EXPECT_FALSE(lines.empty());
    EXPECT_EQ(lines.front(), "frame,timestep,id,cluster");
    std::vector<FrameRows> frames;
    for (std::size_t k = 1; k < lines.size(); ++k) {
        const auto fields = split(lines[k]);
        EXPECT_EQ(fields.size(), 4u) << lines[k];
        const std::size_t frame = std::stoul(fields[0]);
        EXPECT_TRUE(frame == frames.size() || frame + 1 == frames.size()) << lines[k];
        if (frame == frames.size())
            frames.emplace_back();
        FrameRows& rows = frames.back();
        const std::int64_t id = std::stoll(fields[2]);
        EXPECT_TRUE(rows.ids.empty() || rows.ids.back() < id) << "not sorted by id: " << lines[k];
        rows.ids.push_back(id);
        rows.clusters.push_back(std::stoll(fields[3]));
        EXPECT_GE(rows.clusters.back(), 0);
    }
    return frames;
}

std::size_t identicalFrames(const std::vector<FrameRows>& ours,
                            const std::vector<algorithms::test::FrameLabels>& reference) {
    EXPECT_EQ(ours.size(), reference.size());
    std::size_t identical = 0;
    for (std::size_t f = 0; f < ours.size() && f < reference.size(); ++f) {
        const std::string difference =
            algorithms::test::comparePartitions(ours[f].ids, ours[f].clusters, reference[f]);
        EXPECT_EQ(difference, "") << "frame " << f;
        identical += difference.empty();
    }
    return identical;
}

// The three criteria, as the references computed them, in folders distance, tw and hill.
const QStringList kThreeRuns = {"--criterion", "distance:cutoff=1.5",
                                "--criterion", "geometric:cutoff=1.5,neighbours=4,name=tw",
                                "--criterion", "hill:epsilon=1,sigma=1,mass=1,rc=2.5"};

// Every frame of the three runs' labels.csv under `out` equals its reference.
void expectReferenceLabels(const QTemporaryDir& out) {
    EXPECT_EQ(identicalFrames(
                  readLabels(out.filePath("distance/labels.csv")),
                  algorithms::test::readDumpLabels(kData + "ref_lammps.dump.gz", "c_clu_dist")),
              101u);
    EXPECT_EQ(
        identicalFrames(readLabels(out.filePath("tw/labels.csv")),
                        algorithms::test::readDumpLabels(kData + "ref_lammps.dump.gz", "c_clu_tw")),
        101u);
    EXPECT_EQ(identicalFrames(readLabels(out.filePath("hill/labels.csv")),
                              algorithms::test::readCsvLabels(kData + "ref_hill.csv.gz")),
              101u);
}

class AnalyzeCommand : public ::testing::Test {
protected:
    QTemporaryDir cache;
    QTemporaryDir out;
    tests::ProcessResult run(const QStringList& arguments) {
        return tests::runCoalesce(arguments, cache.path());
    }
    std::string errorOf(const QStringList& arguments) {
        const tests::ProcessResult r = run(arguments);
        EXPECT_EQ(r.exitCode, 1) << r.err.toStdString();
        return r.err.toStdString();
    }
};

} // namespace

TEST_F(AnalyzeCommand, ThreeCriteriaWriteOneFolderEachWithLabelsIdenticalToTheReferences) {
    const tests::ProcessResult r =
        run(QStringList{"analyze", kDemo} + kThreeRuns + QStringList{"--out", out.path()});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("clustering: done")) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains("tw (geometric d=1.5 n≥4): 101 frames")) << r.out.toStdString();
    for (const char* run : {"distance", "tw", "hill"})
        for (const char* file :
             {"labels.csv", "clusters.csv", "tracks.csv", "events.csv", "flowgroups.csv",
              "track_flows.csv", "observables.csv", "size_distribution.csv", "growth.csv",
              "mfpt.csv", "observables_summary.csv", "artefacts.csv", "results.coalesce-run"})
            EXPECT_TRUE(QFile::exists(out.filePath(QString("%1/%2").arg(run, file))))
                << run << "/" << file;

    const auto distance = readLabels(out.filePath("distance/labels.csv"));
    ASSERT_EQ(distance.size(), 101u);
    EXPECT_EQ(distance.front().ids.size(), 4096u);
    expectReferenceLabels(out);
}

// Labels only: one streaming pass with no tracks or geometry, the same labels as the full run.
TEST_F(AnalyzeCommand, LabelsOnlyStreamsTheReferenceLabelsAndWritesNothingElse) {
    const tests::ProcessResult r = run(QStringList{"analyze", kDemo} + kThreeRuns +
                                       QStringList{"--tables", "labels", "--out", out.path()});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains("tw (geometric d=1.5 n≥4): 101 frames labelled, largest cluster"))
        << r.out.toStdString();
    for (const char* run : {"distance", "tw", "hill"})
        EXPECT_EQ(QDir(out.filePath(run)).entryList(QDir::Files), QStringList{"labels.csv"}) << run;
    expectReferenceLabels(out);

    // Byte for byte what the full analysis writes.
    QTemporaryDir full;
    ASSERT_EQ(run({"analyze", kDemo, "--criterion", "hill:epsilon=1,sigma=1,mass=1,rc=2.5", "--out",
                   full.path()})
                  .exitCode,
              0);
    EXPECT_EQ(readLines(full.filePath("hill/labels.csv")),
              readLines(out.filePath("hill/labels.csv")));
}

TEST_F(AnalyzeCommand, ClusterTableAgreesWithTheLabelsAndTracks) {
    ASSERT_EQ(run({"analyze", kDemo, "--criterion", "geometric", "--out", out.path()}).exitCode, 0);
    const auto labels = readLabels(out.filePath("geometric/labels.csv"));
    // Sizes per (frame, cluster) counted from labels.csv.
    std::map<std::pair<std::size_t, std::int64_t>, std::size_t> counted;
    for (std::size_t f = 0; f < labels.size(); ++f)
        for (const std::int64_t c : labels[f].clusters)
            if (c != 0)
                ++counted[{f, c}];
    const auto clusters = readLines(out.filePath("geometric/clusters.csv"));
    ASSERT_FALSE(clusters.empty());
    EXPECT_TRUE(clusters.front().starts_with("frame,timestep,cluster,track,size,growth,mass,"
                                             "centre_x,centre_y,centre_z"));
    EXPECT_EQ(clusters.size() - 1, counted.size());
    std::map<std::string, std::size_t> trackSize; // "track@frame" → size, for growth
    for (std::size_t k = 1; k < clusters.size(); ++k) {
        const auto fields = split(clusters[k]);
        ASSERT_EQ(fields.size(), 23u) << clusters[k];
        const std::size_t frame = std::stoul(fields[0]), size = std::stoul(fields[4]);
        EXPECT_EQ(size, (counted[{frame, std::stoll(fields[2])}])) << clusters[k];
        trackSize[fields[3] + "@" + std::to_string(frame)] = size;
        if (!fields[5].empty()) {
            const std::size_t before = trackSize.at(fields[3] + "@" + std::to_string(frame - 1));
            EXPECT_EQ(std::stoll(fields[5]), std::int64_t(size) - std::int64_t(before));
        }
    }
    const auto events = readLines(out.filePath("geometric/events.csv"));
    EXPECT_EQ(events.front(), "frame,timestep,event,from_tracks,to_tracks");
    std::map<std::string, int> kinds;
    for (std::size_t k = 1; k < events.size(); ++k)
        ++kinds[split(events[k])[2]];
    for (const char* kind : {"birth", "death", "continuation", "merge", "split"})
        EXPECT_GT(kinds[kind], 0) << kind;
    EXPECT_EQ(readLines(out.filePath("geometric/observables.csv")).size(), 102u);
}

TEST_F(AnalyzeCommand, HelpCriteriaListsEveryParameterFromItsDeclaration) {
    const tests::ProcessResult r = run({"help", "criteria"});
    EXPECT_EQ(r.exitCode, 0);
    for (const char* text :
         {"distance - Distance (Stillinger)", "geometric - Geometric", "hill - Energy (Hill)",
          "cutoff (number in (0, inf), length, default 1.5)", "neighbours", "epsilon", "sigma",
          "rc", "shift", "mass", "min_size", "molecules", "name", "n_threshold", "min_count"})
        EXPECT_TRUE(r.out.contains(text)) << text << "\n" << r.out.toStdString();
}

TEST_F(AnalyzeCommand, BadCriteriaAndParametersAreRefusedListingTheValidOnes) {
    EXPECT_NE(errorOf({"analyze", kDemo, "--criterion", "voronoi", "--out", out.path()})
                  .find("known criteria: distance, geometric, hill"),
              std::string::npos);
    const std::string key =
        errorOf({"analyze", kDemo, "--criterion", "geometric:cut=1", "--out", out.path()});
    EXPECT_NE(key.find("unknown parameter 'cut'; valid keys: cutoff"), std::string::npos) << key;
    EXPECT_NE(errorOf({"analyze", kDemo, "--criterion", "distance:cutoff=0", "--out", out.path()})
                  .find("outside its range (0, inf)"),
              std::string::npos);
    // Two per-type values for a one-type trajectory.
    EXPECT_NE(errorOf({"analyze", kDemo, "--criterion", "hill:epsilon=1/0.7", "--out", out.path()})
                  .find("lists 2 values but the trajectory has 1 particle types"),
              std::string::npos);
    EXPECT_NE(errorOf({"analyze", kDemo, "--criterion", "distance:cutoff=30", "--out", out.path()})
                  .find("exceeds half the periodic box height"),
              std::string::npos);
    // The same, found while the labels stream into their table: folder and table go again.
    EXPECT_NE(errorOf({"analyze", kDemo, "--criterion", "distance:cutoff=30", "--tables", "labels",
                       "--out", out.filePath("new/deeper")})
                  .find("exceeds half the periodic box height"),
              std::string::npos);
    EXPECT_NE(errorOf({"analyze", "/no/such.dump", "--criterion", "distance", "--out", out.path()})
                  .find("/no/such.dump"),
              std::string::npos);
    EXPECT_EQ(run({"analyze", kDemo, "--criterion", "distance"}).exitCode, 2); // no --out
    EXPECT_EQ(run({"analyze", kDemo, "--out", out.path()}).exitCode, 2);       // no criterion
    EXPECT_TRUE(QDir(out.path()).isEmpty()) << "a failed run left files behind";
}

TEST_F(AnalyzeCommand, CtrlCCancelsWithExitCode130AndLeavesNoPartialTable) {
    QProcess process;
    tests::startCoalesce(process,
                         {"analyze", kDemo, "--criterion", "hill", "--criterion",
                          "geometric:name=g1", "--criterion", "geometric:cutoff=1.4,name=g2",
                          "--out", out.path(), "--threads", "1"},
                         cache.path());
    ASSERT_TRUE(process.waitForStarted());
    // Interrupt once the clustering job runs (its first progress line).
    QByteArray err;
    while (!err.contains("clustering:") && process.state() == QProcess::Running) {
        process.waitForReadyRead(100);
        err += process.readAllStandardError();
    }
    ASSERT_TRUE(err.contains("clustering:")) << err.toStdString();
    ::kill(pid_t(process.processId()), SIGINT);
    ASSERT_TRUE(process.waitForFinished(60000));
    EXPECT_EQ(process.exitCode(), 130) << (err + process.readAllStandardError()).toStdString();
    EXPECT_FALSE(QFile::exists(out.filePath("hill/labels.csv")));
}

TEST_F(AnalyzeCommand, TablesOptionWritesOnlyTheChosenGroups) {
    const tests::ProcessResult r = run({"analyze", kDemo, "--criterion", "geometric", "--out",
                                        out.path(), "--tables", "labels,observables"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    QStringList files = QDir(out.filePath("geometric")).entryList(QDir::Files);
    files.sort();
    EXPECT_EQ(files, QStringList({"growth.csv", "labels.csv", "mfpt.csv", "observables.csv",
                                  "observables_summary.csv", "size_distribution.csv"}));
    const std::string error = errorOf(
        {"analyze", kDemo, "--criterion", "geometric", "--out", out.path(), "--tables", "lables"});
    EXPECT_NE(error.find("unknown table group 'lables'; valid: labels, clusters, tracks, "
                         "flowgroups, observables, artefacts, results"),
              std::string::npos)
        << error;
}

// The figures of both rate methods on the demo, as the lead's comparison quotes them. The
// threshold method needs a looser fit (R² 0.9) and fewer samples per size (5) than the defaults
// to find its rate and n* here; the MFPT method finds them with its defaults.
TEST_F(AnalyzeCommand, BothRateMethodsOnTheDemoFindARateAndCriticalSizeWithTheirWindows) {
    const tests::ProcessResult r =
        run({"analyze", kDemo, "--criterion", "geometric:cutoff=1.5,name=tw", "--criterion",
             "distance:cutoff=1.5,name=d", "--observables", "fit_r2=0.9,growth_min_samples=5",
             "--tables", "observables", "--out", out.path()});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    struct Row {
        std::string method;
        double rate;
        double criticalSize;
        std::string window;
        std::uint64_t first, last;
    };
    const std::map<std::string, std::vector<Row>> expected{
        {"tw",
         {{"threshold", 4.2724609375e-09, 22.692307692307693, "frames", 2, 6},
          {"mfpt", 1.5623655390369284e-10, 45.0830572163716, "sizes", 4, 91}}},
        {"d",
         {{"threshold", 8.239746093750002e-08, 28.72222222222222, "frames", 0, 2},
          {"mfpt", 1.4012529001843912e-10, 75.81682173231995, "sizes", 10, 152}}}};
    for (const auto& [name, rows] : expected) {
        const QString folder = out.filePath(QString::fromStdString(name));
        const std::vector<std::string> lines = readLines(folder + "/observables_summary.csv");
        ASSERT_EQ(lines.size(), 3u) << name;
        EXPECT_EQ(lines[0], "method,rate,rate_unit,critical_size,window,window_first,window_last,"
                            "r_squared,found");
        for (std::size_t k = 0; k < rows.size(); ++k) {
            const std::vector<std::string> fields = split(lines[k + 1]);
            ASSERT_EQ(fields.size(), 9u) << lines[k + 1];
            const Row& row = rows[k];
            EXPECT_EQ(fields[0], row.method) << name;
            EXPECT_NEAR(std::stod(fields[1]), row.rate, 1e-6 * row.rate)
                << name << " " << row.method;
            EXPECT_EQ(fields[2], k == 0 ? "\"clusters / (length^3 · timestep)\""
                                        : "\"1 / (length^3 · timestep)\"");
            EXPECT_NEAR(std::stod(fields[3]), row.criticalSize, 1e-6 * row.criticalSize)
                << name << " " << row.method;
            EXPECT_EQ(fields[4], row.window);
            EXPECT_EQ(std::stoull(fields[5]), row.first) << name << " " << row.method;
            EXPECT_EQ(std::stoull(fields[6]), row.last) << name << " " << row.method;
            EXPECT_GT(std::stod(fields[7]), 0.9) << name << " " << row.method;
            EXPECT_EQ(fields[8], "1") << name << " " << row.method;
        }
        // τ(n) for every size up to the largest cluster, from 0 at the first frame's, rising.
        const std::vector<std::string> taus = readLines(folder + "/mfpt.csv");
        ASSERT_GT(taus.size(), 100u) << name;
        EXPECT_EQ(taus[0], "size,tau");
        double previous = 0.0;
        for (std::size_t n = 1; n < taus.size(); ++n) {
            const std::vector<std::string> fields = split(taus[n]);
            ASSERT_EQ(fields.size(), 2u) << taus[n];
            EXPECT_EQ(std::stoul(fields[0]), n);
            const double tau = std::stod(fields[1]);
            EXPECT_GE(tau, previous) << taus[n];
            EXPECT_EQ(std::fmod(tau, 1600.0), 0.0) << "a frame's time: " << taus[n];
            previous = tau;
        }
        EXPECT_EQ(split(taus[1])[1], "0");
    }
    EXPECT_EQ(readLines(out.filePath("tw/mfpt.csv")).size(), 627u); // largest cluster 626
    EXPECT_TRUE(r.out.contains("MFPT rate 1.56237e-10 1 / (length^3 · timestep) and critical "
                               "size 45.0831 (sizes 4-91)"))
        << r.out.toStdString();
}

// artefacts.csv alone: its header, one row per artefact with a known kind, tracks as events.csv
// lists them, flickers ranked by score, and as many flickers as the summary line says.
TEST_F(AnalyzeCommand, ArtefactsTableListsEveryArtefactTheSummaryCounts) {
    const tests::ProcessResult r =
        run({"analyze", kDemo, "--criterion", "distance:cutoff=1.5", "--out", out.path(),
             "--tables", "artefacts", "--artefacts", "flicker_frames=4"});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(QDir(out.filePath("distance")).entryList(QDir::Files), QStringList{"artefacts.csv"});
    const auto lines = readLines(out.filePath("distance/artefacts.csv"));
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(lines.front(), "kind,frame,tracks,score");
    std::map<std::string, std::size_t> kinds;
    double previousFlicker = std::numeric_limits<double>::infinity();
    for (std::size_t k = 1; k < lines.size(); ++k) {
        const auto fields = split(lines[k]);
        ASSERT_EQ(fields.size(), 4u) << lines[k];
        ++kinds[fields[0]];
        EXPECT_LE(std::stoul(fields[1]), 100u) << lines[k];
        EXPECT_FALSE(fields[2].empty()) << lines[k];
        EXPECT_EQ(fields[2].find_first_not_of("0123456789 "), std::string::npos) << lines[k];
        if (fields[0] == "flicker") {
            EXPECT_LE(std::stod(fields[3]), previousFlicker) << lines[k];
            previousFlicker = std::stod(fields[3]);
        }
    }
    for (const auto& [kind, count] : kinds)
        EXPECT_TRUE(kind == "flicker" || kind == "recondensation" || kind == "box_spanning")
            << kind;
    EXPECT_GT(kinds["flicker"], 0u);
    EXPECT_TRUE(r.out.contains(QString("artefacts: %1 flickers (").arg(kinds["flicker"]).toUtf8()))
        << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QString("%1 recondensations").arg(kinds["recondensation"]).toUtf8()))
        << r.out.toStdString();
    EXPECT_NE(errorOf({"analyze", kDemo, "--criterion", "geometric", "--out", out.path(),
                       "--artefacts", "flicker_frames=0"})
                  .find("flicker_frames"),
              std::string::npos);
}

TEST_F(AnalyzeCommand, ASessionNamesTheTrajectoryAndEveryRunWithItsResults) {
    const QString session = out.filePath("demo.coalesce-session");
    const tests::ProcessResult r =
        run({"analyze", kDemo, "--criterion", "geometric:name=tw", "--criterion", "distance",
             "--out", out.filePath("runs"), "--tables", "results", "--session", session});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(("session -> " + session).toUtf8())) << r.out.toStdString();
    const model::io::SessionDocument read = model::io::readSessionFile(session.toStdString());
    ASSERT_EQ(read.dataSets.size(), 1u);
    const model::io::SessionDataSet& dataSet = read.dataSets[0];
    EXPECT_EQ(dataSet.trajectory.absolutePath,
              std::filesystem::canonical(kDemo.toStdString()).string());
    EXPECT_EQ(dataSet.trajectory.frameCount, 101u);
    ASSERT_EQ(dataSet.runs.size(), 2u);
    EXPECT_TRUE(dataSet.runs[0].spec.starts_with("geometric:")) << dataSet.runs[0].spec;
    EXPECT_TRUE(dataSet.runs[0].spec.ends_with(",name=tw")) << dataSet.runs[0].spec;
    EXPECT_EQ(dataSet.runs[0].resultsFile,
              out.filePath("runs/tw/results.coalesce-run").toStdString());
    EXPECT_EQ(dataSet.runs[1].resultsFile,
              out.filePath("runs/distance/results.coalesce-run").toStdString());
    EXPECT_EQ(dataSet.activeRun, "tw");
    EXPECT_EQ(dataSet.comparison.runs, (std::vector<std::string>{"tw", "distance"}));
    EXPECT_EQ(read.currentDataSet, 0u);
    EXPECT_TRUE(read.view.colourBy.starts_with("track (geometric")) << read.view.colourBy;
    EXPECT_FALSE(read.view.camera.has_value()); // the GUI fits the data

    // Without results files the GUI computes the runs again: the session names none.
    const QString bare = out.filePath("bare.coalesce-session");
    ASSERT_EQ(run({"analyze", kDemo, "--criterion", "geometric", "--out", out.filePath("bare"),
                   "--tables", "observables", "--session", bare})
                  .exitCode,
              0);
    const model::io::SessionDataSet single =
        model::io::readSessionFile(bare.toStdString()).dataSets[0];
    EXPECT_EQ(single.runs[0].resultsFile, "");
    EXPECT_TRUE(single.comparison.runs.empty()); // one run: nothing to compare
}

TEST_F(AnalyzeCommand, ASessionNeedsItsSuffixAndWholeRuns) {
    std::string error = errorOf({"analyze", kDemo, "--criterion", "geometric", "--out", out.path(),
                                 "--session", out.filePath("demo.json")});
    EXPECT_NE(error.find("--session"), std::string::npos) << error;
    EXPECT_NE(error.find(".coalesce-session"), std::string::npos) << error;
    error = errorOf({"analyze", kDemo, "--criterion", "geometric", "--out", out.path(), "--tables",
                     "labels", "--session", out.filePath("demo.coalesce-session")});
    EXPECT_NE(error.find("--tables labels"), std::string::npos) << error;
    EXPECT_TRUE(QDir(out.path()).isEmpty()); // refused before any work
}

TEST_F(AnalyzeCommand, SweepWritesOneFolderPerValueNamedByIt) {
    const QString session = out.filePath("sweep.coalesce-session");
    const tests::ProcessResult r =
        run({"analyze", kDemo, "--criterion", "geometric:cutoff=1.4:1.5:0.05,neighbours=4", "--out",
             out.path(), "--tables", "labels,results", "--session", session});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QStringList names{"geometric-cutoff_1.4", "geometric-cutoff_1.45",
                            "geometric-cutoff_1.5"};
    EXPECT_EQ(QDir(out.path()).entryList(QDir::Dirs | QDir::NoDotAndDotDot), names);
    for (const QString& name : names)
        EXPECT_TRUE(QFile::exists(out.filePath(name + "/results.coalesce-run")))
            << name.toStdString();
    EXPECT_TRUE(r.out.contains("geometric-cutoff_1.45 (geometric d=1.45 n≥4): 101 frames"))
        << r.out.toStdString();
    // The sweep's point at 1.5 is the reference run geometric:cutoff=1.5,neighbours=4.
    EXPECT_EQ(
        identicalFrames(readLabels(out.filePath("geometric-cutoff_1.5/labels.csv")),
                        algorithms::test::readDumpLabels(kData + "ref_lammps.dump.gz", "c_clu_tw")),
        101u);
    const model::io::SessionDocument read = model::io::readSessionFile(session.toStdString());
    ASSERT_EQ(read.dataSets.at(0).runs.size(), 3u);
    EXPECT_TRUE(read.dataSets[0].runs[1].spec.ends_with(",name=geometric-cutoff_1.45"))
        << read.dataSets[0].runs[1].spec;
    EXPECT_EQ(read.dataSets[0].comparison.runs,
              (std::vector<std::string>{names[0].toStdString(), names[1].toStdString(),
                                        names[2].toStdString()})); // in sweep order
}

TEST_F(AnalyzeCommand, BadSweepIsRefusedNamingTheSpecBeforeAnyWork) {
    const std::string reversed = errorOf(
        {"analyze", kDemo, "--criterion", "geometric:cutoff=1.5:1.4:0.05", "--out", out.path()});
    EXPECT_NE(reversed.find("geometric:cutoff=1.5:1.4:0.05"), std::string::npos) << reversed;
    EXPECT_NE(reversed.find("ends below its start"), std::string::npos) << reversed;
    EXPECT_EQ(reversed.find("indexing"), std::string::npos) << reversed;
    const std::string three =
        errorOf({"analyze", kDemo, "--criterion",
                 "geometric:cutoff=1:2:1,neighbours=3:4,min_size=2:3", "--out", out.path()});
    EXPECT_NE(three.find("at most 2"), std::string::npos) << three;
    EXPECT_TRUE(QDir(out.path()).isEmpty());
}
