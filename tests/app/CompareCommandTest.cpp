// `coalesce compare`: two runs of the demo from an `analyze` output folder and from a session,
// the two tables' headers, rows and value ranges, a run compared with itself, and refusals of
// corrupt, truncated and newer sessions and of bad options, each with a message and an exit
// status.
#include "tests/support/AnalyzedDemoSession.h"
#include "tests/support/FileBytes.h"

#include <QFile>
#include <QStringList>
#include <QTemporaryDir>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

using namespace coalesce;

namespace {

const QString kDemo = QStringLiteral(COALESCE_TEST_DATA_DIR "/dev-small/traj.dump.gz");
constexpr std::size_t kDemoFrames = 101;

// A CSV file as its header and rows of fields.
struct Table {
    std::string header;
    std::vector<std::vector<std::string>> rows;
};

Table readTable(const QString& path) {
    std::istringstream text(tests::readFileBytes(path.toStdString()));
    Table table;
    std::getline(text, table.header);
    for (std::string line; std::getline(text, line);) {
        std::vector<std::string> fields;
        std::istringstream row(line);
        for (std::string field; std::getline(row, field, ',');)
            fields.push_back(field);
        table.rows.push_back(std::move(fields));
    }
    return table;
}

class CompareCommand : public tests::AnalyzedDemoSession {
protected:
    static tests::ProcessResult run(const QStringList& arguments) {
        return AnalyzedDemoSession::run("compare", arguments);
    }
};

} // namespace

TEST_F(CompareCommand, TwoRunsOfAnAnalyzeFolderGiveEveryFrameAndTheirMatches) {
    const tests::ProcessResult r =
        run({folder_->filePath("runs"), "--runs", "tw,d", "--out", out("tw-d")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const Table frames = readTable(out("tw-d/frames.csv"));
    EXPECT_EQ(frames.header, "frame,timestep,clusters_a,clusters_b,largest_a,largest_b,ari");
    ASSERT_EQ(frames.rows.size(), kDemoFrames);
    bool differ = false;
    for (std::size_t f = 0; f < frames.rows.size(); ++f) {
        const std::vector<std::string>& row = frames.rows[f];
        ASSERT_EQ(row.size(), 7u);
        EXPECT_EQ(row[0], std::to_string(f));
        const double ari = std::stod(row[6]);
        EXPECT_GE(ari, -1.0);
        EXPECT_LE(ari, 1.0);
        differ = differ || ari < 1.0;
        // A cluster has at least one particle; the largest is none only without clusters.
        EXPECT_EQ(std::stoul(row[2]) == 0, std::stoul(row[4]) == 0);
    }
    EXPECT_TRUE(differ) << "geometric and distance criteria cluster the demo differently";

    const Table matches = readTable(out("tw-d/matches.csv"));
    EXPECT_EQ(matches.header, "frame,cluster_a,cluster_b,shared,jaccard");
    ASSERT_FALSE(matches.rows.empty());
    for (const std::vector<std::string>& row : matches.rows) {
        ASSERT_EQ(row.size(), 5u);
        EXPECT_LT(std::stoul(row[0]), kDemoFrames);
        EXPECT_GE(std::stoul(row[1]), 1u);
        EXPECT_GE(std::stoul(row[2]), 1u);
        EXPECT_GE(std::stoul(row[3]), 1u);
        const double jaccard = std::stod(row[4]);
        EXPECT_GT(jaccard, 0.0);
        EXPECT_LE(jaccard, 1.0);
    }
}

TEST_F(CompareCommand, ARunComparedWithItselfFromASessionHasIndexOneAndWholeMatches) {
    const tests::ProcessResult r = run({session_, "--runs", "tw,tw", "--out", out("tw-tw")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const Table frames = readTable(out("tw-tw/frames.csv"));
    ASSERT_EQ(frames.rows.size(), kDemoFrames);
    std::size_t clusters = 0;
    for (const std::vector<std::string>& row : frames.rows) {
        EXPECT_EQ(row[6], "1");
        EXPECT_EQ(row[2], row[3]);
        EXPECT_EQ(row[4], row[5]);
        clusters += std::stoul(row[2]);
    }
    // Each cluster matches itself alone, wholly.
    const Table matches = readTable(out("tw-tw/matches.csv"));
    EXPECT_EQ(matches.rows.size(), clusters);
    for (const std::vector<std::string>& row : matches.rows) {
        EXPECT_EQ(row[1], row[2]);
        EXPECT_EQ(row[4], "1");
    }
}

TEST_F(CompareCommand, WithoutRunsASessionsComparisonSetUpNamesThem) {
    nlohmann::json session = nlohmann::json::parse(tests::readFileBytes(session_.toStdString()));
    session["dataSets"][0]["comparison"] = {
        {"runs", {"d", "tw"}}, {"alignToFirst", true}, {"plots", nlohmann::json::array()}};
    const QString compared = out("compared.coalesce-session");
    tests::writeFileBytes(compared.toStdString(), session.dump());
    const tests::ProcessResult r = run({compared, "--out", out("set-up")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    ASSERT_EQ(run({session_, "--runs", "d,tw", "--out", out("d-tw")}).exitCode, 0);
    EXPECT_EQ(tests::readFileBytes(out("set-up/frames.csv").toStdString()),
              tests::readFileBytes(out("d-tw/frames.csv").toStdString()));
    // The session `analyze` wrote compares its runs in the order analysed.
    ASSERT_EQ(run({session_, "--out", out("analysed")}).exitCode, 0);
    ASSERT_EQ(run({session_, "--runs", "tw,d", "--out", out("tw-d")}).exitCode, 0);
    EXPECT_EQ(tests::readFileBytes(out("analysed/frames.csv").toStdString()),
              tests::readFileBytes(out("tw-d/frames.csv").toStdString()));
    // Without a set-up there is nothing to compare.
    session["dataSets"][0].erase("comparison");
    const QString bare = out("bare.coalesce-session");
    tests::writeFileBytes(bare.toStdString(), session.dump());
    const tests::ProcessResult none = run({bare, "--out", out("none")});
    EXPECT_EQ(none.exitCode, 1);
    EXPECT_TRUE(none.err.contains("compares no two runs")) << none.err.toStdString();
}

TEST_F(CompareCommand, CorruptTruncatedAndNewerSessionsAreRefused) {
    for (const auto& d : damagedSessions()) {
        const tests::ProcessResult r = run({d.path, "--runs", "tw,d", "--out", out("refused")});
        EXPECT_EQ(r.exitCode, 1) << d.path.toStdString();
        EXPECT_TRUE(r.err.contains(d.path.toUtf8())) << r.err.toStdString();
        EXPECT_NE(r.err.toStdString().find(d.says), std::string::npos) << r.err.toStdString();
        EXPECT_FALSE(QFile::exists(out("refused/frames.csv"))) << d.path.toStdString();
    }
}

TEST_F(CompareCommand, BadOptionsAreUsageErrorsAndMissingRunsErrors) {
    const QString runs = folder_->filePath("runs");
    EXPECT_EQ(run({runs, "--out", out("x")}).exitCode, 2);
    EXPECT_EQ(run({runs, "--runs", "tw", "--out", out("x")}).exitCode, 2);
    EXPECT_EQ(run({runs, "--runs", "tw,d,e", "--out", out("x")}).exitCode, 2);
    EXPECT_EQ(run({runs, "--runs", "tw,d", "--out", out("x"), "--bogus"}).exitCode, 2);
    const tests::ProcessResult missing = run({runs, "--runs", "tw,nope", "--out", out("x")});
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_TRUE(missing.err.contains("nope")) << missing.err.toStdString();
    const tests::ProcessResult unnamed = run({session_, "--runs", "nope,tw", "--out", out("x")});
    EXPECT_EQ(unnamed.exitCode, 1);
    EXPECT_TRUE(unnamed.err.contains("has no run named 'nope'")) << unnamed.err.toStdString();
    EXPECT_EQ(run({kDemo, "--runs", "tw,d", "--out", out("x")}).exitCode, 1);
    EXPECT_FALSE(QFile::exists(out("x/frames.csv")));
}
