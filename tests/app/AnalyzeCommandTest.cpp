// `coalesce analyze` and `coalesce help criteria` run as a user or a script would: the
// output folders and CSV contracts, labels identical to the independent references, errors
// that list what is valid, and Ctrl-C.
#include "model/io/SessionFile.h"
#include "tests/algorithms/ReferencePartitions.h"
#include "tests/support/CoalesceProcess.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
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
              "artefacts.csv", "results.coalesce-run"})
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
    EXPECT_EQ(files, QStringList(
                         {"growth.csv", "labels.csv", "observables.csv", "size_distribution.csv"}));
    const std::string error = errorOf(
        {"analyze", kDemo, "--criterion", "geometric", "--out", out.path(), "--tables", "lables"});
    EXPECT_NE(error.find("unknown table group 'lables'; valid: labels, clusters, tracks, "
                         "flowgroups, observables, artefacts, results"),
              std::string::npos)
        << error;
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
    EXPECT_EQ(read.currentDataSet, 0u);
    EXPECT_TRUE(read.view.colourBy.starts_with("track (geometric")) << read.view.colourBy;
    EXPECT_FALSE(read.view.camera.has_value()); // the GUI fits the data

    // Without results files the GUI computes the runs again: the session names none.
    const QString bare = out.filePath("bare.coalesce-session");
    ASSERT_EQ(run({"analyze", kDemo, "--criterion", "geometric", "--out", out.filePath("bare"),
                   "--tables", "observables", "--session", bare})
                  .exitCode,
              0);
    EXPECT_EQ(model::io::readSessionFile(bare.toStdString()).dataSets[0].runs[0].resultsFile, "");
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
